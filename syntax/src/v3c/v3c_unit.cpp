// The descriptors of v3c_unit.hpp and their instantiations.
#include "v3c/syntax/v3c/v3c_unit.hpp"

#include <fmt/format.h>

#include "v3c/syntax/video/hevc_parameter_sets.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c {

const char* to_string(VideoCodec c) {
  switch (c) {
    case VideoCodec::avc:
      return "AVC";
    case VideoCodec::hevc:
      return "HEVC";
    case VideoCodec::vvc:
      return "VVC";
  }
  return "?";
}

NameFn nal_unit_type_names(uint64_t v3c_unit_type) {
  switch (v3c_unit_type) {
    case V3C_BMD:
      return names::basemesh_nal_unit_type;
    case V3C_ADD:
      return names::displacement_nal_unit_type;
    case V3C_CAD:
      return names::common_atlas_nal_unit_type;
    default:
      return names::atlas_nal_unit_type;
  }
}

VideoCodec video_codec_of(const V3cParameterSet* vps) {
  if (!vps) return VideoCodec::hevc;
  const uint64_t idc = vps->ptl.ptl_profile_codec_group_idc;
  switch (names::is_vdmc_toolset(vps->ptl.ptl_profile_toolset_idc)
              ? names::vdmc_video_codec_group(idc)
              : idc) {
    case 0:
      return VideoCodec::avc;
    case 3:
      return VideoCodec::vvc;
    default:
      return VideoCodec::hevc;  // 1, 2, 4: HEVC; MP4RA: the codec ids decide, HEVC here
  }
}

// The RBSP of a NAL unit, parsed in a buffer of its own: emulation-prevention bytes are removed
// when reading (and reported as elements at their place in the file) and inserted when writing.
template <class V, class N, class Parse>
Status nal_unit_rbsp(V& v, N& n, uint64_t payload_bytes, Parse parse) {
  const uint64_t start = v.file_bit();
  std::vector<uint64_t> removed;  // RBSP byte positions before which an EPB stood
  if constexpr (V::reading) {
    std::span<const uint8_t> raw;
    TRY(v.take_raw(payload_bytes, raw));
    n.payload = Bytes(raw);
    Rbsp r;
    if (lacks_emulation_prevention(raw)) {
      n.emulation_prevention = false;
      v.diagnose(Severity::warning, "emulation-prevention-missing",
                 "the NAL unit payload holds a byte pattern that emulation prevention rules out "
                 "(0x000000, 0x000001 or 0x000002): it is read as written, without removing "
                 "emulation prevention bytes");
      r.bytes.assign(raw.begin(), raw.end());
      r.map.base_bit = start;
    } else {
      r = extract_rbsp(raw, start / 8);
      for (const uint64_t at : r.misplaced)
        v.diagnose_at_file_bit(
            start + 8 * at, Severity::error, "emulation-prevention-misplaced",
            fmt::format("0x000003 followed by 0x{:02x}: emulation prevention puts 0x03 only "
                        "before 0x00..0x03 (ISO/IEC 23090-5 8.3.5, H.265 7.4.2); the 0x03 is "
                        "removed as an emulation_prevention_three_byte",
                        raw[at + 1]));
    }
    n.rbsp = std::move(r.bytes);
    removed = r.map.removed_before;
    BitReader bits(n.rbsp);
    Reader sub(bits, r.map);
    sub.continue_from(v);
    TRY(parse(sub));
    n.trailing_bits = sub.trailing_bits();
    sub.diagnose_bits_after_trailing_bits();
  } else {
    BitWriter out;
    Writer sub(&out, start);
    sub.continue_from(v);
    sub.set_trailing_bits(n.trailing_bits);
    TRY(parse(sub));
    const std::vector<uint8_t> bytes = nal_unit_payload(n, out.buffer());
    for (size_t i = 0, k = 0; n.emulation_prevention && i < bytes.size(); ++i) {
      if (i >= 2 && bytes[i] == 3 && bytes[i - 1] == 0 && bytes[i - 2] == 0) {
        removed.push_back(i - k);
        ++k;
      }
    }
    v.put_raw(bytes);
  }
  v.note_emulation_prevention(start, removed);
  return {};
}

template <class V, class N>
Status sub_bitstream_rbsp(V& v, N& n, uint64_t unit_type, SubBitstreamSets& sets) {
  const unsigned type = n.header.nal_unit_type;
  switch (unit_type) {
    case V3C_AD:
      TRY(atlas_rbsp(v, n.structure, type, sets.atlas));
      receive_parameter_set(sets.atlas, n.structure);
      return {};
    case V3C_BMD:
      TRY(base_mesh_rbsp(v, n.structure, type, sets.base_mesh));
      receive_parameter_set(sets.base_mesh, n.structure);
      return {};
    case V3C_ADD:
      TRY(displacement_rbsp(v, n.structure, type, sets.displacement));
      receive_parameter_set(sets.displacement, n.structure);
      return {};
    default:
      return v.fail("internal: no RBSP syntax for this unit type");
  }
}

template <class V, class N>
Status sample_stream_nal_unit(V& v, N& n, unsigned size_bytes, NameFn type_names, Depth depth,
                              uint64_t unit_type, SubBitstreamSets* sets) {
  TRY(v.u(8 * size_bytes, "ssnu_nal_unit_size", n.ssnu_nal_unit_size));
  if constexpr (V::reading) n.file_offset = v.file_bit() / 8;
  v.attribute("offset", v.file_bit() / 8);
  v.attribute("size", n.ssnu_nal_unit_size);
  Range r;
  TRY(v.enter(n.ssnu_nal_unit_size, "the NAL unit", r));
  if (n.ssnu_nal_unit_size < 2) {
    v.diagnose(Severity::error, "nal-unit-too-short",
               "a NAL unit of " + std::to_string(n.ssnu_nal_unit_size) +
                   " bytes has no room for its 2-byte header");
    TRY(v.bytes("nal_unit_payload", n.payload, n.ssnu_nal_unit_size));
    return v.leave(r);
  }
  TRY(nal_unit_header(v, n.header, type_names));
  const uint64_t payload_bytes = n.ssnu_nal_unit_size - 2;
  if constexpr (V::reading) {
    n.rbsp_parsed =
        depth == Depth::full && sets && is_parsed_nal_unit(unit_type, n.header.nal_unit_type);
  }
  if (!n.rbsp_parsed) {
    TRY(v.bytes("nal_unit_payload", n.payload, payload_bytes));
    return v.leave(r);
  }
  if (!sets) return v.fail("internal: a parsed RBSP to write without its parameter sets");
  Status st = nal_unit_rbsp(
      v, n, payload_bytes, [&](auto& sub) { return sub_bitstream_rbsp(sub, n, unit_type, *sets); });
  if constexpr (V::reading) {
    if (!st.ok()) {
      v.abandon(r);
      n.status = std::move(st);
      return {};
    }
  }
  TRY(st);
  return v.leave(r);
}

template <class V, class S>
Status nal_sub_bitstream(V& v, S& s, uint64_t unit_type, Depth depth, SubBitstreamSets* sets) {
  TRY(sample_stream_nal_header(v, s.header));
  if (unit_type == V3C_CAD && depth == Depth::full)
    v.diagnose(Severity::info, "cad-not-parsed",
               "common atlas data: its NAL units are listed, their RBSPs are not parsed (no public "
               "syntax in the test models)");
  const NameFn type_names = nal_unit_type_names(unit_type);
  const unsigned size_bytes = s.header.size_bytes();
  if constexpr (V::reading) {
    v.reserve(s.nal_units,
              count_sample_stream_nal_units(v.bits(), size_bytes, v.limits().max_count));
    // A failure inside a NAL unit does not end the unit: the next size field is read. The first
    // failure is the unit's; the later ones are reported as they come.
    Status first_failure;
    const auto failed = [&](Status st) {
      if (first_failure.ok()) {
        first_failure = std::move(st);
      } else {
        v.report(st, "nal-unit-failed");
      }
    };
    while (v.bits_left() > 0) {
      auto scope = v.scope(Name("nal_units", s.nal_units.size()), "ISO/IEC 23090-5 D.2.2");
      // Each NAL unit takes at least its size field and a 2-byte header.
      Status framing;
      if (v.bits_left() < 8 * (size_bytes + 2u)) {
        framing =
            v.fail("a NAL unit needs at least " + std::to_string(size_bytes + 2u) + " bytes (its " +
                   std::to_string(size_bytes) + "-byte ssnu_nal_unit_size and 2-byte header), " +
                   std::to_string(v.bits_left() / 8) + " left");
      } else {
        framing = v.append(s.nal_units, "NAL units");
      }
      if (framing.ok())
        framing = sample_stream_nal_unit(v, s.nal_units.back(), size_bytes, type_names, depth,
                                         unit_type, sets);
      if (!framing.ok()) {  // nothing delimits what follows: the unit ends here
        failed(std::move(framing));
        return first_failure;
      }
      if (!s.nal_units.back().status.ok()) failed(s.nal_units.back().status);
    }
    return first_failure;
  } else {
    for (size_t k = 0; k < s.nal_units.size(); ++k) {
      auto scope = v.scope(Name("nal_units", k), "ISO/IEC 23090-5 D.2.2");
      TRY(sample_stream_nal_unit(v, s.nal_units[k], size_bytes, type_names, depth, unit_type,
                                 sets));
    }
  }
  return {};
}

// `hevc`: reading, the parameter sets of the sub-bitstream when its NAL units are shown parsed.
template <class V, class N>
Status video_nal_unit(V& v, N& n, VideoCodec codec, HevcParameterSets* hevc) {
  TRY(v.u(32, "nal_unit_length", n.nal_unit_length));
  v.attribute("offset", v.file_bit() / 8);
  v.attribute("size", n.nal_unit_length);
  Range r;
  TRY(v.enter(n.nal_unit_length, "the video NAL unit", r));
  const unsigned header = nal_header_bytes(codec);
  if (n.nal_unit_length < header) {
    v.diagnose(Severity::error, "nal-unit-too-short",
               "a video NAL unit of " + std::to_string(n.nal_unit_length) + " bytes has no header");
    TRY(v.bytes("nal_unit_payload", n.payload, n.nal_unit_length));
    return v.leave(r);
  }
  TRY(video_nal_unit_header(v, n.header, codec));
  if constexpr (V::reading) {
    if (hevc) {
      TRY(show_hevc_nal_unit_payload(v, n.header, n.nal_unit_length - header, n.payload, *hevc));
      return v.leave(r);
    }
  }
  TRY(v.bytes("nal_unit_payload", n.payload, n.nal_unit_length - header));
  return v.leave(r);
}

template <class V, class S>
Status video_nal_units(V& v, S& s, HevcParameterSets* hevc) {
  v.attribute("codec", to_string(s.codec));
  if constexpr (V::reading) {
    while (v.bits_left() > 0) {
      auto scope = v.scope(Name("nal_units", s.nal_units.size()));
      if (v.bits_left() < 32)
        return v.fail("a video NAL unit length needs 4 bytes, only " +
                      std::to_string(v.bits_left() / 8) + " are left");
      TRY(v.append(s.nal_units, "video NAL units"));
      TRY(video_nal_unit(v, s.nal_units.back(), s.codec, hevc));
    }
  } else {
    for (size_t k = 0; k < s.nal_units.size(); ++k) {
      auto scope = v.scope(Name("nal_units", k));
      TRY(video_nal_unit(v, s.nal_units[k], s.codec, nullptr));
    }
  }
  return {};
}

template <class V, class S>
Status video_sub_bitstream(V& v, S& s) {
  return video_nal_units(v, s, nullptr);
}

template <class V, class U>
Status v3c_unit(V& v, U& u, uint64_t size, const UnitContext& ctx) {
  TRY(v3c_unit_header(v, u.header));
  const uint64_t type = u.header.vuh_unit_type;
  const uint64_t payload_bytes = size - 4;
  if constexpr (V::reading)
    u.opaque_payload = ctx.depth == Depth::units || is_reserved_unit_type(type);
  if (is_reserved_unit_type(type))
    v.diagnose(
        Severity::error, "reserved-unit-type",
        "vuh_unit_type " + std::to_string(type) + " is reserved; its payload is kept as bytes");
  if (u.opaque_payload) return v.bytes("v3c_unit_payload", u.payload, payload_bytes);
  if (type == V3C_VPS) return v3c_parameter_set(v, u.vps);
  const V3cParameterSet* vps = nullptr;
  if constexpr (V::reading) {
    // Every unit but the VPS names its VPS (8.4.2.2); a NAL sub-bitstream is checked only when
    // there is a VPS store to look in.
    vps = ctx.vps_by_id ? ctx.vps_by_id(u.header.vuh_v3c_parameter_set_id) : nullptr;
    const bool video = !is_nal_sample_stream_unit(type);
    if (!vps && (video || ctx.vps_by_id))
      v.diagnose(Severity::error, "missing-vps",
                 "vuh_v3c_parameter_set_id " + std::to_string(u.header.vuh_v3c_parameter_set_id) +
                     " names no V3C parameter set received before" +
                     (video ? "; assuming HEVC video" : ""));
  }
  if (is_nal_sample_stream_unit(type)) {
    SubBitstreamSets* sets =
        ctx.parameter_sets ? &(*ctx.parameter_sets)[u.header.vuh_atlas_id] : nullptr;
    return nal_sub_bitstream(v, u.nal_stream, type, ctx.depth, sets);
  }
  if constexpr (V::reading) u.video.codec = video_codec_of(vps);
  HevcParameterSets* hevc = nullptr;
  if constexpr (V::reading) {
    if (ctx.video_parameter_sets && ctx.depth == Depth::full && u.video.codec == VideoCodec::hevc) {
      hevc = ctx.video_parameter_sets->of(u.header);
      if (!hevc)
        v.diagnose(Severity::info, "video-headers-not-shown",
                   "more than " + std::to_string(HevcStreamParameterSets::kMaxStreams) +
                       " video sub-bitstreams: the NAL units of this one are shown as bytes");
    }
  }
  return video_nal_units(v, u.video, hevc);
}

template <class V, class S>
Status sample_stream_v3c_unit(V& v, S& s, const SampleStreamV3cHeader& h, const UnitContext& ctx) {
  TRY(v.u(8 * h.size_bytes(), "ssvu_v3c_unit_size", s.ssvu_v3c_unit_size));
  Range r;
  const Status framing = v.enter(s.ssvu_v3c_unit_size, "the V3C unit", r);
  if constexpr (V::reading) {
    if (!framing.ok() && ctx.salvage_cut_unit && v.bits_left() >= 32) {
      s.cut_by_end_of_file = true;
      s.present_bytes = v.bits_left() / 8;
      TRY(v.enter(s.present_bytes, "the V3C unit", r));
      const Status st = v3c_unit(v, s.unit, s.present_bytes, ctx);
      v.abandon(r);
      // The video NAL unit the end of the file cuts is not kept.
      auto& nals = s.unit.video.nal_units;
      if (!nals.empty() && nals.back().payload.size() + nal_header_bytes(s.unit.video.codec) !=
                               nals.back().nal_unit_length)
        nals.pop_back();
      s.payload_status = st.ok() ? framing : st;
      return framing;
    }
  }
  TRY(framing);
  if (s.ssvu_v3c_unit_size < 4) {
    Status st = v.fail("a V3C unit of " + std::to_string(s.ssvu_v3c_unit_size) +
                       " bytes has no room for its 4-byte header");
    if constexpr (V::reading) {
      v.abandon(r);
      s.payload_status = st;
      return {};
    }
    return st;
  }
  Status st = v3c_unit(v, s.unit, s.ssvu_v3c_unit_size, ctx);
  if constexpr (V::reading) {
    if (!st.ok()) {
      v.abandon(r);
      s.payload_status = st;
      return {};
    }
  }
  TRY(st);
  return v.leave(r);
}

template Status nal_sub_bitstream(Measurer&, NalSampleStream&, uint64_t, Depth, SubBitstreamSets*);
template Status nal_sub_bitstream(Measurer&, const NalSampleStream&, uint64_t, Depth,
                                  SubBitstreamSets*);
template Status nal_sub_bitstream(Reader&, NalSampleStream&, uint64_t, Depth, SubBitstreamSets*);
template Status nal_sub_bitstream(Writer&, NalSampleStream&, uint64_t, Depth, SubBitstreamSets*);
template Status nal_sub_bitstream(Writer&, const NalSampleStream&, uint64_t, Depth,
                                  SubBitstreamSets*);
template Status sample_stream_nal_unit(Measurer&, NalUnit&, unsigned int, char const* (*)(uint64_t),
                                       Depth, uint64_t, SubBitstreamSets*);
template Status sample_stream_nal_unit(Measurer&, const NalUnit&, unsigned int,
                                       char const* (*)(uint64_t), Depth, uint64_t,
                                       SubBitstreamSets*);
template Status sample_stream_nal_unit(Reader&, NalUnit&, unsigned int, char const* (*)(uint64_t),
                                       Depth, uint64_t, SubBitstreamSets*);
template Status sample_stream_nal_unit(Writer&, NalUnit&, unsigned int, char const* (*)(uint64_t),
                                       Depth, uint64_t, SubBitstreamSets*);
template Status sample_stream_nal_unit(Writer&, const NalUnit&, unsigned int,
                                       char const* (*)(uint64_t), Depth, uint64_t,
                                       SubBitstreamSets*);
template Status sample_stream_v3c_unit(Measurer&, const SampleStreamV3cUnit&,
                                       const SampleStreamV3cHeader&, const UnitContext&);
template Status sample_stream_v3c_unit(Reader&, SampleStreamV3cUnit&, const SampleStreamV3cHeader&,
                                       const UnitContext&);
template Status sample_stream_v3c_unit(Writer&, SampleStreamV3cUnit&, const SampleStreamV3cHeader&,
                                       const UnitContext&);
template Status sample_stream_v3c_unit(Writer&, const SampleStreamV3cUnit&,
                                       const SampleStreamV3cHeader&, const UnitContext&);
template Status sub_bitstream_rbsp(Reader&, NalUnit&, uint64_t, SubBitstreamSets&);
template Status sub_bitstream_rbsp(Writer&, NalUnit&, uint64_t, SubBitstreamSets&);
template Status sub_bitstream_rbsp(Writer&, const NalUnit&, uint64_t, SubBitstreamSets&);
template Status v3c_unit(Measurer&, V3cUnit&, uint64_t, const UnitContext&);
template Status v3c_unit(Measurer&, const V3cUnit&, uint64_t, const UnitContext&);
template Status v3c_unit(Reader&, V3cUnit&, uint64_t, const UnitContext&);
template Status v3c_unit(Writer&, V3cUnit&, uint64_t, const UnitContext&);
template Status v3c_unit(Writer&, const V3cUnit&, uint64_t, const UnitContext&);
template Status video_sub_bitstream(Measurer&, VideoSubBitstream&);
template Status video_sub_bitstream(Measurer&, const VideoSubBitstream&);
template Status video_sub_bitstream(Reader&, VideoSubBitstream&);
template Status video_sub_bitstream(Writer&, VideoSubBitstream&);
template Status video_sub_bitstream(Writer&, const VideoSubBitstream&);

// The members of NalUnitRbsp, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<
    std::monostate, AtlasSequenceParameterSet, AtlasFrameParameterSet, AtlasTileLayer,
    AccessUnitDelimiter, FillerData, EmptyRbsp, SeiRbsp, AtlasAdaptationParameterSet,
    BaseMeshSequenceParameterSet, BaseMeshFrameParameterSet, BaseMeshSubmeshLayer, BaseMeshSeiRbsp,
    DisplSequenceParameterSet, DisplFrameParameterSet, DisplacementLayer>;

}  // namespace v3c
