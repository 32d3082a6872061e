#include "structure_mutation.hpp"

#include <cstring>
#include <deque>
#include <random>
#include <span>
#include <vector>

#include "v3c/parser/annexb.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/video/hevc_pps.hpp"
#include "v3c/syntax/video/hevc_sps.hpp"

namespace v3c::fuzz {
namespace {

using Edit = Writer::ElementEdit;

// Which element, and what change: mostly small values and steps of one, sometimes any value.
Edit random_edit(uint64_t elements, std::mt19937& rng) {
  Edit e;
  e.index = rng() % elements;
  switch (rng() % 8) {
    case 0:
    case 1:
    case 2:
      e.value = rng() % 4;
      break;
    case 3:
    case 4:
      e.add = true;
      e.value = (rng() & 1) ? 1 : UINT64_MAX;  // +1 or -1
      break;
    case 5:
      e.value = rng() % 256;
      break;
    case 6:
      e.value = (uint64_t{rng()} << 32) | rng();
      break;
    default:
      e.value = UINT64_MAX;  // all ones in u(n) and f(n)
  }
  return e;
}

// A unit as read, with the bytes of its payload (for a unit whose type the edit changes).
struct ReadUnit {
  SampleStreamV3cUnit unit;
  std::span<const uint8_t> payload;
};

// The NAL units of a unit through a writer that carries the edit. Failures (sizes that no longer
// match once the edit is applied) are ignored: finalize_sizes() puts the sizes right afterwards.
void edit_nal_units(Writer& w, V3cUnit& u, SubBitstreamSets& sets) {
  NalSampleStream& s = u.nal_stream;
  const uint64_t type = u.header.vuh_unit_type;
  const unsigned size_bytes = s.header.size_bytes();
  for (size_t k = 0; k < s.nal_units.size(); ++k) {
    auto scope = w.scope(Name("nal_units", k));
    NalUnit& n = s.nal_units[k];
    const unsigned nal_type = n.header.nal_unit_type;
    (void)sample_stream_nal_unit(w, n, size_bytes, nal_unit_type_names(type), Depth::full, type,
                                 &sets);
    // Another NAL unit type: the payload is kept as it was, to be read as the new type.
    if (n.header.nal_unit_type != nal_type) n.rbsp_parsed = false;
  }
}

void edit_unit(Writer& w, ReadUnit& r, const SampleStreamV3cHeader& h, ParameterSetStore& sets) {
  (void)w.u(8 * h.size_bytes(), "ssvu_v3c_unit_size", r.unit.ssvu_v3c_unit_size);
  V3cUnit& u = r.unit.unit;
  const uint8_t type = u.header.vuh_unit_type;
  if (!v3c_unit_header(w, u.header).ok()) return;
  if (u.header.vuh_unit_type != type && !u.opaque_payload) {
    u.opaque_payload = true;  // the payload as it was, to be read as the new type
    u.payload = Bytes(r.payload);
  }
  if (u.opaque_payload) {
    (void)w.bytes("v3c_unit_payload", u.payload, u.payload.size());
  } else if (type == V3C_VPS) {
    (void)v3c_parameter_set(w, u.vps);
  } else if (is_nal_sample_stream_unit(type)) {
    (void)sample_stream_nal_header(w, u.nal_stream.header);
    edit_nal_units(w, u, sets[u.header.vuh_atlas_id]);
  } else {
    (void)video_sub_bitstream(w, u.video);
  }
}

// Counts the editable elements, then applies a random edit; false when there is none.
template <class Pass>
bool apply_random_edit(uint32_t seed, Pass pass) {
  Edit count;
  pass(count);
  if (count.count == 0) return false;
  std::mt19937 rng(seed);
  Edit edit = random_edit(count.count, rng);
  pass(edit);
  return edit.done();
}

size_t deliver(const BitWriter& out, uint8_t* data, size_t max_size) {
  const auto& b = out.buffer();
  if (b.empty() || b.size() > max_size) return 0;
  std::memcpy(data, b.data(), b.size());
  return b.size();
}

}  // namespace

size_t mutate_v3c_stream(uint8_t* data, size_t size, size_t max_size, uint32_t seed) {
  const std::span<const uint8_t> input(data, size);
  StreamParser parser(input, ParseOptions{Depth::full});
  if (!parser.read_header().ok()) return 0;
  SampleStreamV3cHeader header = parser.header();
  std::deque<ReadUnit> units;
  Status st;
  for (;;) {
    units.emplace_back();
    ReadUnit& r = units.back();
    if (!parser.next(r.unit, st)) break;
    if (!st.ok() || !r.unit.payload_status.ok()) return 0;
    const uint64_t at = parser.unit_offset() + 4;
    r.payload = input.subspan(at, r.unit.ssvu_v3c_unit_size - 4);
  }
  units.pop_back();
  if (units.empty()) return 0;
  const bool edited = apply_random_edit(seed, [&](Edit& e) {
    Measurer m;
    m.set_edit(&e);
    ParameterSetStore sets;
    (void)sample_stream_v3c_header(m, header);
    for (size_t k = 0; k < units.size(); ++k) {
      auto scope = m.scope(Name("units", k));
      edit_unit(m, units[k], header, sets);
    }
  });
  if (!edited) return 0;
  ParameterSetStore sets;
  for (ReadUnit& r : units)
    if (!finalize_sizes(r.unit, &sets).ok()) return 0;
  BitWriter out;
  Writer w(&out);
  ParameterSetStore written_sets;
  UnitContext ctx;
  ctx.parameter_sets = &written_sets;
  if (!sample_stream_v3c_header(w, header).ok()) return 0;
  for (const ReadUnit& r : units)
    if (!sample_stream_v3c_unit(w, r.unit, header, ctx).ok()) return 0;
  return deliver(out, data, max_size);
}

size_t mutate_nal_sample_stream(uint8_t* data, size_t size, size_t max_size, uint32_t seed,
                                uint8_t unit_type) {
  const std::span<const uint8_t> input(data, size);
  SampleStreamV3cUnit s;
  V3cUnit& u = s.unit;
  u.header.vuh_unit_type = unit_type;
  {
    BitReader bits(input);
    PositionMap map;
    Reader r(bits, map);
    ParameterSetStore sets;
    if (!nal_sub_bitstream(r, u.nal_stream, unit_type, Depth::full, &sets[0]).ok()) return 0;
  }
  const bool edited = apply_random_edit(seed, [&](Edit& e) {
    Measurer m;
    m.set_edit(&e);
    ParameterSetStore sets;
    (void)sample_stream_nal_header(m, u.nal_stream.header);
    edit_nal_units(m, u, sets[0]);
  });
  if (!edited) return 0;
  ParameterSetStore sets;
  if (!finalize_sizes(s, &sets).ok()) return 0;
  BitWriter out;
  Writer w(&out);
  ParameterSetStore written_sets;
  if (!nal_sub_bitstream(w, u.nal_stream, unit_type, Depth::full, &written_sets[0]).ok()) return 0;
  return deliver(out, data, max_size);
}

namespace {

// One element of one SPS or PPS of the sub-bitstream changed, through the HEVC parameter-set
// syntax, and the NAL unit written again (emulation prevention included); false when the
// sub-bitstream has no parameter set that reads, or the changed one does not write.
bool edit_parameter_set(VideoSubBitstream& video, std::mt19937& rng) {
  constexpr uint8_t kSps = 33, kPps = 34;
  std::vector<size_t> sets_at;
  for (size_t k = 0; k < video.nal_units.size(); ++k) {
    const uint8_t t = video.nal_units[k].header.nal_unit_type;
    if (t == kSps || t == kPps) sets_at.push_back(k);
  }
  if (sets_at.empty()) return false;
  const size_t chosen = sets_at[rng() % sets_at.size()];
  // The parameter sets in order up to the chosen one, so that a PPS has its SPS.
  HevcParameterSets sets;
  HevcNalUnitInfo info;
  std::vector<uint8_t> bytes;
  for (const size_t k : sets_at) {
    bytes.clear();
    if (!append_nal_unit(video.nal_units[k], VideoCodec::hevc, bytes).ok()) return false;
    info = {};
    if (!read_hevc_nal_unit(bytes, 0, sets, info).ok()) {
      if (k == chosen) return false;
      continue;
    }
    if (k == chosen) break;
  }
  VideoNalUnit& n = video.nal_units[chosen];
  std::vector<uint8_t> written;
  if (info.sps) {
    HevcSps sps = *info.sps;
    const bool edited = apply_random_edit(static_cast<uint32_t>(rng()), [&](Edit& e) {
      Measurer m;
      m.set_edit(&e);
      (void)hevc_seq_parameter_set_rbsp(m, sps, n.header.nuh_layer_id);
    });
    if (!edited || !write_hevc_sps_nal_unit(n.header, sps, written).ok()) return false;
  } else if (info.pps) {
    HevcPps pps = *info.pps;
    const HevcSps* sps = sets.find_sps(pps.pps_seq_parameter_set_id);
    const auto find_sps = [&](uint32_t) { return sps; };
    const bool edited = apply_random_edit(static_cast<uint32_t>(rng()), [&](Edit& e) {
      Measurer m;
      m.set_edit(&e);
      (void)hevc_pic_parameter_set_rbsp(m, pps, find_sps);
    });
    if (!edited || !write_hevc_pps_nal_unit(n.header, pps, sps, written).ok()) return false;
  } else {
    return false;
  }
  if (written.size() < 2) return false;
  n.payload = Bytes(std::vector<uint8_t>(written.begin() + 2, written.end()));
  n.nal_unit_length = static_cast<uint32_t>(written.size());
  return true;
}

}  // namespace

size_t mutate_video_sub_bitstream(uint8_t* data, size_t size, size_t max_size, uint32_t seed) {
  const std::span<const uint8_t> input(data, size);
  SampleStreamV3cUnit s;
  V3cUnit& u = s.unit;
  u.header.vuh_unit_type = V3C_GVD;
  {
    BitReader bits(input);
    PositionMap map;
    Reader r(bits, map);
    if (!video_sub_bitstream(r, u.video).ok()) return 0;
  }
  // Half the time an element inside an SPS or PPS, else one of the framing (lengths, headers).
  std::mt19937 rng(seed);
  if (rng() % 2 == 0 && edit_parameter_set(u.video, rng)) {
    BitWriter out;
    Writer w(&out);
    if (!video_sub_bitstream(w, u.video).ok()) return 0;
    return deliver(out, data, max_size);
  }
  const bool edited = apply_random_edit(seed, [&](Edit& e) {
    Measurer m;
    m.set_edit(&e);
    (void)video_sub_bitstream(m, u.video);
  });
  if (!edited || !finalize_sizes(s).ok()) return 0;
  BitWriter out;
  Writer w(&out);
  if (!video_sub_bitstream(w, u.video).ok()) return 0;
  return deliver(out, data, max_size);
}

size_t mutate_mesh_codec(uint8_t* data, size_t size, size_t max_size, uint32_t seed,
                         uint64_t codec_id) {
  const std::span<const uint8_t> input(data, size);
  MeshCodecPayload p;
  {
    BitReader bits(input);
    PositionMap map;
    Reader r(bits, map);
    if (!mesh_codec_payload(r, p, codec_id, size).ok()) return 0;
  }
  const bool edited = apply_random_edit(seed, [&](Edit& e) {
    Measurer m;
    m.set_edit(&e);
    (void)mesh_codec_payload(m, p, codec_id, size);
  });
  if (!edited) return 0;
  // The payload keeps its size when its data fills what its header leaves (Draco); otherwise
  // it takes what the changed bitstream measures.
  Measurer m;
  if (!mesh_codec_detail::parse(m, p, codec_id, size).ok() || m.bits() % 8 != 0) return 0;
  for (const uint64_t bytes : {uint64_t{size}, m.bits() / 8 + p.trailing_data.size()}) {
    BitWriter out;
    Writer w(&out);
    if (mesh_codec_payload(w, std::as_const(p), codec_id, bytes).ok())
      return deliver(out, data, max_size);
  }
  return 0;
}

}  // namespace v3c::fuzz
