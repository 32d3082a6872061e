# Shared compile options for every target of the project: warnings, sanitizers, fuzzing.
add_library(v3c_warnings INTERFACE)
add_library(v3c::warnings ALIAS v3c_warnings)
target_compile_options(v3c_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>
  $<$<BOOL:${V3C_WERROR}>:$<BUILD_INTERFACE:-Werror>>)

add_library(v3c_options INTERFACE)
add_library(v3c::options ALIAS v3c_options)
if(V3C_SANITIZE)
  target_compile_options(v3c_options INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer>)
  target_link_options(v3c_options INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined -fno-sanitize-recover=all>)
endif()
if(V3C_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "V3C_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  target_compile_options(v3c_options INTERFACE
    $<BUILD_INTERFACE:-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer>)
  target_link_options(v3c_options INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()
