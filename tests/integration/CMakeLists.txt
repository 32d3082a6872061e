# Tests on the external streams (../shared/streams): label "conformance".
v3c_add_test(stream_test conformance stream_test.cpp)
v3c_add_test(manifest_test conformance manifest_test.cpp)
v3c_add_test(truncation_test conformance truncation_test.cpp)
v3c_add_test(cli_test conformance cli_test.cpp)
add_dependencies(cli_test v3c_cli)
include(${CMAKE_CURRENT_SOURCE_DIR}/tm_trace.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/vpcc_atlas.cmake OPTIONAL)
