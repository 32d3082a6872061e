# v3c::analyzer: where the bits go (bit allocation roll-ups, frames, pictures, report writers),
# stream diff and element selection.
add_library(v3c_analyzer
  src/bit_allocation.cpp
  src/bit_allocation_frames.cpp
  src/bit_node.cpp
  src/element_select.cpp
  src/select_where.cpp
  src/html_report.cpp
  src/patch_tracker.cpp
  src/stats_analysis.cpp
  src/stats_output.cpp
  src/stats_text.cpp
  src/stats_tables.cpp
  src/stream_diff.cpp
  src/stream_diff_json.cpp
  src/stream_diff_text.cpp)
add_library(v3c::analyzer ALIAS v3c_analyzer)
# The HTML report's stylesheet and script, compiled in from their own files.
set(V3C_REPORT_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.css
  ${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp
    "-DNAMES=kCss\;kJs" "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.css\;${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.js"
    -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${V3C_REPORT_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding the HTML report's CSS and JavaScript")
target_sources(v3c_analyzer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp)
target_include_directories(v3c_analyzer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(v3c_analyzer PROPERTIES EXPORT_NAME analyzer OUTPUT_NAME v3c_analyzer)
target_include_directories(v3c_analyzer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_analyzer PUBLIC v3c::decoder nlohmann_json::nlohmann_json PRIVATE fmt::fmt v3c::warnings)
