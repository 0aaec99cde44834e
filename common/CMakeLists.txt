# Protobuf schemas shared by every binary.
add_library(cgnp_proto STATIC proto/network.proto proto/scenario.proto proto/training.proto)
protobuf_generate(TARGET cgnp_proto IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(cgnp_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cgnp_proto PUBLIC protobuf::libprotobuf)

# The build fingerprint workers advertise (common/util/build_info.h.in).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE CGNP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CGNP_GIT_COMMIT)
  set(CGNP_GIT_COMMIT "unknown-commit")
endif()
set(CGNP_SANITIZE_TAG "")
if(CGNP_SANITIZE)
  set(CGNP_SANITIZE_TAG " / sanitized")
endif()
configure_file(util/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/util/build_info.h @ONLY)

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
)
target_include_directories(cgnp_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cgnp_util PUBLIC protobuf::libprotobuf Threads::Threads nlohmann_json::nlohmann_json)

# The CGNP library: nodes, execution, genome, files. No Box2D, no DDS.
add_library(cgnp STATIC
  cgnp/allele_set.cc
  cgnp/variables.cc
  cgnp/network.cc
  cgnp/genome.cc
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
