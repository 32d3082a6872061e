# v3c::decoder: the V-DMC atlas decoding process and its conformance logs; decoding of the V3C
# video sub-bitstreams with FFmpeg's libavcodec, picture hashes, and the test model's YUV to RGB
# conversion with PNG output (libavcodec's PNG encoder). Images are read through the image module
# v3c_image.so (OpenImageIO), which the decoder loads only when it reads one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(V3C_AV REQUIRED IMPORTED_TARGET libavcodec libavutil)
# OpenImageIO through pkg-config: Debian 12's CMake package config of libopenimageio-dev names
# the command-line tools (/usr/bin/iconvert, ...) of another package and fails without them.
pkg_check_modules(V3C_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(draco REQUIRED CONFIG)

add_library(v3c_image MODULE src/image/image_module.cpp)
set_target_properties(v3c_image PROPERTIES PREFIX "" OUTPUT_NAME v3c_image
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(v3c_image PRIVATE PkgConfig::V3C_OIIO v3c::warnings v3c::options)

add_library(v3c_decoder
  src/atlas/texture_projection.cpp
  src/atlas/atlas_decoder.cpp
  src/atlas/vdmc_parameters.cpp
  src/atlas/atlas_hash.cpp
  src/atlas/atlas_hash_stream.cpp
  src/basemesh/base_mesh_decoder.cpp
  src/basemesh/draco_mesh.cpp
  src/basemesh/edgebreaker/integer_sqrt.cpp
  src/basemesh/edgebreaker/mesh_decoding.cpp
  src/basemesh/edgebreaker/normal_arithmetic.cpp
  src/basemesh/edgebreaker/symbols.cpp
  src/basemesh/motion_decoding.cpp
  src/displacement/displacement_decoder.cpp
  src/displacement/displacement_entropy.cpp
  src/displacement/displacement_quantization.cpp
  src/entropy/arithmetic_decoder.cpp
  src/frames/frame_assembler.cpp
  src/logs/ac_displacement_log.cpp
  src/logs/atlas_logs.cpp
  src/logs/base_mesh_log.cpp
  src/logs/conformance_logs.cpp
  src/logs/hls_log.cpp
  src/logs/mesh_frame_log.cpp
  src/logs/picture_log.cpp
  src/logs/tmc2_logs.cpp
  src/md5.cpp
  src/sha256.cpp
  src/mesh/mesh.cpp
  src/mesh/mesh_files.cpp
  src/mesh/mesh_hash.cpp
  src/mesh/mesh_reading.cpp
  src/reconstruction/displacement_application.cpp
  src/reconstruction/displacements.cpp
  src/reconstruction/frame_reconstruction.cpp
  src/reconstruction/packed_video.cpp
  src/reconstruction/lifting.cpp
  src/reconstruction/subdivision.cpp
  src/reconstruction/texcoord_projection.cpp
  src/reconstruction/zippering.cpp
  src/video/access_unit.cpp
  src/video/raw_video.cpp
  src/video/annexb_split.cpp
  src/video/hevc_tool_support.cpp
  src/video/picture.cpp
  src/video/picture_hash.cpp
  src/video/picture_limits.cpp
  src/video/png_writer.cpp
  src/video/video_decoder.cpp
  src/video/video_pictures.cpp
  src/video/yuv_to_rgb.cpp)
add_library(v3c::decoder ALIAS v3c_decoder)
set_target_properties(v3c_decoder PROPERTIES EXPORT_NAME decoder OUTPUT_NAME v3c_decoder)
target_include_directories(v3c_decoder PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(v3c_decoder
  PUBLIC v3c::parser
  PRIVATE PkgConfig::V3C_AV draco::draco ${CMAKE_DL_LIBS} v3c::warnings)
# Where png_writer.cpp looks for the module (see there).
file(RELATIVE_PATH V3C_IMAGE_MODULE_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_LIBDIR}/v3c")
set_property(SOURCE src/video/png_writer.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  V3C_IMAGE_MODULE_FROM_BINDIR="${V3C_IMAGE_MODULE_FROM_BINDIR}"
  V3C_IMAGE_MODULE_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/v3c/v3c_image.so"
  V3C_IMAGE_MODULE_BUILT="$<TARGET_FILE:v3c_image>")
add_dependencies(v3c_decoder v3c_image)
