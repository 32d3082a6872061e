# Resource limits in the Reader and the stream parser, with crafted hostile streams (label "unit").
v3c_add_test(limits_test unit limits_test.cpp)
