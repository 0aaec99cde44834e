# cgnp-sim-bench: Google Benchmark of the scenarios, full evaluations against bare Box2D
# stepping of the same worlds (see simulation_benchmark.cc; run it with scripts/bench.sh).
# It is not a test; ctest only checks that it runs: cgnp_sim_bench_smoke, in tests/CMakeLists.txt
# (an add_test here would be dropped: the top level enables testing after add_subdirectory(worker)).
add_executable(cgnp-sim-bench simulation_benchmark.cc)
target_link_libraries(cgnp-sim-bench PRIVATE cgnp_sim benchmark::benchmark)
target_compile_definitions(cgnp-sim-bench PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
