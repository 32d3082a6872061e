# The parse fuzz target: a libFuzzer binary with V3C_FUZZ (clang), always a replay tool.
add_executable(parse_fuzz_replay parse_fuzzer.cpp)
target_link_libraries(parse_fuzz_replay PRIVATE v3c::parser v3c::warnings)
# Replays the committed regression inputs and the bundled example on every test run.
add_test(NAME parse_fuzz_replay
  COMMAND parse_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/streams/example)
set_tests_properties(parse_fuzz_replay PROPERTIES LABELS fuzz)

if(V3C_FUZZ)
  add_executable(parse_fuzzer parse_fuzzer.cpp)
  target_compile_definitions(parse_fuzzer PRIVATE V3C_LIBFUZZER)
  target_link_libraries(parse_fuzzer PRIVATE v3c::parser v3c::warnings)
  target_link_options(parse_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
