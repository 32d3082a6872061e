#include "v3c/syntax/video/hevc_parameter_sets.hpp"

#include <string>

#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"
#include "v3c/syntax/video/hevc_vps.hpp"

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
  if (info.header.nal_unit_type == HEVC_NAL_SPS) {
    HevcSps sps;
    TRY(read_rbsp(nal_unit, file_offset, r, sps.trailing_bits, [&](Reader& sub) {
      return hevc_seq_parameter_set_rbsp(sub, sps, info.header.nuh_layer_id);
    }));
    auto& slot = sets.sps[sps.sps_seq_parameter_set_id];
    slot = std::move(sps);
    info.sps = &*slot;
  } else if (info.header.nal_unit_type == HEVC_NAL_PPS) {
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

HevcParameterSets* HevcStreamParameterSets::of(const V3cUnitHeader& unit) {
  const std::array<unsigned, 5> key = {unit.vuh_unit_type, unit.vuh_atlas_id,
                                       unit.vuh_attribute_index, unit.vuh_map_index,
                                       unit.vuh_auxiliary_video_flag ? 1u : 0u};
  auto it = streams_.find(key);
  if (it == streams_.end()) {
    if (streams_.size() >= kMaxStreams) return nullptr;
    it = streams_.emplace(key, std::make_unique<HevcParameterSets>()).first;
  }
  return it->second.get();
}

Status show_hevc_nal_unit_payload(Reader& v, const VideoNalUnitHeader& header,
                                  uint64_t payload_bytes, Bytes& payload, HevcParameterSets& sets) {
  const unsigned type = header.nal_unit_type;
  const bool slice = is_hevc_slice_segment(type);
  // An empty payload has nothing to show: no failure per NAL unit for a stream of a million
  // empty ones (their decoding reports them).
  if ((!slice && type != HEVC_NAL_VPS && type != HEVC_NAL_SPS && type != HEVC_NAL_PPS) ||
      payload_bytes == 0)
    return v.bytes("nal_unit_payload", payload, payload_bytes);
  const uint64_t start = v.file_bit();
  std::span<const uint8_t> raw;
  TRY(v.take_raw(payload_bytes, raw));
  payload = Bytes(raw);
  Rbsp rbsp;
  uint64_t end = start + 8 * payload_bytes;  // where the structure's bits end in the file
  // Read once without the sink: a structure that cannot be read is shown as bytes alone, not
  // as the elements up to its failure and the bytes again.
  auto read = [&](Sink* sink) -> Status {
    BitReader bits(rbsp.bytes);
    Reader sub(bits, rbsp.map);
    sub.continue_from(v);
    sub.set_sink(sink);
    if (type == HEVC_NAL_VPS) {
      HevcVps vps;
      TRY(hevc_video_parameter_set_rbsp(sub, vps));
    } else if (type == HEVC_NAL_SPS) {
      HevcSps sps;
      TRY(hevc_seq_parameter_set_rbsp(sub, sps, header.nuh_layer_id));
      if (sink) sets.sps[sps.sps_seq_parameter_set_id] = std::move(sps);
    } else if (type == HEVC_NAL_PPS) {
      HevcPps pps;
      TRY(hevc_pic_parameter_set_rbsp(sub, pps, [&](uint32_t id) { return sets.find_sps(id); }));
      if (sink) sets.pps[pps.pps_pic_parameter_set_id] = std::move(pps);
    } else {
      auto scope = sub.scope("slice_segment_layer_rbsp", "ITU-T H.265 7.3.2.9");
      HevcSliceSegmentHeader h;
      TRY(hevc_slice_segment_header(sub, h, type, [&](uint32_t id) { return sets.for_slice(id); }));
      // The slice data and its trailing bits, as coded: emulation prevention included.
      end = sub.file_bit();
      sub.note_bytes("slice_segment_data", end,
                     raw.subspan(static_cast<size_t>((end - start) / 8)));
      return {};
    }
    sub.diagnose_bits_after_trailing_bits();
    return {};
  };
  // A slice's header is read from the RBSP of the payload's first bytes, more of them when it
  // runs past them: the slice data is not unescaped. Removing emulation prevention bytes looks
  // back only, so the RBSP of a prefix is a prefix of the RBSP.
  size_t prefix = slice ? std::min<size_t>(raw.size(), 64) : raw.size();
  Status st;
  for (;;) {
    extract_rbsp(raw.first(prefix), start / 8, rbsp);
    st = read(nullptr);
    if (st.ok() || prefix == raw.size()) break;
    prefix = std::min(raw.size(), 16 * prefix);
  }
  if (!st.ok()) {
    if (st.error().message.starts_with("not supported")) {
      v.diagnose(Severity::info, "video-header-not-parsed", st.error().message);
    } else {
      v.report(st, "video-header-failed");
    }
    v.note_bytes("nal_unit_payload", start, raw);
    return {};
  }
  TRY(read(v.sink()));
  v.note_emulation_prevention(start, rbsp.map.removed_before, end);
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
