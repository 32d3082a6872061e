# v3c::decoder: decoding of the V3C video sub-bitstreams with FFmpeg's libavcodec, picture
# hashes, and the test model's YUV to RGB conversion with PNG output (OpenImageIO).
find_package(PkgConfig REQUIRED)
pkg_check_modules(V3C_AV REQUIRED IMPORTED_TARGET libavcodec libavutil)
# OpenImageIO through pkg-config: Debian 12's CMake package config of libopenimageio-dev names
# the command-line tools (/usr/bin/iconvert, ...) of another package and fails without them.
pkg_check_modules(V3C_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(v3c_decoder
  src/video/annexb_split.cpp
  src/video/hevc_tool_support.cpp
  src/video/picture.cpp
  src/video/picture_hash.cpp
  src/video/png_writer.cpp
  src/video/video_decoder.cpp
  src/video/yuv_to_rgb.cpp)
add_library(v3c::decoder ALIAS v3c_decoder)
set_target_properties(v3c_decoder PROPERTIES EXPORT_NAME decoder OUTPUT_NAME v3c_decoder)
target_include_directories(v3c_decoder PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_decoder
  PUBLIC v3c::parser
  PRIVATE PkgConfig::V3C_AV PkgConfig::V3C_OIIO v3c::warnings)
