#include "v3c/syntax/video/hevc_parameter_sets.hpp"

#include <string>

#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/rbsp.hpp"

namespace v3c {

namespace {

constexpr unsigned kHeaderBytes = nal_header_bytes(VideoCodec::hevc);

// Runs `parse` over the RBSP of the NAL unit after its header; nothing may follow the
// rbsp_trailing_bits.
template <class Parse>
Status read_rbsp(std::span<const uint8_t> nal_unit, uint64_t file_offset, const Reader& parent,
                 TrailingBits& trailing, Parse parse) {
  Rbsp rbsp = extract_rbsp(nal_unit.subspan(kHeaderBytes), file_offset + kHeaderBytes);
  BitReader bits(rbsp.bytes);
  Reader r(bits, rbsp.map);
  r.continue_from(parent);
  TRY(parse(r));
  trailing = r.trailing_bits();
  if (bits.bits_left() > 0)
    return r.fail(std::to_string(bits.bits_left()) + " bits follow the rbsp_trailing_bits");
  return {};
}

template <class Parse>
Status write_nal_unit(const VideoNalUnitHeader& header, TrailingBits trailing,
                      std::vector<uint8_t>& out, Parse parse) {
  BitWriter head;
  Writer hw(&head);
  TRY(video_nal_unit_header(hw, header, VideoCodec::hevc));
  BitWriter body;
  Writer w(&body, 8 * kHeaderBytes);
  w.set_trailing_bits(trailing);
  TRY(parse(w));
  out = head.take();
  const std::vector<uint8_t> payload = insert_emulation_prevention(body.buffer());
  out.insert(out.end(), payload.begin(), payload.end());
  return {};
}

}  // namespace

Status read_hevc_nal_unit(std::span<const uint8_t> nal_unit, uint64_t file_offset,
                          HevcParameterSets& sets, HevcNalUnitInfo& info, Sink* sink,
                          const Limits& limits) {
  info = {};
  BitReader bits(nal_unit);
  PositionMap map{file_offset * 8, {}};
  Reader r(bits, map, sink);
  MemoryBudget budget{limits};
  r.set_budget(&budget);
  auto scope = r.scope("nal_unit", "ITU-T H.265 7.3.1.1");
  if (nal_unit.size() < kHeaderBytes)
    return r.fail("an HEVC NAL unit of " + std::to_string(nal_unit.size()) +
                  " bytes has no 2-byte header");
  TRY(video_nal_unit_header(r, info.header, VideoCodec::hevc));
  if (info.header.nal_unit_type == kHevcSpsNut) {
    HevcSps sps;
    TRY(read_rbsp(nal_unit, file_offset, r, sps.trailing_bits, [&](Reader& sub) {
      return hevc_seq_parameter_set_rbsp(sub, sps, info.header.nuh_layer_id);
    }));
    auto& slot = sets.sps[sps.sps_seq_parameter_set_id];
    slot = std::move(sps);
    info.sps = &*slot;
  } else if (info.header.nal_unit_type == kHevcPpsNut) {
    HevcPps pps;
    TRY(read_rbsp(nal_unit, file_offset, r, pps.trailing_bits, [&](Reader& sub) {
      return hevc_pic_parameter_set_rbsp(sub, pps, [&](uint32_t id) { return sets.find_sps(id); });
    }));
    auto& slot = sets.pps[pps.pps_pic_parameter_set_id];
    slot = std::move(pps);
    info.pps = &*slot;
  }
  return {};
}

Status write_hevc_sps_nal_unit(const VideoNalUnitHeader& header, const HevcSps& sps,
                               std::vector<uint8_t>& out) {
  return write_nal_unit(header, sps.trailing_bits, out, [&](Writer& w) {
    return hevc_seq_parameter_set_rbsp(w, sps, header.nuh_layer_id);
  });
}

Status write_hevc_pps_nal_unit(const VideoNalUnitHeader& header, const HevcPps& pps,
                               const HevcSps* sps, std::vector<uint8_t>& out) {
  return write_nal_unit(header, pps.trailing_bits, out, [&](Writer& w) {
    return hevc_pic_parameter_set_rbsp(w, pps, [sps](uint32_t) { return sps; });
  });
}

}  // namespace v3c
