# v3c stats: bit allocation totals, per-unit and per-frame bits against the MANIFEST and the
# V-DMC reference decoder's syntax traces (label "conformance").
v3c_add_test(stats_test conformance stats_test.cpp)
target_link_libraries(stats_test PRIVATE v3c::analyzer)
add_dependencies(stats_test v3c_cli)
