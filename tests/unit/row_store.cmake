# The analyzer's paged row store: against std::vector under the same operations (label "unit").
v3c_add_test(row_store_test unit row_store_test.cpp)
target_link_libraries(row_store_test PRIVATE v3c::analyzer)
# Output order in bounded memory: against std::stable_sort.
v3c_add_test(output_order_test unit output_order_test.cpp)
target_link_libraries(output_order_test PRIVATE v3c::analyzer)
