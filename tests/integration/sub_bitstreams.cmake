# The HEVC parameter sets of the real streams' video units: parsing, rewriting, profiles and
# the coding tools they enable (label "conformance").
v3c_add_test(hevc_tools_test conformance hevc_tools_test.cpp)
