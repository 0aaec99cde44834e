# Training: the optimizers (GA and its operators), hill climbing, the result cache and
# verifier, dispatch over DDS or to in-process threads, the run's state and its output files
# (run_outputs/: run.json, generations.csv, summary.json, checkpoint.pb), progress.
# No cairo: pictures are reports'.
add_library(cgnp_training STATIC
  individual.cc
  optimizer/adaptive_ga.cc
  optimizer/allele_mutation.cc
  optimizer/elitism.cc
  optimizer/linear_scaling.cc
  optimizer/operators.cc
  optimizer/optimizer.cc
  optimizer/plus_survival.cc
  optimizer/roulette_wheel.cc
  optimizer/simple_ga.cc
  optimizer/tournament.cc
  optimizer/tournament_mu_plus_lambda.cc
  optimizer/uniform_crossover.cc
  hill_climbing.cc
  confirmation_shots.cc
  result_cache.cc
  result_verifier.cc
  shot_slicing.cc
  training_config.cc
  in_process_evaluator.cc
  run_outputs/checkpoint_file.cc
  run_outputs/generations_csv.cc
  run_outputs/summary.cc
  run_outputs/climber_summary.cc
  run_outputs/seeds_file.cc
  run_outputs/run_identity.cc
  run_state.cc
  trainer.cc
  console_progress.cc
  progress_table.cc
  progress_reader.cc
  stop_signal.cc
  worker_registry.cc
  dispatch_schedule.cc
  result_admission.cc
  worker_wait.cc
  dds_dispatcher.cc
  dds_training.cc
  local_workers.cc
)
target_include_directories(cgnp_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_training PUBLIC cgnp_eval cgnp_dds spdlog::spdlog)

# Reports of finished runs: held-out evaluations, fitness plots, network drawings, Markdown.
add_library(cgnp_report STATIC
  report/fitness_plot.cc
  report/heldout.cc
  report/markdown.cc
  report/network_dot.cc
  report/node_label.cc
  report/pipeline_report.cc
  report/seed_summary.cc
  report/stage.cc
  report/stage_report.cc
  report/stage_run.cc
  report/training_added.cc
)
target_include_directories(cgnp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_report PUBLIC cgnp_training cgnp_render PkgConfig::CAIRO)

# The web dashboard: its pages compiled in, served by cpp-httplib (Debian's
# libcpp-httplib-dev), the runs read through run_outputs/ and cgnp_progress, their curves
# through cgnp_generation, the workers through cgnp_worker_status.
add_library(cgnp_dashboard STATIC
  dashboard/acting_node.cc
  dashboard/app_script.cc
  dashboard/dashboard_command.cc
  dashboard/domain_readers.cc
  dashboard/evaluate_request.cc
  dashboard/http_server.cc
  dashboard/listen_address.cc
  dashboard/live_history.cc
  dashboard/live_runs.cc
  dashboard/network_edits.cc
  dashboard/network_graph.cc
  dashboard/network_script.cc
  dashboard/one_off_evaluation.cc
  dashboard/pages.cc
  dashboard/replay.cc
  dashboard/replay_script.cc
  dashboard/routes.cc
  dashboard/run_folders.cc
  dashboard/run_lookup.cc
  dashboard/run_networks.cc
  dashboard/runs_json.cc
  dashboard/seed_overlay.cc
  dashboard/try_script.cc
  dashboard/worker_table.cc
)
target_include_directories(cgnp_dashboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# cgnp_report for its spread over seeds (report/seed_summary.h), which the overlay reuses.
target_link_libraries(cgnp_dashboard PUBLIC cgnp_training cgnp_report PRIVATE PkgConfig::HTTPLIB)

add_executable(cgnp-coordinator
  main.cc
  train_command.cc
  space_reserve.cc
  seeded_training.cc
  monitor_command.cc
  report_command.cc
)
target_link_libraries(cgnp-coordinator PRIVATE cgnp_training cgnp_report cgnp_dashboard CLI11::CLI11)
install(TARGETS cgnp-coordinator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The dispatch benchmark (cgnp-dispatch-bench).
if(CGNP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
