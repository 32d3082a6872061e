# V-PCC atlas structures built by hand: round trips and failures (label "unit").
v3c_add_test(vpcc_atlas_test unit vpcc_atlas_test.cpp)
