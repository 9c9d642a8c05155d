teachshow_add_test(test_core_import
  SOURCES
    test_uhdump.cpp
    test_uhmapping.cpp
    test_uhday.cpp
    test_sharing.cpp
    ../behaviour/scenariohelper.h ../behaviour/scenariohelper.cpp
  LIBS teachshow::core_import teachshow::core_runtime)
