# Unit tests, label "unit": structures built by hand, components fed by hand. Some also read the
# real streams where they have the cases (they skip that part, saying so, without them).

# The bit reader and writer, RBSP extraction, the visitors, the sinks, and round trips of the
# V3C unit and atlas structures.
v3c_add_test(syntax_unit_test unit
  bit_io_test.cpp
  rbsp_test.cpp
  visitor_test.cpp
  sinks_test.cpp
  v3c_roundtrip_test.cpp
  atlas_roundtrip_test.cpp)

# The bundled example stream is what its generator makes.
v3c_add_test(example_test unit example_test.cpp)
add_dependencies(example_test v3c_make_example)

# SEI messages of the atlas sub-bitstream (ISO/IEC 23090-5 8.3.6.4, 8.3.8, Annex F; V-DMC
# registered SEI): round trips, truncation, unknown payloads, the SEI NAL units of the streams.
v3c_add_test(sei_test unit sei_test.cpp)

# The V-DMC mesh patch data units of every kind, and their failures.
v3c_add_test(vdmc_patches_test unit vdmc_patches_test.cpp)

# V-PCC atlas structures: round trips and failures.
v3c_add_test(vpcc_atlas_test unit vpcc_atlas_test.cpp)

# The base-mesh log's layout and the mesh MD5, by hand-made frames.
v3c_add_test(base_mesh_log_test unit base_mesh_log_test.cpp)
target_link_libraries(base_mesh_log_test PRIVATE v3c::decoder)

# Raw video file layouts from their names (FFmpeg's pixel formats).
v3c_add_test(raw_video_test unit raw_video_test.cpp)
target_link_libraries(raw_video_test PRIVATE v3c::decoder)

# The OBJ and PLY files of decoded meshes, by a hand-made mesh.
v3c_add_test(mesh_files_test unit mesh_files_test.cpp)
target_link_libraries(mesh_files_test PRIVATE v3c::decoder)

# The base-mesh (Annex H) and AC-displacement (Annex J) sub-bitstreams: every structure, and bad
# input.
v3c_add_test(base_mesh_test unit base_mesh_test.cpp)
v3c_add_test(displacement_test unit displacement_test.cpp)

# Static-mesh coding payloads (MPEG Edgebreaker, Annex I; the Draco header): round trips,
# truncation, every intra submesh payload and Draco file of the streams, the Draco headers checked
# against Debian's libdraco (linked here only).
find_package(draco CONFIG QUIET)
if(TARGET draco::draco)
  set(V3C_DRACO_LIBRARY draco::draco)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(V3C_DRACO REQUIRED IMPORTED_TARGET draco)
  set(V3C_DRACO_LIBRARY PkgConfig::V3C_DRACO)
endif()
v3c_add_test(mesh_codec_test unit mesh_codec_test.cpp)
target_link_libraries(mesh_codec_test PRIVATE ${V3C_DRACO_LIBRARY})

# MPEG Edgebreaker decoding of normals, signalled duplicates and reverse unification against test
# vectors of the test model's standalone codec (tests/data/edgebreaker).
v3c_add_test(edgebreaker_vectors_test unit edgebreaker_vectors_test.cpp)

# HEVC parameter sets: round trips, tools, failures.
v3c_add_test(hevc_test unit hevc_test.cpp)

# Element selection (v3c parse --select): patterns, matching, the match writers, the command line.
v3c_add_test(element_select_test unit element_select_test.cpp)
target_link_libraries(element_select_test PRIVATE v3c::analyzer)
add_dependencies(element_select_test v3c_cli)

# Resource limits in the Reader and the stream parser, with crafted hostile streams.
v3c_add_test(limits_test unit limits_test.cpp)

# The analyzer's paged row store against std::vector; output order in bounded memory against
# std::stable_sort.
v3c_add_test(row_store_test unit row_store_test.cpp)
target_link_libraries(row_store_test PRIVATE v3c::analyzer)
v3c_add_test(output_order_test unit output_order_test.cpp)
target_link_libraries(output_order_test PRIVATE v3c::analyzer)

# The bit allocation sink: its roll-up against a tally of the events, its patch-mode rows against
# the spec's mode tables.
v3c_add_test(bit_allocation_test unit bit_allocation_test.cpp)
target_link_libraries(bit_allocation_test PRIVATE v3c::analyzer)

# The arithmetic-coded displacement decoder on hand-made data units, and bad input.
v3c_add_test(displacement_decoding_test unit displacement_decoding_test.cpp)
target_link_libraries(displacement_decoding_test PRIVATE v3c::decoder)

# Zippering on hand-made submeshes.
v3c_add_test(zippering_test unit zippering_test.cpp)
target_link_libraries(zippering_test PRIVATE v3c::decoder)

# Conformance logs compared key by key (v3c conform).
v3c_add_test(log_comparison_test unit log_comparison_test.cpp)
target_link_libraries(log_comparison_test PRIVATE v3c::conformance)
v3c_add_test(log_entries_test unit log_entries_test.cpp)
target_link_libraries(log_entries_test PRIVATE v3c::conformance)

# The decoder's binary arithmetic decoder (a private header) against the model's procedure.
v3c_add_test(arithmetic_decoder_test unit arithmetic_decoder_test.cpp)
target_link_libraries(arithmetic_decoder_test PRIVATE v3c::decoder)
target_include_directories(arithmetic_decoder_test PRIVATE ${PROJECT_SOURCE_DIR}/decoder/src)
