# Resource limits end to end: real streams under the defaults, lowered limits, a crafted SPS, the
# CLI options and its peak memory on a crafted hostile stream (label "conformance").
v3c_add_test(limits_integration_test conformance limits_test.cpp)
target_link_libraries(limits_integration_test PRIVATE v3c::decoder v3c::analyzer)
add_dependencies(limits_integration_test v3c_cli)
