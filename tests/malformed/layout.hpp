// The layout of a V3C sample stream, found by the test itself (not by the tool under test): the
// offsets of every unit and, inside the NAL sample streams and the video units, of every NAL
// unit. Expected error positions are derived from it. The walk stops quietly where the framing
// runs past the end, so it can also describe a corrupted stream as far as it goes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace v3c::malformed {

struct NalLayout {
  uint64_t size_at = 0;  // first byte of its size (ssnu_nal_unit_size or nal_unit_length)
  uint64_t header = 0;   // first byte of its NAL unit header
  uint64_t size = 0;     // size from that header on
};

struct UnitLayout {
  uint64_t size_at = 0;  // first byte of ssvu_v3c_unit_size
  uint64_t header = 0;   // first byte of v3c_unit_header
  uint64_t size = 0;
  unsigned type = 0;            // vuh_unit_type
  unsigned nal_size_bytes = 0;  // NAL sample stream units: the ssnu size precision; video: 4
  std::vector<NalLayout> nals;
};

struct StreamLayout {
  unsigned size_bytes = 0;  // ssvu size precision
  std::vector<UnitLayout> units;
  uint64_t file_size = 0;
};

StreamLayout layout_of(std::span<const uint8_t> data);

}  // namespace v3c::malformed
