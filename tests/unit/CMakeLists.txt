v3c_add_test(syntax_unit_test unit
  bit_io_test.cpp
  rbsp_test.cpp
  visitor_test.cpp
  sinks_test.cpp
  v3c_roundtrip_test.cpp
  atlas_roundtrip_test.cpp)
v3c_add_test(example_test unit example_test.cpp)
add_dependencies(example_test v3c_make_example)
include(${CMAKE_CURRENT_SOURCE_DIR}/sei.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/vdmc_patches.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/vpcc_atlas.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/base_mesh.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/displacement.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/mesh_codec.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/hevc.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/element_select.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/limits.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/row_store.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bit_allocation.cmake OPTIONAL)
