// video_unit: the payload of a video unit (NAL units with 4-byte lengths) in the codec the VPS of
// the example stream names (HEVC): read and written back; each NAL unit through the HEVC
// parameter-set syntax, the coding-tool and profile checks; then decoded with libavcodec, each
// picture hashed.
#include <algorithm>
#include <utility>
#include <vector>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/decoder/video/picture_hash.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/video/hevc_tools.hpp"

namespace v3c::fuzz {
namespace {

void video_unit(std::span<const uint8_t> input) {
  DiagnosticCollector diags(16);
  V3cUnit unit;
  unit.header.vuh_unit_type = V3C_GVD;
  unit.video.codec = video_codec_of(&example_vps());
  {
    BitReader bits(input);
    PositionMap map;
    Reader r(bits, map, &diags);
    if (!video_sub_bitstream(r, unit.video).ok()) return;
  }
  if (diags.count(Severity::error) == 0) {
    BitWriter out;
    Writer w(&out);
    const Status ws = video_sub_bitstream(w, std::as_const(unit.video));
    if (!ws.ok()) rewrite_differs("the video sub-bitstream", 0, ws.describe().c_str());
    if (!std::equal(out.buffer().begin(), out.buffer().end(), input.begin(), input.end()))
      rewrite_differs("the video sub-bitstream", 0, "other bytes");
  }
  std::vector<std::span<const uint8_t>> nal_units;
  HevcParameterSets sets;
  uint64_t at = 0;
  for (const VideoNalUnit& n : unit.video.nal_units) {
    nal_units.push_back(input.subspan(at + 4, n.nal_unit_length));
    HevcNalUnitInfo info;
    (void)read_hevc_nal_unit(nal_units.back(), at + 4, sets, info, &diags);
    at += 4 + n.nal_unit_length;
  }
  Status st;
  (void)hevc_tools_enabled(nal_units, st);
  (void)hevc_profile(nal_units, st);
  (void)video::decode_unit(unit, [](const video::Picture& p) {
    (void)video::picture_md5s(p);
    return true;
  });
}

}  // namespace
}  // namespace v3c::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::video_unit({data, size});
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_video_sub_bitstream)
