#include "v3c/parser/stream_writer.hpp"

#include <cerrno>
#include <cstring>

namespace v3c {

Status StreamWriter::flush(BitWriter& bits) {
  if (!bits.byte_aligned())
    return Status(Error{"internal: a unit ended off a byte boundary", "", 0});
  const auto& buf = bits.buffer();
  if (!buf.empty() && std::fwrite(buf.data(), 1, buf.size(), out_) != buf.size())
    return Status(Error{std::string("write failed: ") + std::strerror(errno), "", written_ * 8});
  written_ += buf.size();
  return {};
}

Status StreamWriter::write_header(const SampleStreamV3cHeader& h) {
  header_ = h;
  BitWriter bits;
  Writer w(&bits, written_ * 8);
  TRY(sample_stream_v3c_header(w, h));
  return flush(bits);
}

Status StreamWriter::write_unit(const SampleStreamV3cUnit& unit) {
  BitWriter bits;
  Writer w(&bits, written_ * 8);
  TRY(sample_stream_v3c_unit(w, unit, header_, context_));
  return flush(bits);
}

namespace {
// Bits of the payload of typed VPS extension i, length alignment included.
Status measure_extension_payload(const V3cParameterSet& vps, size_t i, uint64_t& bits) {
  const auto& e = vps.extensions[i];
  Measurer m;
  switch (e.vps_extension_type) {
    case VPS_EXT_PACKED:
      TRY(vps_packed_video_extension(m, e.packed, vps.atlases));
      break;
    case VPS_EXT_VDMC:
      TRY(vps_vdmc_extension(m, e.vdmc, vps.atlases, [&](size_t k, bool consistent) {
        return detail::attribute_nominal_frame_size_count(vps, i, k, consistent);
      }));
      break;
    default:
      TRY(m.bytes("vps_extension_data_byte", e.vps_extension_data_byte,
                  e.vps_extension_data_byte.size()));
  }
  TRY(m.length_alignment(0));
  bits = m.bits();
  return {};
}
}  // namespace

Status finalize_sizes(SampleStreamV3cUnit& s, ParameterSetStore* parameter_sets) {
  V3cUnit& u = s.unit;
  ParameterSetStore local_sets;
  ParameterSetStore& sets = parameter_sets ? *parameter_sets : local_sets;
  ParameterSetStore measure_sets = sets;  // as they were before this unit
  for (auto& n : u.nal_stream.nal_units) {
    if (!n.rbsp_parsed) {
      n.ssnu_nal_unit_size = 2 + n.payload.size();
      continue;
    }
    // A parsed RBSP: its size is what it writes, emulation prevention included.
    BitWriter bits;
    Writer w(&bits);
    w.set_trailing_bits(n.trailing_bits);
    TRY(sub_bitstream_rbsp(w, n, u.header.vuh_unit_type, sets[u.header.vuh_atlas_id]));
    n.ssnu_nal_unit_size = 2 + nal_unit_payload(n, bits.buffer()).size();
  }
  for (auto& n : u.video.nal_units)
    n.nal_unit_length = static_cast<uint32_t>(nal_header_bytes(u.video.codec) + n.payload.size());
  auto& vps = u.vps;
  if (u.header.vuh_unit_type == V3C_VPS && vps.typed_extensions && !vps.extensions.empty()) {
    uint64_t total = 0;
    for (size_t i = 0; i < vps.extensions.size(); ++i) {
      uint64_t bits = 0;
      TRY(measure_extension_payload(vps, i, bits));
      if (bits / 8 > 0xffff)
        return Status(Error{"a VPS extension is longer than 65535 bytes", "", 0});
      vps.extensions[i].vps_extension_length = static_cast<uint16_t>(bits / 8);
      total += 3 + bits / 8;
    }
    vps.vps_extension_present_flag = true;
    vps.vps_extension_count = static_cast<uint8_t>(vps.extensions.size());
    vps.vps_extension_length_minus1 = static_cast<uint32_t>(total - 1);
  }
  UnitContext ctx;
  ctx.parameter_sets = &measure_sets;
  Measurer m;
  TRY(v3c_unit(m, u, 4 + u.payload.size(), ctx));
  s.ssvu_v3c_unit_size = m.bits() / 8;
  return {};
}

}  // namespace v3c
