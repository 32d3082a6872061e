# The bit allocation sink fed events by hand: its roll-up against a tally of the events, its
# patch-mode rows against the spec's mode tables (label "unit").
v3c_add_test(bit_allocation_test unit bit_allocation_test.cpp)
target_link_libraries(bit_allocation_test PRIVATE v3c::analyzer)
