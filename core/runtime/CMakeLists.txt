# core/runtime: the running house (DESIGN.md section 2), the one object every entry point drives:
# it assembles the behaviour engine, the recogniser and retention over a sensor source and a robot.
add_library(teachshow_core_runtime STATIC
  houseruntime.h houseruntime.cpp
  savedtime.h savedtime.cpp
)
add_library(teachshow::core_runtime ALIAS teachshow_core_runtime)
target_include_directories(teachshow_core_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teachshow_core_runtime
  PUBLIC teachshow::core_behaviour teachshow::core_learning
  PRIVATE teachshow_warnings)
