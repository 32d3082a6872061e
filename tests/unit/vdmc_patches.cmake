# The V-DMC mesh patch data units: hand-built patches of every kind through Writer, Reader and
# Writer, and the failures (truncation, wrong kind, reserved modes).
v3c_add_test(vdmc_patches_test unit vdmc_patches_test.cpp)
