# HEVC parameter sets built by hand: round trips, tools, failures (label "unit").
v3c_add_test(hevc_test unit hevc_test.cpp)
