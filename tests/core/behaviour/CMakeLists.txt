teachshow_add_test(test_core_behaviour
  SOURCES
    scenariohelper.h scenariohelper.cpp
    test_scenarios.cpp
    test_conditions.cpp
  LIBS teachshow::core_behaviour)
