teachshow_add_test(test_sim
  SOURCES
    simfixture.h simfixture.cpp
    test_planner.cpp
    test_robot.cpp
  LIBS teachshow::sim)
