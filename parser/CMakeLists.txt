add_library(v3c_parser
  src/annexb.cpp
  src/component_presence.cpp
  src/input_file.cpp
  src/stream.cpp
  src/stream_check.cpp
  src/stream_parser.cpp
  src/stream_writer.cpp)
add_library(v3c::parser ALIAS v3c_parser)
set_target_properties(v3c_parser PROPERTIES EXPORT_NAME parser OUTPUT_NAME v3c_parser)
target_include_directories(v3c_parser PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_parser PUBLIC v3c::syntax PRIVATE v3c::warnings)
