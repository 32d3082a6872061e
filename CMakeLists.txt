cmake_minimum_required(VERSION 3.25)
project(v3c VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(V3C_WERROR "Treat warnings as errors" OFF)
option(V3C_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(V3C_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(V3C_SANITIZE_TEST_CODE
  "With V3C_SANITIZE or V3C_FUZZ, instrument the tests' own code too (else plain, at -O0)" OFF)
option(V3C_BUILD_TESTS "Build the tests" ON)
set(V3C_STREAMS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/streams" CACHE PATH
    "Directory of the external test streams (vpcc/, vdmc/, draco/, hevc/)")

include(GNUInstallDirs)
include(cmake/Options.cmake)

find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(syntax)
add_subdirectory(parser)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/decoder/CMakeLists.txt)
  add_subdirectory(decoder)
endif()
add_subdirectory(analyzer)
add_subdirectory(conformance)
add_subdirectory(cli)
add_subdirectory(streams)

enable_testing()
if(V3C_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# The fuzz targets' replay tools and their tests (on by default with the tests). The sanitizer
# stage of CI leaves them out: the fuzz stage runs the same code under ASan and UBSan.
option(V3C_FUZZ_REPLAY "Build the fuzz targets' replay tools and their tests" ON)
if((V3C_BUILD_TESTS AND V3C_FUZZ_REPLAY) OR V3C_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake)

# The benchmarks (bench/, scripts/bench*.sh). The sanitizer stage of CI leaves them out: they are
# no tests, and the warnings build compiles them.
option(V3C_BUILD_BENCH "Build the benchmarks" ON)
if(V3C_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
