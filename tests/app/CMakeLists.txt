# Integration: the engine against the Box2D world, as `teachshow simulate` runs them.
teachshow_add_test(test_integration SOURCES test_sim_engine.cpp LIBS teachshow::core teachshow::sim)
