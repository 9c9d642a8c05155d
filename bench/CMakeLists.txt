# Benchmark programs (Google Benchmark). Run them with scripts/bench.sh; figures go to docs/benchmarks.md.
find_package(benchmark REQUIRED)
add_executable(bench_sensorlog bench_sensorlog.cpp)
target_link_libraries(bench_sensorlog PRIVATE teachshow::core_base benchmark::benchmark teachshow_warnings)

add_executable(bench_scheduler bench_scheduler.cpp)
target_link_libraries(bench_scheduler PRIVATE teachshow::core_behaviour benchmark::benchmark teachshow_warnings)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE teachshow::sim benchmark::benchmark teachshow_warnings)

# The 30-day soak (scripts/soak.sh); a 3-day run is part of the tests.
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE teachshow::core teachshow::sim teachshow_warnings)
target_compile_definitions(soak PRIVATE TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TEACHSHOW_BUILD_TESTS)
  add_test(NAME soak_3_days COMMAND soak --days 3)
  set_tests_properties(soak_3_days PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# Fast headless time: a week jumping against the same week stepped every 1/30 s (issue 13).
add_executable(bench_fasttime bench_fasttime.cpp)
target_link_libraries(bench_fasttime PRIVATE teachshow::core teachshow::sim teachshow_warnings)
target_compile_definitions(bench_fasttime PRIVATE TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_learner bench_learner.cpp)
target_link_libraries(bench_learner PRIVATE teachshow::core_learning benchmark::benchmark teachshow_warnings)
target_compile_definitions(bench_learner PRIVATE TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Show Me's check after learning against "Learn it" itself (issue 17 item 4).
add_executable(bench_selfcheck bench_selfcheck.cpp)
target_link_libraries(bench_selfcheck PRIVATE teachshow::core_learning teachshow_warnings)

add_executable(bench_history bench_history.cpp)
target_link_libraries(bench_history PRIVATE teachshow::sim teachshow::core_behaviour Qt6::Gui benchmark::benchmark
  teachshow_warnings)

# The MQTT bridge under load (issue 14): needs a broker of its own, made by the tests' support library.
if(TARGET teachshow_test_broker)
  add_executable(bench_mqtt bench_mqtt.cpp)
  target_link_libraries(bench_mqtt PRIVATE teachshow::mqtt teachshow::core teachshow_test_broker teachshow_warnings)
  target_compile_definitions(bench_mqtt PRIVATE TEACHSHOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TEACHSHOW_BUILD_TESTS)
    add_test(NAME mqtt_load_10s COMMAND bench_mqtt --seconds 10)
    set_tests_properties(mqtt_load_10s PROPERTIES TIMEOUT 180)
  endif()
endif()

# The task planner (issue 15): plans for the shipped domains and a day of re-planning.
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE teachshow::core_behaviour benchmark::benchmark teachshow_warnings)
