# Element selection (v3c parse --select): patterns, matching on hand-built events, the match
# writers, and the command line on the real streams (label "unit").
v3c_add_test(element_select_test unit element_select_test.cpp)
target_link_libraries(element_select_test PRIVATE v3c::analyzer)
add_dependencies(element_select_test v3c_cli)
