# Patch coherence: reference patches and placements against the V-DMC reference decoder's log,
# V-PCC patch covers against the decoded occupancy video (label "conformance").
v3c_add_test(patch_coherence_test conformance patch_coherence_test.cpp)
target_link_libraries(patch_coherence_test PRIVATE v3c::analyzer v3c::decoder)
