#include "v3c/decoder/video/png_writer.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <mutex>

#include "../image/image_module.hpp"
#include "av_handles.hpp"

extern "C" {
#include <libavutil/opt.h>
}

namespace v3c::video {
namespace {

Status fail(const std::string& path, const std::string& message) {
  return Status(Error{path + ": " + message, {}, 0});
}

// Where v3c_image.so may be: $V3C_IMAGE_MODULE alone when set; else next to an installed program
// (<prefix>/bin/../lib/v3c), in the configured install prefix, in the build tree.
std::vector<std::string> module_candidates() {
  if (const char* env = std::getenv("V3C_IMAGE_MODULE"); env && *env) return {env};
  std::vector<std::string> paths;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    paths.push_back(
        (exe.parent_path() / V3C_IMAGE_MODULE_FROM_BINDIR / "v3c_image.so").lexically_normal());
  paths.emplace_back(V3C_IMAGE_MODULE_INSTALLED);
  paths.emplace_back(V3C_IMAGE_MODULE_BUILT);
  return paths;
}

struct Loaded {
  const image::ImageModule* module = nullptr;
  std::string error;
};

const Loaded& load_module() {
  static Loaded loaded;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const std::string& path : module_candidates()) {
      if (::access(path.c_str(), R_OK) != 0) {
        tried += (tried.empty() ? "" : ", ") + path;
        continue;
      }
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = ::dlerror();
        loaded.error = "cannot load the image module " + path + ": " + (why ? why : "?");
        return;
      }
      using Entry = const image::ImageModule* (*)();
      auto entry = reinterpret_cast<Entry>(::dlsym(handle, image::kImageModuleEntry));
      const image::ImageModule* m = entry ? entry() : nullptr;
      if (!m || m->version != image::kImageModuleVersion) {
        loaded.error = "the image module " + path + " is not this version's";
        return;
      }
      loaded.module = m;
      return;
    }
    loaded.error = "the image module v3c_image.so is not installed (looked for " + tried +
                   "; set V3C_IMAGE_MODULE to its path)";
  });
  return loaded;
}

}  // namespace

std::string image_library_version() {
  const Loaded& loaded = load_module();
  if (!loaded.module) return loaded.error;
  const int v = loaded.module->library_version();
  return "OpenImageIO " + std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

// An open PNG encoder for one image size and level.
struct PngEncoder {
  CodecHandle context;
  uint32_t width = 0, height = 0;
  int level = -1;
};

// libavcodec's PNG encoder, in process already for the video: loading OpenImageIO (some 260
// libraries) costs more time and resident memory than the rest of a whole decode.
Status encode_png(RgbImage&& image, int level,
                  const std::function<bool(std::span<const uint8_t>)>& consume,
                  const std::string& what) {
  if (image.pixels.size() != size_t{image.width} * image.height * 3 || image.pixels.empty())
    return fail(what, "the image has not width x height x 3 samples");
  if (level < 0 || level > 9) return fail(what, "a PNG compression level is 0 to 9");
  // Kept open for the next image on this thread: a fresh encoder allocates and zeroes an output
  // buffer larger than the image each time.
  thread_local PngEncoder encoder;
  if (!encoder.context || encoder.width != image.width || encoder.height != image.height ||
      encoder.level != level) {
    encoder = {};
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_PNG);
    CodecHandle context(codec ? avcodec_alloc_context3(codec) : nullptr);
    if (!context) return fail(what, "libavcodec has no PNG encoder");
    context->width = static_cast<int>(image.width);
    context->height = static_cast<int>(image.height);
    context->pix_fmt = AV_PIX_FMT_RGB24;
    context->time_base = AVRational{1, 1};
    context->compression_level = level;
    // Paeth prediction on every row: files the size of libpng's adaptive filtering, as fast.
    av_opt_set(context->priv_data, "pred", "paeth", 0);
    if (const int e = avcodec_open2(context.get(), codec, nullptr); e < 0)
      return fail(what, "cannot open the PNG encoder: " + av_message(e));
    encoder = {std::move(context), image.width, image.height, level};
  }
  FrameHandle frame(av_frame_alloc());
  PacketHandle packet(av_packet_alloc());
  if (!frame || !packet) return fail(what, "out of memory");
  frame->format = AV_PIX_FMT_RGB24;
  frame->width = encoder.context->width;
  frame->height = encoder.context->height;
  // The encoder only reads the frame: it points into the image.
  frame->data[0] = const_cast<uint8_t*>(image.pixels.data());
  frame->linesize[0] = static_cast<int>(image.width * 3);
  int e = avcodec_send_frame(encoder.context.get(), frame.get());
  if (e >= 0) e = avcodec_receive_packet(encoder.context.get(), packet.get());
  if (e < 0) {
    encoder = {};  // in an unknown state
    return fail(what, "PNG encoding failed: " + av_message(e));
  }
  image = {};  // encoded: its memory goes before the file is written
  if (!consume(std::span<const uint8_t>(packet->data, size_t(packet->size))))
    return fail(what, "cannot write");
  return {};
}

Status read_rgb(const std::string& path, RgbImage& image) {
  const Loaded& loaded = load_module();
  if (!loaded.module) return fail(path, loaded.error);
  std::string error;
  if (!loaded.module->read_rgb(path.c_str(), &image.width, &image.height, &image.pixels, &error))
    return fail(path, error);
  return {};
}

double psnr(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size() ||
      a.pixels.empty())
    return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  if (sum == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum / double(a.pixels.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace v3c::video
