cmake_minimum_required(VERSION 3.25)
project(cgnp VERSION 0.1.0 LANGUAGES C CXX)   # C: idlc generates C sources

# First, so that every folder may add its tests (BUILD_TESTING, ON unless -DBUILD_TESTING=OFF).
include(CTest)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Results must agree bit for bit across machines: no -march=native, no -ffast-math, and no
# fused multiply-add contraction that one compiler or CPU would do and another would not.
add_compile_options(-Wall -Wextra -ffp-contract=off)

option(CGNP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CGNP_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ${BUILD_TESTING})
if(CGNP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from Debian's packages (scripts/packages.txt).
find_package(CycloneDDS REQUIRED)   # CycloneDDS::ddsc, idlc_generate()
find_package(box2d REQUIRED)        # box2d::box2d
find_package(Protobuf REQUIRED)     # protobuf::libprotobuf, protobuf_generate()
find_package(spdlog REQUIRED)       # spdlog::spdlog
find_package(CLI11 REQUIRED)        # CLI11::CLI11
find_package(pugixml REQUIRED)      # pugixml::pugixml
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)   # the dashboard's HTTP server
# Only for tests and benchmarks: a product build needs neither.
if(BUILD_TESTING)
  find_package(GTest REQUIRED)      # GTest::gtest_main, GTest::gmock
endif()
if(CGNP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)  # benchmark::benchmark
endif()

add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(coordinator)
add_subdirectory(tools/fastdds_monitor)   # only where Fast DDS is installed
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# `cmake --install`: the two programs, the configs they fall back to (DDS configs, stage
# configs, networks, scenarios) in share/cgnp, and the container entry point.
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgnp)
install(PROGRAMS scripts/container_entrypoint.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME cgnp-entrypoint)
