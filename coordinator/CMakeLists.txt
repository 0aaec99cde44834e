# GA, hill climbing, dispatch over DDS, checkpoints, outputs, monitor.
add_library(cgnp_coordinator STATIC
  genetic_algorithm.cc
  hill_climbing.cc
  result_cache.cc
  training_config.cc
  in_process_evaluator.cc
  trainer.cc
  console_progress.cc
  dds_dispatcher.cc
  dds_training.cc
  local_workers.cc
)
target_include_directories(cgnp_coordinator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_coordinator PUBLIC cgnp_sim cgnp_dds spdlog::spdlog)

add_executable(cgnp-coordinator
  main.cc
  train_command.cc
  monitor_command.cc
)
target_link_libraries(cgnp-coordinator PRIVATE cgnp_coordinator CLI11::CLI11)
