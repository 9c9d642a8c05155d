# test_sim: the simulator (world, planner, robot, person, appliances, renderer, determinism).
teachshow_add_test(test_sim
  SOURCES
    sim_main.cpp
    simfixture.h simfixture.cpp
    test_planner.cpp
    test_robot.cpp
    test_robot_place_taken.cpp
    test_person.cpp
    test_appliances.cpp
    test_render.cpp
    test_determinism.cpp
    test_scenario.cpp
    test_clearance_bounded.cpp
    test_thinglayout.cpp
    test_objects.cpp
  LIBS teachshow::sim)
