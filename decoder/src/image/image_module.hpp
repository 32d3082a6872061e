// The interface between v3c::decoder and the image module (v3c_image.so), the one part of v3c
// that links OpenImageIO. The module is loaded with dlopen only when an image is read, so that
// the other commands, decoding to PNG files included (libavcodec writes those), do not map
// OpenImageIO's ~260 shared libraries (about 120 MiB of resident memory and a third of a second
// at start-up). Both sides are built together.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace v3c::image {

struct ImageModule {
  uint32_t version;
  // Any image OpenImageIO reads, as 8-bit RGB (alpha dropped); false with `error` set on
  // failure.
  bool (*read_rgb)(const char* path, uint32_t* width, uint32_t* height, std::vector<uint8_t>* rgb,
                   std::string* error);
  // The version of the OpenImageIO the module runs with, e.g. 20404 for 2.4.4.
  int (*library_version)();
};

constexpr uint32_t kImageModuleVersion = 4;
constexpr const char* kImageModuleEntry = "v3c_image_module";

}  // namespace v3c::image

extern "C" const v3c::image::ImageModule* v3c_image_module();
