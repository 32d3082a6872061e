# v3c::conformance: the conformance runner (suite manifests, decoders under test in processes of
# their own, verdicts value by value, reports) and the reference decoder's logs compared key by
# key.
add_library(v3c_conformance
  src/decoder_output.cpp
  src/judge.cpp
  src/log_comparison.cpp
  src/log_entries.cpp
  src/log_files.cpp
  src/reports.cpp
  src/runner.cpp
  src/suite.cpp)
add_library(v3c::conformance ALIAS v3c_conformance)
set_target_properties(v3c_conformance PROPERTIES EXPORT_NAME conformance OUTPUT_NAME v3c_conformance)
target_include_directories(v3c_conformance PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_conformance PUBLIC v3c::syntax PRIVATE v3c::decoder fmt::fmt
  nlohmann_json::nlohmann_json v3c::warnings)
