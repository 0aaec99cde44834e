# cgnp-dispatch-bench: dispatch over DDS against raw Cyclone DDS, and DDS against in-process
# evaluation (see dispatch_benchmark.cc; run it with scripts/bench.sh --dispatch).
# It is not a test; ctest only checks that it runs: cgnp_dispatch_bench_smoke, in
# tests/CMakeLists.txt (an add_test here would be dropped: the top level enables testing
# after add_subdirectory(coordinator)).
add_executable(cgnp-dispatch-bench dispatch_benchmark.cc)
target_link_libraries(cgnp-dispatch-bench PRIVATE cgnp_coordinator CLI11::CLI11)
target_compile_definitions(cgnp-dispatch-bench PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cgnp-dispatch-bench cgnp-worker)   # it starts workers beside itself
