# v3c::conformance: the conformance runner (suite manifests, decoders under test in processes of
# their own, verdicts value by value, reports) and the reference decoder's logs compared key by
# key.
add_library(v3c_conformance
  src/decoder_output.cpp
  src/judge.cpp
  src/level_limits.cpp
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
# The HTML report's stylesheet and script, compiled in from their own files.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/conform_assets.hpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/conform_assets.hpp
    "-DNAMES=kConformCss\;kConformJs" "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/src/report/conform.css\;${CMAKE_CURRENT_SOURCE_DIR}/src/report/conform.js"
    -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/conform.css
    ${CMAKE_CURRENT_SOURCE_DIR}/src/report/conform.js ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding the conformance report's CSS and JavaScript")
target_sources(v3c_conformance PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/conform_assets.hpp)
target_include_directories(v3c_conformance PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
