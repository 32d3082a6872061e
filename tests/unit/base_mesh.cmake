# The base-mesh sub-bitstream (ISO/IEC 23090-29 Annex H): hand-built round trips of every
# structure, and bad input.
v3c_add_test(base_mesh_test unit base_mesh_test.cpp)
