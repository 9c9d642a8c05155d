# Benchmark programs (Google Benchmark). Run them with scripts/bench.sh; figures go to docs/benchmarks.md.
find_package(benchmark REQUIRED)
add_executable(bench_sensorlog bench_sensorlog.cpp)
target_link_libraries(bench_sensorlog PRIVATE teachshow::core_base benchmark::benchmark teachshow_warnings)
add_executable(bench_learner bench_learner.cpp)
target_link_libraries(bench_learner PRIVATE teachshow::core_learning benchmark::benchmark teachshow_warnings)

add_executable(bench_scheduler bench_scheduler.cpp)
target_link_libraries(bench_scheduler PRIVATE teachshow::core_behaviour benchmark::benchmark teachshow_warnings)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE teachshow::sim benchmark::benchmark teachshow_warnings)
