# Benchmark helpers; run the benchmark with scripts/bench.sh.
add_executable(v3c_make_big_stream make_big_stream.cpp)
target_link_libraries(v3c_make_big_stream PRIVATE v3c::parser v3c::warnings)
add_executable(v3c_atlas_bench atlas_bench.cpp)
target_link_libraries(v3c_atlas_bench PRIVATE v3c::parser v3c::warnings)
if(TARGET v3c::decoder)
  add_executable(v3c_video_bench video_bench.cpp)
  target_link_libraries(v3c_video_bench PRIVATE v3c::decoder v3c::warnings)
endif()
