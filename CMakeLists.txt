cmake_minimum_required(VERSION 3.25)
project(argus VERSION 0.1.0 LANGUAGES C CXX)

# Argus: space-catalog maintenance service. See README.md and ../shared/docs/DESIGN.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ARGUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARGUS_BUILD_TESTS "Build the tests" ON)
option(ARGUS_BUILD_BENCH "Build the benchmarks under tools/bench" ON)
option(ARGUS_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ArgusBuild)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_subdirectory(proto)
add_subdirectory(libs)
add_subdirectory(services)
add_subdirectory(tools)

if(ARGUS_BUILD_TESTS OR ARGUS_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
