teachshow_add_test(test_core_runtime
  SOURCES test_houseruntime.cpp test_fetchcarry.cpp test_runtimejump.cpp
  LIBS teachshow::core_runtime)
