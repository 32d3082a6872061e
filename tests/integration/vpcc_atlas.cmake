# The V-PCC streams' atlas data against ../shared/streams/MANIFEST.md (label "conformance").
v3c_add_test(vpcc_atlas_conformance_test conformance vpcc_atlas_test.cpp)
add_dependencies(vpcc_atlas_conformance_test v3c_cli)
