# The video sub-bitstreams decoded with libavcodec against the MANIFEST's MD5s and the V-DMC
# reference decoder's picture logs (label "conformance").
v3c_add_test(video_test conformance video_test.cpp)
target_link_libraries(video_test PRIVATE v3c::decoder)
add_dependencies(video_test v3c_cli)
