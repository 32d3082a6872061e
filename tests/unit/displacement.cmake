# The AC-displacement sub-bitstream (ISO/IEC 23090-29 Annex J): hand-built round trips of every
# structure, and bad input.
v3c_add_test(displacement_test unit displacement_test.cpp)
