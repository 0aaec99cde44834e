# Protobuf schemas shared by every binary.
add_library(cgnp_proto STATIC proto/network.proto proto/scenario.proto proto/training.proto)
protobuf_generate(TARGET cgnp_proto IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(cgnp_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cgnp_proto PUBLIC protobuf::libprotobuf)

# The build fingerprint workers advertise (common/util/build_info.h.in), computed at build
# time by cmake/build_fingerprint.cmake on every build: a hash of the evaluator's sources, the
# toolchain and the build type; the commit beside it, for information. TOOLCHAIN is shown in
# the fingerprint, FLAGS only hashed.
set(cgnp_config_flags "")
if(CMAKE_BUILD_TYPE)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" cgnp_build_type)
  set(cgnp_config_flags "${CMAKE_CXX_FLAGS_${cgnp_build_type}}")
endif()
get_directory_property(cgnp_compile_options COMPILE_OPTIONS)
string(REPLACE ";" " " cgnp_compile_options "${cgnp_compile_options}")
# Debian's fuzzylite.pc states no version: the shared library's file name does.
set(cgnp_fuzzylite_version "${FUZZYLITE_VERSION}")
if(NOT cgnp_fuzzylite_version)
  find_library(cgnp_fuzzylite_library fuzzylite)
  get_filename_component(cgnp_fuzzylite_file "${cgnp_fuzzylite_library}" REALPATH)
  string(REGEX REPLACE "^.*\\.so\\.?" "" cgnp_fuzzylite_version "${cgnp_fuzzylite_file}")
endif()
set(cgnp_toolchain "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} / box2d ${box2d_VERSION} / protobuf ${Protobuf_VERSION} / fuzzylite ${cgnp_fuzzylite_version} / ${CMAKE_SYSTEM_PROCESSOR}")
if(CGNP_SANITIZE)
  string(APPEND cgnp_toolchain " / sanitized")
endif()
set(cgnp_build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/util/build_info.h)
add_custom_target(cgnp_build_info ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/util/build_info.h.in -DOUTPUT=${cgnp_build_info}
          "-DTOOLCHAIN=${cgnp_toolchain}"
          "-DFLAGS=${CMAKE_CXX_FLAGS} ${cgnp_config_flags} ${cgnp_compile_options} C++${CMAKE_CXX_STANDARD}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_fingerprint.cmake
  BYPRODUCTS ${cgnp_build_info}
  COMMENT "Build fingerprint"
  VERBATIM)

# Small utilities with no project dependencies.
add_library(cgnp_util STATIC
  util/big_uint.cc
  util/text_file.cc
  util/input_file.cc
  util/utf8.cc
  util/message_checks.cc
  util/random.cc
  util/text_proto.cc
  util/thread_pool.cc
  util/json_text.cc
  util/log_limiter.cc
  util/output_error.cc
  util/number_text.cc
  util/child_process.cc
  task/synthetic_cost.cc
)
target_include_directories(cgnp_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cgnp_util PUBLIC protobuf::libprotobuf Threads::Threads nlohmann_json::nlohmann_json)
add_dependencies(cgnp_util cgnp_build_info)

# The CGNP library: nodes, execution, genome, files. No Box2D, no DDS.
add_library(cgnp STATIC
  cgnp/allele_set.cc
  cgnp/variables.cc
  cgnp/network.cc
  cgnp/genome.cc
  cgnp/effective_genome.cc
  cgnp/trace.cc
  cgnp/node_types.cc
  cgnp/network_io.cc
  cgnp/thesis_xml.cc
  cgnp/thesis_networks.cc
  cgnp/describe.cc
  cgnp/nodes/if_statement.cc
  cgnp/nodes/set_wheels.cc
  cgnp/nodes/fuzzy_logic.cc
  cgnp/nodes/fuzzy_fast_path.cc
  cgnp/nodes/sub_network.cc
  cgnp/nodes/branch.cc
)
target_include_directories(cgnp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp PUBLIC cgnp_proto cgnp_util nlohmann_json::nlohmann_json PRIVATE PkgConfig::FUZZYLITE pugixml::pugixml)

# DDS: the topic types from idl/ (type information kept for XTypes-aware tools) and thin
# RAII wrappers over Cyclone's C API.
idlc_generate(TARGET cgnp_idl FILES ${PROJECT_SOURCE_DIR}/idl/cgnp.idl DEFAULT_EXTENSIBILITY final)
add_library(cgnp_dds STATIC
  dds/dds_config.cc
  dds/topics.cc
  dds/message_conversion.cc
  dds/messages.cc
  dds/writer_identity.cc
)
target_include_directories(cgnp_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_dds PUBLIC cgnp_idl CycloneDDS::ddsc cgnp_util PRIVATE pugixml::pugixml)
