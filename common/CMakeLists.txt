# Protobuf schemas shared by every binary.
add_library(cgnp_proto STATIC proto/network.proto proto/scenario.proto)
protobuf_generate(TARGET cgnp_proto IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(cgnp_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cgnp_proto PUBLIC protobuf::libprotobuf)

# Small utilities with no project dependencies.
add_library(cgnp_util STATIC
  util/big_uint.cc
  util/text_file.cc
  util/random.cc
  util/text_proto.cc
)
target_include_directories(cgnp_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp_util PUBLIC protobuf::libprotobuf)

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
  cgnp/describe.cc
  cgnp/nodes/if_statement.cc
  cgnp/nodes/set_wheels.cc
  cgnp/nodes/fuzzy_logic.cc
  cgnp/nodes/sub_network.cc
  cgnp/nodes/branch.cc
)
target_include_directories(cgnp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgnp PUBLIC cgnp_proto cgnp_util nlohmann_json::nlohmann_json PRIVATE PkgConfig::FUZZYLITE pugixml::pugixml)
