# cgnp-dispatch-bench: dispatch over DDS against raw Cyclone DDS, and DDS against in-process
# evaluation (see dispatch_benchmark.cc; run it with scripts/bench.sh --dispatch).
add_executable(cgnp-dispatch-bench dispatch_benchmark.cc)
target_link_libraries(cgnp-dispatch-bench PRIVATE cgnp_training CLI11::CLI11)
target_compile_definitions(cgnp-dispatch-bench PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cgnp-dispatch-bench cgnp-worker)   # it starts workers beside itself

# cgnp-scale-bench: generation time and worker use at 1-32 local workers with synthetic
# evaluation costs, and a model of them (see scale_benchmark.cc; scripts/bench.sh --scale).
add_executable(cgnp-scale-bench scale_benchmark.cc)
target_link_libraries(cgnp-scale-bench PRIVATE cgnp_training CLI11::CLI11)
target_compile_definitions(cgnp-scale-bench PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cgnp-scale-bench cgnp-worker)

# It is not a test; ctest only checks that it runs, at tiny sizes, on DDS domains 216-219
# over loopback, and that DDS and in-process results agree bit for bit.
if(BUILD_TESTING)
  add_test(NAME cgnp_dispatch_bench_smoke
           COMMAND cgnp-dispatch-bench --quick --domain 216
                   --dds-config ${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml)
  set_tests_properties(cgnp_dispatch_bench_smoke PROPERTIES TIMEOUT 120 LABELS benchmark RUN_SERIAL TRUE)
  add_test(NAME cgnp_scale_bench_smoke
           COMMAND cgnp-scale-bench --quick --domain 215
                   --dds-config ${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml)
  set_tests_properties(cgnp_scale_bench_smoke PROPERTIES TIMEOUT 120 LABELS benchmark RUN_SERIAL TRUE)
endif()
