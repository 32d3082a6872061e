# v3c::conformance: the conformance runner's comparisons (the reference decoder's logs, key by
# key).
add_library(v3c_conformance src/log_comparison.cpp)
add_library(v3c::conformance ALIAS v3c_conformance)
set_target_properties(v3c_conformance PROPERTIES EXPORT_NAME conformance OUTPUT_NAME v3c_conformance)
target_include_directories(v3c_conformance PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_conformance PRIVATE fmt::fmt v3c::warnings)
