# Shared compile options for every target of the project: warnings, sanitizers, fuzzing.
add_library(v3c_warnings INTERFACE)
add_library(v3c::warnings ALIAS v3c_warnings)
target_compile_options(v3c_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>
  $<$<BOOL:${V3C_WERROR}>:$<BUILD_INTERFACE:-Werror>>)
# A unity build (CMAKE_UNITY_BUILD, as CI builds) includes source files into one another; GCC
# then warns of a class that one of them defines with members from its anonymous namespace, as
# it would in a header.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(v3c_warnings INTERFACE $<BUILD_INTERFACE:-Wno-subobject-linkage>)
endif()

add_library(v3c_options INTERFACE)
add_library(v3c::options ALIAS v3c_options)
# Bit-exact decoding (docs/hashes.md): no fused multiply-adds, as the reference decoder
# is built, whatever -march a build chooses.
target_compile_options(v3c_options INTERFACE $<BUILD_INTERFACE:-ffp-contract=off>)
# A program loads only the shared libraries it uses: a test of the syntax layer does not load
# libavcodec, Draco and their dependencies (under the sanitizers, loading them and checking them
# for leaks takes longer than most tests).
target_link_options(v3c_options INTERFACE $<BUILD_INTERFACE:LINKER:--as-needed>)
# The sanitizers instrument the code under test. The tests' own code (targets with the property
# V3C_TEST_CODE: v3c_test_code()) is compiled plain at -O0 unless V3C_SANITIZE_TEST_CODE: it is
# half of what a sanitizer build compiles and instrumenting it triples its compile time
# (docs/contributing.md). Every target links the runtimes.
set(v3c_test_code "$<BOOL:$<TARGET_PROPERTY:V3C_TEST_CODE>>")
set(v3c_instrumented "$<OR:$<BOOL:${V3C_SANITIZE_TEST_CODE}>,$<NOT:${v3c_test_code}>>")
if(V3C_SANITIZE)
  set(flags "-fsanitize=address$<COMMA>undefined;-fno-sanitize-recover=all;-fno-omit-frame-pointer")
  target_compile_options(v3c_options INTERFACE "$<BUILD_INTERFACE:$<${v3c_instrumented}:${flags}>>")
  target_link_options(v3c_options INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined -fno-sanitize-recover=all>)
endif()
if(V3C_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "V3C_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(flags "-fsanitize=fuzzer-no-link$<COMMA>address$<COMMA>undefined;-fno-omit-frame-pointer")
  target_compile_options(v3c_options INTERFACE "$<BUILD_INTERFACE:$<${v3c_instrumented}:${flags}>>")
  target_link_options(v3c_options INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()
if(V3C_SANITIZE OR V3C_FUZZ)
  target_compile_options(v3c_options INTERFACE
    "$<BUILD_INTERFACE:$<$<NOT:${v3c_instrumented}>:-O0>>")
endif()

# v3c_test_code(TARGET...): the targets are test code (above). Their sources see V3C_SANITIZED,
# 1 when the code they test runs under AddressSanitizer (slower, freed blocks in quarantine).
function(v3c_test_code)
  foreach(target ${ARGN})
    set_target_properties(${target} PROPERTIES V3C_TEST_CODE ON)
    if(V3C_SANITIZE OR V3C_FUZZ)
      target_compile_definitions(${target} PRIVATE V3C_SANITIZED=1)
    else()
      target_compile_definitions(${target} PRIVATE V3C_SANITIZED=0)
    endif()
  endforeach()
endfunction()
