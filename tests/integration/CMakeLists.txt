# Tests of whole commands and of the real streams (../shared/streams, V3C_STREAMS_DIR), label
# "streams": a test that needs the streams skips itself, saying so, when they are absent.

# Every stream parses and rewrites byte for byte; the MANIFEST's values; truncations.
v3c_add_test(stream_test streams stream_test.cpp)
v3c_add_test(stream_model_test streams stream_model_test.cpp)
v3c_add_test(manifest_test streams manifest_test.cpp)
v3c_add_test(truncation_test streams truncation_test.cpp)

# The command line: exit codes and outputs, and that no command loses a user's file.
v3c_add_test(cli_test streams cli_test.cpp)
add_dependencies(cli_test v3c_cli)
target_link_libraries(cli_test PRIVATE v3c::decoder)
v3c_add_test(data_safety_test streams data_safety_test.cpp)
add_dependencies(data_safety_test v3c_cli)
# Verdicts: errors on standard error, --strict, whole-stream checks, bounded reports.
v3c_add_test(verdicts_test streams verdicts_test.cpp)
add_dependencies(verdicts_test v3c_cli)

# Our element events against the bitstream traces of the V-DMC test model v14: sample-stream
# level, every V3C unit header, the whole VPS, and the atlas, base-mesh and AC-displacement
# sub-bitstreams.
v3c_add_test(tm_trace_test streams
  tm_trace_test.cpp
  tm_trace_sub_bitstreams.cpp
  tm_trace_atlas.cpp
  tm_trace_base_mesh.cpp
  tm_trace_displacement.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/tm_trace.cpp)

# The V-PCC streams' atlas data against the MANIFEST.
v3c_add_test(vpcc_atlas_conformance_test streams vpcc_atlas_test.cpp)
add_dependencies(vpcc_atlas_conformance_test v3c_cli)

# The video sub-bitstreams decoded with libavcodec against the MANIFEST's MD5s and the V-DMC
# reference decoder's picture logs.
v3c_add_test(video_test streams video_test.cpp)
target_link_libraries(video_test PRIVATE v3c::decoder)
add_dependencies(video_test v3c_cli)

# The HEVC parameter sets of the real streams' video units: parsing, rewriting, profiles and the
# coding tools they enable.
v3c_add_test(hevc_tools_test streams hevc_tools_test.cpp)
# v3c parse's VPS, SPS, PPS and slice segment headers against FFmpeg's trace_headers.
v3c_add_test(hevc_headers_test streams hevc_headers_test.cpp)
target_link_libraries(hevc_headers_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(hevc_headers_test v3c_cli)

# v3c stats: bit allocation totals, per-unit and per-frame bits against the MANIFEST and the
# reference decoder's syntax traces.
v3c_add_test(stats_test streams stats_test.cpp)
target_link_libraries(stats_test PRIVATE v3c::analyzer)
add_dependencies(stats_test v3c_cli)

# HEVC NAL units grouped into pictures: hand-made NAL sequences, every video unit of the streams
# against the MANIFEST and the V-DMC picture logs, and FFmpeg's ffprobe.
v3c_add_test(video_pictures_test streams video_pictures_test.cpp)
target_link_libraries(video_pictures_test PRIVATE v3c::decoder)

# v3c diff: self diffs, real pairs, one-bit flips and truncations.
v3c_add_test(diff_test streams diff_test.cpp)
target_link_libraries(diff_test PRIVATE v3c::analyzer)
add_dependencies(diff_test v3c_cli)

# The self-contained HTML report of `v3c stats --format html`: the page's structure and escaping,
# and, in headless Chromium (scripts/install-deps.sh), the charts and tables its script draws and
# the proof that the page makes no network request.
v3c_add_test(html_report_test streams html_report_test.cpp)
target_link_libraries(html_report_test PRIVATE v3c::analyzer nlohmann_json::nlohmann_json)
add_dependencies(html_report_test v3c_cli)

# Patch coherence: reference patches and placements against the V-DMC reference decoder's log,
# V-PCC patch covers against the decoded occupancy video.
v3c_add_test(patch_coherence_test streams patch_coherence_test.cpp)
target_link_libraries(patch_coherence_test PRIVATE v3c::analyzer v3c::decoder)

# The malformed-stream corpus: real streams with one declared corruption each, applied at test
# time, and the exact outcome of v3c parse (and stats, decode --video) on each. The cases are
# data, in tests/malformed/cases.json; see docs/malformed.md.
v3c_add_test(malformed_test streams malformed_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/malformed/layout.cpp ${PROJECT_SOURCE_DIR}/tests/malformed/corrupt.cpp)
target_include_directories(malformed_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(malformed_test PRIVATE
  V3C_MALFORMED_CASES="${PROJECT_SOURCE_DIR}/tests/malformed/cases.json")
add_dependencies(malformed_test v3c_cli)
# A new case is a new test: the executable (and so the list of tests) follows the table.
set_source_files_properties(malformed_test.cpp PROPERTIES
  OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/tests/malformed/cases.json)

# Resource limits end to end: real streams under the defaults, lowered limits, a crafted SPS, the
# CLI options and its peak memory on a crafted hostile stream.
v3c_add_test(limits_integration_test streams limits_test.cpp)
target_link_libraries(limits_integration_test PRIVATE v3c::decoder v3c::analyzer)
add_dependencies(limits_integration_test v3c_cli)

# The V-DMC atlas decoding process: the tile logs we write from our decoded atlas frames against
# the reference decoder's, on every V-DMC stream.
v3c_add_test(atlas_decoding_test streams atlas_decoding_test.cpp)
target_link_libraries(atlas_decoding_test PRIVATE v3c::decoder)

# Frame assembly: frames in output order with their atlas frame, base-mesh submeshes, patches
# and pictures against the reference decoder's logs and the V-PCC MANIFEST.
v3c_add_test(frame_assembly_test streams frame_assembly_test.cpp)
target_link_libraries(frame_assembly_test PRIVATE v3c::decoder)

# Base-mesh decoding: the Draco submeshes against the reference decoder's log; every submesh
# decoded or saying why.
v3c_add_test(base_mesh_decoding_test streams base_mesh_decoding_test.cpp)
target_link_libraries(base_mesh_decoding_test PRIVATE v3c::decoder)

# The atlas, tile and base-mesh logs we write, byte for byte the reference decoder's.
v3c_add_test(conformance_logs_test streams conformance_logs_test.cpp)
target_link_libraries(conformance_logs_test PRIVATE v3c::decoder)

# MPEG Edgebreaker's entropy layer against the test model's decoder on every payload.
v3c_add_test(edgebreaker_symbols_test streams edgebreaker_symbols_test.cpp)
target_link_libraries(edgebreaker_symbols_test PRIVATE v3c::decoder)

# Draco through libdraco against Debian's draco_decoder: the Draco test files and s7.
v3c_add_test(draco_test streams draco_test.cpp)
target_link_libraries(draco_test PRIVATE v3c::decoder)

# Our decoding against the reference decoder's per-stage dumps (stages/ of six streams).
v3c_add_test(stage_dumps_test streams stage_dumps_test.cpp)
target_link_libraries(stage_dumps_test PRIVATE v3c::decoder)

# Frame reconstruction against the reference decoder's mesh-frame logs.
v3c_add_test(reconstruction_test streams reconstruction_test.cpp)
target_link_libraries(reconstruction_test PRIVATE v3c::decoder)

# v3c conform on suites: the shipped V-DMC suite, manifests made by --make-suite, an external
# decoder, every verdict.
v3c_add_test(conformance_runner_test streams conformance_runner_test.cpp)
add_dependencies(conformance_runner_test v3c_cli v3c_make_negative_suite)
target_compile_definitions(conformance_runner_test PRIVATE
  V3C_MALFORMED_CASES="${PROJECT_SOURCE_DIR}/tests/malformed/cases.json"
  V3C_MAKE_NEGATIVE_SUITE="$<TARGET_FILE:v3c_make_negative_suite>")

# The negative suite's streams and manifest, made from the malformed corpus
# (scripts/make-negative-suite.sh).
add_executable(v3c_make_negative_suite ${PROJECT_SOURCE_DIR}/tests/malformed/make_negative_suite.cpp
  ${PROJECT_SOURCE_DIR}/tests/malformed/layout.cpp ${PROJECT_SOURCE_DIR}/tests/malformed/corrupt.cpp)
target_include_directories(v3c_make_negative_suite PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(v3c_make_negative_suite PRIVATE v3c::parser fmt::fmt
  nlohmann_json::nlohmann_json v3c::warnings)
v3c_test_code(v3c_make_negative_suite)

# Decoded atlas information hash SEI messages: made by rewrite --hash-sei with the reference
# decoders' MD5s, verified by check and conform.
v3c_add_test(atlas_hash_sei_test streams atlas_hash_sei_test.cpp)
target_link_libraries(atlas_hash_sei_test PRIVATE v3c::decoder)
add_dependencies(atlas_hash_sei_test v3c_cli)
