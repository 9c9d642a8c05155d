# The bad input catalogue (docs/bad-input.md): core entry points in one program, the window's in another.
teachshow_add_test(test_catalogue
  SOURCES
    catalogue.h catalogue.cpp
    test_document.cpp
    test_housefiles.cpp
    test_behaviourfiles.cpp
    test_scripts.cpp
    test_imports.cpp
    test_activities.cpp
    test_service.cpp
  LIBS teachshow::core)
