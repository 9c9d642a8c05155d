teachshow_add_test(test_core_planning
  SOURCES
    planworldfixture.h
    test_planner.cpp
    test_domainfile.cpp
  LIBS teachshow::core_planning)
