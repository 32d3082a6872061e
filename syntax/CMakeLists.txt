add_library(v3c_syntax
  src/atlas_names.cpp
  src/base_mesh_names.cpp
  src/bit_reader.cpp
  src/bit_writer.cpp
  src/displacement_names.cpp
  src/event.cpp
  src/frame_order.cpp
  src/hevc_names.cpp
  src/hevc_parameter_sets.cpp
  src/hevc_tools.cpp
  src/html_text.cpp
  src/json_sink.cpp
  src/mesh_codec_names.cpp
  src/names.cpp
  src/rbsp.cpp
  src/sei.cpp
  src/stats_sink.cpp
  src/status.cpp
  src/text_sinks.cpp
  src/v3c_parameter_set.cpp
  src/v3c_unit.cpp
  src/visitor.cpp)
add_library(v3c::syntax ALIAS v3c_syntax)
set_target_properties(v3c_syntax PROPERTIES EXPORT_NAME syntax OUTPUT_NAME v3c_syntax)
target_include_directories(v3c_syntax PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_syntax
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json v3c::options
  PRIVATE v3c::warnings)
