// The image module: image reading through OpenImageIO (see image_module.hpp).
#include "image_module.hpp"

#include <OpenImageIO/imageio.h>

namespace v3c::image {
namespace {

bool read_rgb(const char* path, uint32_t* width, uint32_t* height, std::vector<uint8_t>* rgb,
              std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = "cannot open: " + OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3 || spec.width <= 0 || spec.height <= 0) {
    *error = "not an RGB image";
    return false;
  }
  *width = static_cast<uint32_t>(spec.width);
  *height = static_cast<uint32_t>(spec.height);
  rgb->resize(size_t{*width} * *height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb->data())) {
    *error = "cannot read: " + in->geterror();
    return false;
  }
  in->close();
  return true;
}

int library_version() { return OIIO::openimageio_version(); }

constexpr ImageModule kModule{kImageModuleVersion, read_rgb, library_version};

}  // namespace
}  // namespace v3c::image

extern "C" __attribute__((visibility("default"))) const v3c::image::ImageModule*
v3c_image_module() {
  return &v3c::image::kModule;
}
