# Evaluation: the simulated platform (Box2D) and the scenarios, and the evaluation of one
# run's genomes. No DDS: the coordinator evaluates in-process with it too.
add_library(cgnp_eval STATIC
  sim/field.cc
  sim/robot.cc
  sim/ball.cc
  sim/world.cc
  sim/box2d_timer.cc
  sim/sensors.cc
  scenarios/scenario_config.cc
  scenarios/objectives.cc
  scenarios/shots.cc
  scenarios/shot_player.cc
  scenarios/shot_scenarios.cc
  scenarios/target_pursuit.cc
  scenarios/target_rotation.cc
  scenarios/goal_defending.cc
  scenarios/goal_keeper.cc
  scenarios/scenario_types.cc
  scenarios/evaluation.cc
  scenarios/frame_log.cc
  scenarios/run_evaluator.cc
  scenarios/shot_blocks.cc
)
target_include_directories(cgnp_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_eval PUBLIC cgnp box2d::box2d)
# Every program with the simulation takes sim/box2d_timer.cc's timer in place of Box2D's:
# nothing else refers to it, so without this the archive member would be left out.
target_link_options(cgnp_eval INTERFACE "LINKER:--undefined=_ZN7b2Timer5ResetEv")

# Pictures of the field and of episodes (cairo): `cgnp-worker render`, `cgnp-coordinator report`.
add_library(cgnp_render STATIC
  render/cairo_canvas.cc
  render/episode_recorder.cc
  render/field_picture.cc
  render/episode_picture.cc
  render/picture_style.cc
)
target_include_directories(cgnp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_render PUBLIC cgnp_eval PkgConfig::CAIRO)

# The worker service: serves every run on a DDS domain with the evaluation above.
add_library(cgnp_worker_service STATIC
  service/task_evaluator.cc
  service/faulty_evaluator.cc
  service/task_queue.cc
  service/run_registry.cc
  service/result_outbox.cc
  service/status_throttle.cc
  service/worker_service.cc
)
target_include_directories(cgnp_worker_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_worker_service PUBLIC cgnp_eval cgnp_dds spdlog::spdlog)

add_executable(cgnp-worker
  main.cc
  cli/network_commands.cc
  cli/eval_commands.cc
  cli/calibrate_command.cc
  cli/genome_file.cc
  cli/render_command.cc
  cli/serve_command.cc
)
target_include_directories(cgnp-worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp-worker PRIVATE cgnp_eval cgnp_render cgnp_worker_service CLI11::CLI11)
install(TARGETS cgnp-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The simulation benchmark (cgnp-sim-bench).
if(CGNP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
