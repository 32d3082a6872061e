# The fuzz targets (docs/fuzzing.md). Each target <name>.cpp is a libFuzzer binary <name>_fuzzer
# with V3C_FUZZ (clang), and a replay tool <name>_replay when the tests are built with
# V3C_FUZZ_REPLAY; each replay tool replays its committed regressions (regressions/<name>/) and
# the bundled example on every test run, with structure-aware mutations of them.
set(V3C_FUZZ_SYNTAX_TARGETS v3c_stream atlas_data common_atlas_data base_mesh_data
  displacement_data edgebreaker draco motion ac_displacement)
set(V3C_FUZZ_VIDEO_TARGETS video_unit decoder frames)
set(V3C_FUZZ_ANALYZER_TARGETS stats)
set(V3C_FUZZ_TARGETS ${V3C_FUZZ_SYNTAX_TARGETS} ${V3C_FUZZ_VIDEO_TARGETS}
  ${V3C_FUZZ_ANALYZER_TARGETS})

# The bundled example stream as a C array: the VPS the single-unit targets take as context.
set(example ${PROJECT_SOURCE_DIR}/streams/example/example.v3c)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${example})
file(READ ${example} example_hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," example_hex "${example_hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n"
  example_hex "${example_hex}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/example_stream.inc "${example_hex}\n")

# What the targets share, compiled once: the syntax-level targets and the mutations.
add_library(v3c_fuzz_support STATIC fuzz_support.cpp structure_mutation.cpp)
target_include_directories(v3c_fuzz_support PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(v3c_fuzz_support PUBLIC v3c::parser PRIVATE v3c::warnings)

function(v3c_fuzz_target name)
  set(libs v3c_fuzz_support v3c::warnings)
  if(name IN_LIST V3C_FUZZ_VIDEO_TARGETS OR name MATCHES "^(edgebreaker|motion|ac_displacement)$")
    list(APPEND libs v3c::decoder)
  endif()
  if(name IN_LIST V3C_FUZZ_ANALYZER_TARGETS)
    list(APPEND libs v3c::analyzer)
  endif()
  if(V3C_BUILD_TESTS AND V3C_FUZZ_REPLAY)
    add_executable(${name}_replay ${name}.cpp fuzz_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${libs})
    # The seeds of the bundled example (fuzz_seeds) and the committed regressions.
    set(inputs ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    if(name STREQUAL "stats" OR name STREQUAL "frames")  # what v3c_stream reads: its regressions too
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/v3c_stream)
    endif()
    if(name STREQUAL "edgebreaker")  # the test vectors of what no stream codes (normals, ...)
      file(GLOB vectors ${PROJECT_SOURCE_DIR}/tests/data/edgebreaker/*.eb)
      list(APPEND inputs ${vectors})
    endif()
    add_test(NAME fuzz_${name} COMMAND ${name}_replay --mutate 20 ${inputs})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300
      FIXTURES_REQUIRED fuzz_seeds)
  endif()
  if(V3C_FUZZ)
    add_executable(${name}_fuzzer ${name}.cpp)
    target_compile_definitions(${name}_fuzzer PRIVATE V3C_LIBFUZZER)
    target_link_libraries(${name}_fuzzer PRIVATE ${libs})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

foreach(name ${V3C_FUZZ_TARGETS})
  v3c_fuzz_target(${name})
endforeach()

# Splits streams into per-target seeds (scripts/fuzz.sh runs it on every stream).
add_executable(v3c_fuzz_seed_extract seed_extract.cpp)
target_link_libraries(v3c_fuzz_seed_extract PRIVATE v3c::parser v3c::decoder v3c::warnings)
if(V3C_BUILD_TESTS AND V3C_FUZZ_REPLAY)
  add_test(NAME fuzz_seeds COMMAND v3c_fuzz_seed_extract ${CMAKE_CURRENT_BINARY_DIR}/seeds
    ${example} ${PROJECT_SOURCE_DIR}/streams/example/texture.h265)
  set_tests_properties(fuzz_seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)
endif()
if(V3C_FUZZ)
  add_custom_target(v3c_fuzzers)
  foreach(name ${V3C_FUZZ_TARGETS})
    add_dependencies(v3c_fuzzers ${name}_fuzzer)
  endforeach()
endif()
