# Our element events against the bitstream traces of the V-DMC test model v14 (the 13 streams of
# ../shared/streams/vdmc/): sample-stream level, every V3C unit header, the whole VPS, and the
# atlas, base-mesh and AC-displacement sub-bitstreams.
v3c_add_test(tm_trace_test conformance
  tm_trace_test.cpp
  tm_trace_sub_bitstreams.cpp
  tm_trace_atlas.cpp
  tm_trace_base_mesh.cpp
  tm_trace_displacement.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/tm_trace.cpp)
