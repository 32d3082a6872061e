# v3c diff on the external streams: self diffs, real pairs, one-bit flips and truncations,
# checked against the file bytes and the MANIFEST (label "conformance").
v3c_add_test(diff_test conformance diff_test.cpp)
target_link_libraries(diff_test PRIVATE v3c::analyzer)
add_dependencies(diff_test v3c_cli)
