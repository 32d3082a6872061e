# video_pictures: HEVC NAL units grouped into pictures, on hand-made NAL sequences, on every video
# unit of the streams against the MANIFEST and the V-DMC picture logs, and against FFmpeg's
# ffprobe (label "conformance").
v3c_add_test(video_pictures_test conformance video_pictures_test.cpp)
target_link_libraries(video_pictures_test PRIVATE v3c::analyzer)
