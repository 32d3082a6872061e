// HEVC parameter-set NAL units (ITU-T H.265 7.3.1.1, 7.3.2.2, 7.3.2.3) read from and written to
// whole NAL units: the 2-byte header, then the RBSP with emulation prevention (7.4.2).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/sink.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/nal_unit_header.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"
#include "v3c/syntax/video/hevc_pps.hpp"
#include "v3c/syntax/video/hevc_slice_segment_header.hpp"
#include "v3c/syntax/video/hevc_sps.hpp"

namespace v3c {

// The SPS and PPS received so far, by id; a set re-sent replaces the earlier one.
struct HevcParameterSets {
  std::array<std::optional<HevcSps>, 16> sps;
  std::array<std::optional<HevcPps>, 64> pps;

  const HevcSps* find_sps(uint32_t id) const { return id < 16 && sps[id] ? &*sps[id] : nullptr; }
  // The PPS with this id and the SPS it names (each nullptr when not received).
  HevcSliceParameterSets for_slice(uint32_t pps_id) const {
    HevcSliceParameterSets found;
    if (pps_id < pps.size() && pps[pps_id]) {
      found.pps = &*pps[pps_id];
      found.sps = find_sps(found.pps->pps_seq_parameter_set_id);
    }
    return found;
  }
};

// The parameter sets of each video sub-bitstream of a stream: its units of one type, atlas,
// attribute, map and auxiliary flag make one HEVC stream.
class HevcStreamParameterSets {
 public:
  // Sets of more sub-bitstreams than this are not kept (some 110 KB each): their NAL units are
  // not shown parsed.
  static constexpr size_t kMaxStreams = 32;
  // nullptr for a sub-bitstream past kMaxStreams.
  HevcParameterSets* of(const V3cUnitHeader& unit);

 private:
  std::map<std::array<unsigned, 5>, std::unique_ptr<HevcParameterSets>> streams_;
};

// Reading for a sink: the payload (after the 2-byte header) of an HEVC NAL unit as its syntax
// structure, emulation_prevention_three_bytes where they stand: a VPS, SPS or PPS whole (an SPS
// or PPS then kept in `sets`), a slice segment's header (its slice data as bytes). Other NAL
// unit types stay nal_unit_payload bytes, and so does a structure that cannot be read (the
// failure reported as a diagnostic). `payload` keeps the bytes, for writing.
Status show_hevc_nal_unit_payload(Reader& v, const VideoNalUnitHeader& header,
                                  uint64_t payload_bytes, Bytes& payload, HevcParameterSets& sets);

// What one NAL unit held.
struct HevcNalUnitInfo {
  VideoNalUnitHeader header;
  const HevcSps* sps = nullptr;  // into the HevcParameterSets, when the NAL unit is an SPS
  const HevcPps* pps = nullptr;  // likewise for a PPS
};

// Reads one NAL unit, given from its header on, that starts at file byte `file_offset`: its
// header, and when it is an SPS or a PPS its RBSP into `sets` (a PPS is read with the SPS its
// pps_seq_parameter_set_id names, if received). Fails when the header or the parameter set
// cannot be read, or when bits follow its rbsp_trailing_bits; other NAL unit types are not read
// past the header. The lists of the set are within `limits`, the set's memory charged on its
// own.
Status read_hevc_nal_unit(std::span<const uint8_t> nal_unit, uint64_t file_offset,
                          HevcParameterSets& sets, HevcNalUnitInfo& info, Sink* sink = nullptr,
                          const Limits& limits = {});

// The NAL unit (header, then the RBSP with emulation prevention) of an SPS or a PPS.
Status write_hevc_sps_nal_unit(const VideoNalUnitHeader& header, const HevcSps& sps,
                               std::vector<uint8_t>& out);
Status write_hevc_pps_nal_unit(const VideoNalUnitHeader& header, const HevcPps& pps,
                               const HevcSps* sps, std::vector<uint8_t>& out);

}  // namespace v3c
