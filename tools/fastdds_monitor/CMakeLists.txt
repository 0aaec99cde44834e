# cgnp-fastdds-monitor: a third-party monitor over eProsima Fast DDS 2.x (README "Watching a
# run"), built only when CMake finds Fast DDS and fastddsgen (Debian: libfastrtps-dev,
# fastddsgen; scripts/packages.txt, test section). Its types are generated at build time by
# fastddsgen from idl/cgnp.idl as it is (no -cs: the IDL's identifiers differ
# case-insensitively too), so the build itself checks that fastddsgen accepts the IDL.
# CGNP_FASTDDS_MONITOR (a global property) is its path for the tests, empty without it.
find_package(fastrtps QUIET)
find_package(fastcdr QUIET)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen)
set_property(GLOBAL PROPERTY CGNP_FASTDDS_MONITOR "")
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND OR NOT FASTDDSGEN_EXECUTABLE)
  message(STATUS "Fast DDS or fastddsgen not found: cgnp-fastdds-monitor is not built")
  return()
endif()

set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated ${generated_dir}/cgnp.h ${generated_dir}/cgnp.cxx
              ${generated_dir}/cgnpPubSubTypes.h ${generated_dir}/cgnpPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${generated_dir} ${PROJECT_SOURCE_DIR}/idl/cgnp.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/cgnp.idl
  COMMENT "fastddsgen: Fast DDS types from idl/cgnp.idl"
  VERBATIM)

# The generated code, apart, so that its warnings are fastddsgen's, not ours.
add_library(cgnp_fastdds_types STATIC ${generated_dir}/cgnp.cxx ${generated_dir}/cgnpPubSubTypes.cxx)
target_include_directories(cgnp_fastdds_types SYSTEM PUBLIC ${generated_dir})
target_link_libraries(cgnp_fastdds_types PUBLIC fastrtps fastcdr)
target_compile_options(cgnp_fastdds_types PRIVATE -w)

add_executable(cgnp-fastdds-monitor main.cc sample_json.cc asan_default_options.cc)
target_link_libraries(cgnp-fastdds-monitor PRIVATE cgnp_fastdds_types CLI11::CLI11 nlohmann_json::nlohmann_json)
set_property(GLOBAL PROPERTY CGNP_FASTDDS_MONITOR $<TARGET_FILE:cgnp-fastdds-monitor>)
