add_executable(cgnp-worker
  main.cc
  cli/network_commands.cc
  cli/genome_file.cc
)
target_include_directories(cgnp-worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp-worker PRIVATE cgnp CLI11::CLI11)
