// decoder: what `v3c decode --video` does, in process: the stream read to NAL unit depth (a
// last unit cut by the end of the input read as far as it goes), each video unit decoded with
// libavcodec, every picture hashed (planes and the whole YUV), and
// attribute pictures of up to 256x256 converted to RGB as for PNG output (no file is written).
#include "fuzz_main.hpp"
#include "structure_mutation.hpp"
#include "v3c/decoder/video/access_unit.hpp"
#include "v3c/decoder/video/picture_hash.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::fuzz {
namespace {

void decode(std::span<const uint8_t> input) {
  StreamParser parser(input,
                      ParseOptions{.depth = Depth::nal, .limits = {}, .salvage_cut_unit = true});
  if (!parser.read_header().ok()) return;
  SampleStreamV3cUnit unit;
  Status fatal;
  while (parser.next(unit, fatal)) {
    // As decode does with a unit the end of the file cuts: its access units but the last.
    const bool cut = !fatal.ok() && unit.cut_by_end_of_file;
    if (!fatal.ok() && !cut) break;
    const V3cUnitHeader& h = unit.unit.header;
    if (!is_video_unit(h.vuh_unit_type) || (!cut && !unit.payload_status.ok())) continue;
    if (cut) unit.unit.video.nal_units.resize(video::last_access_unit_start(unit.unit.video));
    const bool attribute = h.vuh_unit_type == V3C_AVD;
    video::YuvMd5 yuv;
    (void)video::decode_unit(unit.unit, [&](const video::Picture& p) {
      yuv.add(p);
      (void)video::picture_md5s(p);
      // As for PNG output; pictures above 256x256 are left out, the conversion of a
      // 1024x1024 texture under the sanitizers taking most of a second.
      if (attribute && uint64_t{p.width()} * p.height() <= 256 * 256) {
        video::RgbImage rgb;
        (void)video::yuv_to_rgb_bt709(p, rgb);
      }
      return true;
    });
    (void)yuv.hex();
  }
}

}  // namespace
}  // namespace v3c::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::decode({data, size});
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_v3c_stream)
