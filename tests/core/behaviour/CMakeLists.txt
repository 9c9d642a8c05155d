teachshow_add_test(test_core_behaviour
  SOURCES
    scenariohelper.h scenariohelper.cpp
    test_scenarios.cpp
    test_conditions.cpp
    test_nextchange.cpp
    test_nextwake.cpp
    test_scheduler.cpp
    test_behaviourservice.cpp
    test_whenever_latch.cpp
    test_scriptedworld.cpp
    test_explainer.cpp
    test_history.cpp
    test_occasion.cpp
    test_skillchain.cpp
    test_unreadable.cpp
    test_manipulation.cpp
    test_robotscreen.cpp
    test_shownnames.cpp
  LIBS teachshow::core_behaviour teachshow::core_runtime)
