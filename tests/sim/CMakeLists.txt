teachshow_add_test(test_sim
  SOURCES
    simfixture.h simfixture.cpp
    test_planner.cpp
    test_robot.cpp
    test_person.cpp
    test_appliances.cpp
  LIBS teachshow::sim)
