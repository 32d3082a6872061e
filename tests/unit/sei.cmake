# SEI messages of the atlas sub-bitstream (ISO/IEC 23090-5 8.3.6.4, 8.3.8, Annex F; V-DMC
# registered SEI): hand-built round trips, truncation, unknown payloads, and the SEI NAL units of
# the external streams.
v3c_add_test(sei_test unit sei_test.cpp)
