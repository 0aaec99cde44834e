# Labels: `unit` (in-process, no DDS, well under a minute: ctest -L unit), `integration` (real
# processes, real DDS on loopback), `benchmark` (the benchmarks' smoke runs, in their folders).
include(GoogleTest)

# Unit tests of the CGNP library (tests/common mirrors common/cgnp).
add_executable(cgnp_common_tests
  common/allele_set_test.cc
  common/big_uint_test.cc
  common/execution_test.cc
  common/genome_test.cc
  common/effective_genome_test.cc
  common/sub_network_test.cc
  common/network_io_test.cc
  common/thesis_xml_test.cc
  common/example_trace_test.cc
  common/fuzzy_fast_path_test.cc
  common/input_checks_test.cc
  common/log_limiter_test.cc
  common/synthetic_cost_test.cc
)
target_link_libraries(cgnp_common_tests PRIVATE cgnp cgnp_test_support PkgConfig::FUZZYLITE GTest::gtest_main GTest::gmock)
target_compile_definitions(cgnp_common_tests PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cgnp_common_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

# The DDS layer's message conversions (tests/common mirrors common/dds): no DDS entity.
add_executable(cgnp_dds_tests common/message_conversion_test.cc)
target_link_libraries(cgnp_dds_tests PRIVATE cgnp_dds GTest::gtest_main)
gtest_discover_tests(cgnp_dds_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

# Running the project's binaries from tests.
add_library(cgnp_test_support STATIC support/command_runner.cc support/normalised_outputs.cc)
target_include_directories(cgnp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(cgnp_test_support PUBLIC GTest::gtest cgnp_util nlohmann_json::nlohmann_json)
target_compile_definitions(cgnp_test_support PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Tests of the cgnp-worker command line, run as a real process.
add_executable(cgnp_worker_cli_tests worker/cli_test.cc)
target_link_libraries(cgnp_worker_cli_tests PRIVATE cgnp cgnp_test_support GTest::gtest_main)
target_compile_definitions(cgnp_worker_cli_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>")
add_dependencies(cgnp_worker_cli_tests cgnp-worker)
gtest_discover_tests(cgnp_worker_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 120)

# Tests of `cgnp-worker render`: the pictures it writes, read back (SVG as XML, PNG header).
add_executable(cgnp_worker_render_tests worker/render_test.cc)
target_link_libraries(cgnp_worker_render_tests PRIVATE cgnp_test_support GTest::gtest_main pugixml::pugixml)
target_compile_definitions(cgnp_worker_render_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>")
add_dependencies(cgnp_worker_render_tests cgnp-worker)
gtest_discover_tests(cgnp_worker_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 120)

# Unit and scenario tests of the simulated platform (tests/worker mirrors worker/).
add_executable(cgnp_worker_tests
  worker/sim_test.cc
  worker/sensors_test.cc
  worker/objectives_test.cc
  worker/scenario_config_test.cc
  worker/scenarios_test.cc
  worker/frame_log_test.cc
  worker/shot_blocks_test.cc
)
target_include_directories(cgnp_worker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(cgnp_worker_tests PRIVATE cgnp_eval GTest::gtest_main)
target_compile_definitions(cgnp_worker_tests PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cgnp_worker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 300)

# Unit tests of the worker service's policies and its fault decorator (tests/worker mirrors
# worker/service): plain messages and time passed in, no DDS entity.
add_executable(cgnp_worker_service_unit_tests
  worker/task_queue_test.cc
  worker/run_registry_test.cc
  worker/result_outbox_test.cc
  worker/status_throttle_test.cc
  worker/faulty_evaluator_test.cc
)
target_link_libraries(cgnp_worker_service_unit_tests PRIVATE cgnp_worker_service GTest::gtest_main)
target_compile_definitions(cgnp_worker_service_unit_tests PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cgnp_worker_service_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

# Tests of `cgnp-worker serve`: the real worker process over DDS on loopback (domains 64-66).
add_executable(cgnp_worker_service_tests worker/worker_service_test.cc)
target_link_libraries(cgnp_worker_service_tests PRIVATE cgnp_worker_service cgnp_test_support GTest::gtest_main)
target_compile_definitions(cgnp_worker_service_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>")
add_dependencies(cgnp_worker_service_tests cgnp-worker)
gtest_discover_tests(cgnp_worker_service_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 120)

# Unit tests of the coordinator's search (tests/coordinator mirrors coordinator/).
add_executable(cgnp_coordinator_tests
  coordinator/simple_ga_test.cc
  coordinator/adaptive_ga_test.cc
  coordinator/tournament_mu_plus_lambda_test.cc
  coordinator/hill_climbing_test.cc
  coordinator/trainer_test.cc
  coordinator/training_config_test.cc
  coordinator/run_outputs_test.cc
  coordinator/result_cache_test.cc
  coordinator/result_verifier_test.cc
  coordinator/shot_slicing_test.cc
  coordinator/worker_registry_test.cc
  coordinator/dispatch_schedule_test.cc
  coordinator/worker_wait_test.cc
  coordinator/result_admission_test.cc
  coordinator/progress_table_test.cc
)
target_link_libraries(cgnp_coordinator_tests PRIVATE cgnp_training cgnp_test_support GTest::gtest_main)
target_compile_definitions(cgnp_coordinator_tests PRIVATE CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cgnp_coordinator_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

# Unit tests of the dashboard (tests/coordinator/dashboard mirrors coordinator/dashboard): its
# JSON from run folders, progress records, generations and worker statuses, its flags, and
# its HTTP server on 127.0.0.1 (a port the system picks) in this process. No DDS.
add_executable(cgnp_dashboard_tests
  coordinator/dashboard/acting_node_test.cc
  coordinator/dashboard/evaluate_request_test.cc
  coordinator/dashboard/finished_keeper_run.cc
  coordinator/dashboard/http_server_test.cc
  coordinator/dashboard/listen_address_test.cc
  coordinator/dashboard/live_history_test.cc
  coordinator/dashboard/network_edits_test.cc
  coordinator/dashboard/network_graph_test.cc
  coordinator/dashboard/one_off_evaluation_test.cc
  coordinator/dashboard/replay_test.cc
  coordinator/dashboard/run_folders_test.cc
  coordinator/dashboard/run_networks_test.cc
  coordinator/dashboard/runs_json_test.cc
  coordinator/dashboard/seed_overlay_test.cc
  coordinator/dashboard/worker_table_test.cc
)
target_link_libraries(cgnp_dashboard_tests PRIVATE cgnp_dashboard cgnp_test_support PkgConfig::HTTPLIB GTest::gtest_main)
gtest_discover_tests(cgnp_dashboard_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

# Unit tests of the reports' figures (tests/coordinator/report mirrors coordinator/report):
# the held-out scenario, the aggregation over training seeds and what training added; no
# files, no processes.
add_executable(cgnp_report_unit_tests
  coordinator/report/heldout_test.cc
  coordinator/report/seed_summary_test.cc
  coordinator/report/training_added_test.cc
)
target_link_libraries(cgnp_report_unit_tests PRIVATE cgnp_report GTest::gtest_main)
gtest_discover_tests(cgnp_report_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 60)

# Tests of `cgnp-coordinator report`: a tiny stage trained by the real coordinator, then its
# report and the pipeline's, read back (PNG headers, SVG as XML, DOT, JSON, Markdown).
add_executable(cgnp_coordinator_report_tests coordinator/report_test.cc coordinator/report/ladder_report_test.cc)
target_link_libraries(cgnp_coordinator_report_tests PRIVATE cgnp_report cgnp_test_support GTest::gtest_main
                      pugixml::pugixml)
target_compile_definitions(cgnp_coordinator_report_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_COORDINATOR_BIN="$<TARGET_FILE:cgnp-coordinator>")
add_dependencies(cgnp_coordinator_report_tests cgnp-coordinator)
gtest_discover_tests(cgnp_coordinator_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300)

# Coordinator and workers as real processes over real DDS on loopback.
add_executable(cgnp_integration_tests
  integration/harness.cc
  integration/distributed_training_test.cc
  integration/malformed_samples_test.cc
  integration/rogue_participant_test.cc
  integration/worker_memory_test.cc
  integration/full_disk_test.cc
  integration/security_test.cc
  integration/capture_test.cc
  integration/container_test.cc
  integration/dashboard_test.cc
  integration/fastdds_monitor_test.cc
)
target_link_libraries(cgnp_integration_tests PRIVATE cgnp_dds cgnp cgnp_test_support PkgConfig::HTTPLIB GTest::gtest_main)
# The Fast DDS monitor (tools/fastdds_monitor), "" where Fast DDS is not installed.
get_property(fastdds_monitor GLOBAL PROPERTY CGNP_FASTDDS_MONITOR)
target_compile_definitions(cgnp_integration_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>"
  CGNP_COORDINATOR_BIN="$<TARGET_FILE:cgnp-coordinator>"
  CGNP_FASTDDS_MONITOR_BIN="${fastdds_monitor}")
add_dependencies(cgnp_integration_tests cgnp-worker cgnp-coordinator)
if(fastdds_monitor)
  add_dependencies(cgnp_integration_tests cgnp-fastdds-monitor)
endif()
# Skipped, and shown as skipped, where a test's optional tool is missing (the dashboard's
# browser test without Debian's chromium, the Fast DDS monitor without Fast DDS).
gtest_discover_tests(cgnp_integration_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS integration TIMEOUT 240 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# Malformed inputs of every kind given to both real binaries: exit 2 naming the file, within 5 s.
add_executable(cgnp_malformed_input_tests integration/malformed_input_test.cc)
target_link_libraries(cgnp_malformed_input_tests PRIVATE cgnp_test_support GTest::gtest_main)
target_compile_definitions(cgnp_malformed_input_tests PRIVATE
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>"
  CGNP_COORDINATOR_BIN="$<TARGET_FILE:cgnp-coordinator>")
add_dependencies(cgnp_malformed_input_tests cgnp-worker cgnp-coordinator)
gtest_discover_tests(cgnp_malformed_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 60)

# A run across hosts made as network namespaces (scripts/hosts.sh), inside namespaces of
# the test's own; skipped, and shown as skipped, where namespaces cannot be made.
add_executable(cgnp_hosts_tests integration/harness.cc integration/hosts_test.cc)
target_link_libraries(cgnp_hosts_tests PRIVATE cgnp_test_support cgnp_dds cgnp_proto GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(cgnp_hosts_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_WORKER_BIN="$<TARGET_FILE:cgnp-worker>"
  CGNP_COORDINATOR_BIN="$<TARGET_FILE:cgnp-coordinator>")
add_dependencies(cgnp_hosts_tests cgnp-worker cgnp-coordinator)
gtest_discover_tests(cgnp_hosts_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS integration TIMEOUT 300 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# fastddsgen (Fast DDS's IDL compiler) accepts idl/cgnp.idl as it is, without -cs; skipped,
# and shown as skipped, where it is not installed. (idlc compiles the IDL in every build.)
add_test(NAME FastddsgenAcceptsTheIdl
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/idl/fastddsgen_test.sh ${PROJECT_SOURCE_DIR}/idl/cgnp.idl)
set_tests_properties(FastddsgenAcceptsTheIdl PROPERTIES TIMEOUT 120 LABELS integration SKIP_RETURN_CODE 77)

# The build fingerprint (cmake/build_fingerprint.cmake) on copies of the sources: kept by a
# docs-only change, changed by the evaluator's sources, the build type and the flags.
add_test(NAME BuildFingerprint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/fingerprint_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(BuildFingerprint PROPERTIES TIMEOUT 120 LABELS integration)

# The whole pipeline (scripts/train.sh) with the tiny presets, over DDS on domain 232.
add_test(NAME TinyPipeline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tiny_pipeline_test.sh
         $<TARGET_FILE_DIR:cgnp-coordinator> 232)
set_tests_properties(TinyPipeline PROPERTIES TIMEOUT 600 LABELS integration)

# Outputs pinned down: the smoke config and every stage at the tiny preset, trained
# in-process and reported, against tests/data/golden (recorded from an earlier commit).
add_executable(cgnp_golden_tests pipeline/golden_outputs_test.cc)
target_link_libraries(cgnp_golden_tests PRIVATE cgnp_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cgnp_golden_tests PRIVATE
  CGNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGNP_COORDINATOR_BIN="$<TARGET_FILE:cgnp-coordinator>")
add_dependencies(cgnp_golden_tests cgnp-coordinator)
gtest_discover_tests(cgnp_golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300)

# GAlib's figures against ours (linear scaling, selection probabilities, mutation counts):
# GAlib (Debian's libga-dev, scripts/packages.txt) is a dependency of this test only.
find_library(GALIB_LIBRARY ga REQUIRED)
find_path(GALIB_INCLUDE_DIR ga/GASelector.h REQUIRED)
add_executable(cgnp_galib_reference_tests coordinator/galib_reference_test.cc)
target_include_directories(cgnp_galib_reference_tests PRIVATE ${GALIB_INCLUDE_DIR})
target_link_libraries(cgnp_galib_reference_tests PRIVATE cgnp_training ${GALIB_LIBRARY} GTest::gtest_main)
gtest_discover_tests(cgnp_galib_reference_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)
