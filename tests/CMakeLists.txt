find_package(GTest REQUIRED)
include(GoogleTest)

# Test support: where the external streams are (one configurable directory, V3C_STREAMS_DIR,
# overridable at run time by the environment variable of the same name).
add_library(v3c_test_support STATIC support/streams.cpp support/cli.cpp support/picture_log.cpp
  support/round_trip.cpp support/archive.cpp support/ply.cpp support/stage_dumps.cpp
  support/html_page.cpp support/tile_log.cpp)
target_include_directories(v3c_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(v3c_test_support PUBLIC
  V3C_STREAMS_DIR_DEFAULT="${V3C_STREAMS_DIR}"
  V3C_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  V3C_BINARY_DIR="${PROJECT_BINARY_DIR}"
  V3C_CLI_PATH="$<TARGET_FILE:v3c_cli>"
  V3C_CMAKE_COMMAND="${CMAKE_COMMAND}")
target_link_libraries(v3c_test_support PUBLIC v3c::parser v3c::decoder GTest::gtest PRIVATE v3c::warnings)
v3c_test_code(v3c_test_support)

# v3c_add_test(NAME LABEL SOURCES...): one GoogleTest executable, its tests discovered by CTest.
function(v3c_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE v3c_test_support GTest::gtest_main v3c::warnings)
  v3c_test_code(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)

# cmake --install gives a usable package: a consumer project finds it with find_package(v3c).
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_consumer PROPERTIES LABELS unit TIMEOUT 300)
