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
    test_databases.cpp
    test_planningfiles.cpp
  LIBS teachshow::core teachshow_appcontext)
# The window's entry points, driven offscreen with the GUI tests' fixture and driver.
set(GUI_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/../gui)
teachshow_add_test(test_catalogue_gui
  SOURCES
    ${GUI_TESTS}/gui_main.cpp
    ${GUI_TESTS}/guifixture.h ${GUI_TESTS}/guifixture.cpp
    ${GUI_TESTS}/teachdriver.h ${GUI_TESTS}/teachdriver.cpp
    ${GUI_TESTS}/show/showfixture.h ${GUI_TESTS}/show/showfixture.cpp
    catalogue.h catalogue.cpp
    test_document.cpp
    gui/test_teach.cpp
    gui/test_showpanel.cpp
  LIBS teachshow::gui Qt6::Test)
target_include_directories(test_catalogue_gui PRIVATE ${GUI_TESTS} ${GUI_TESTS}/show)
