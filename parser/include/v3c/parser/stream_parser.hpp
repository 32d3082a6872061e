// Reads a V3C sample stream (ISO/IEC 23090-5 Annex C) one unit at a time, so a file of any
// length parses in constant memory. Events go to the sink that is set at the time.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "v3c/parser/component_presence.hpp"
#include "v3c/parser/vps_store.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct ParseOptions {
  Depth depth = Depth::full;
  // Limits::max_memory is charged per unit: the parser holds one unit at a time.
  Limits limits = {};
  // A last unit cut by the end of the file is read as far as it goes (UnitContext).
  bool salvage_cut_unit = false;
  // At Depth::full: the HEVC VPS, SPS, PPS and slice segment headers of the video units are
  // shown parsed (their elements for the sink) instead of as payload bytes.
  bool video_headers = false;
};

class StreamParser {
 public:
  StreamParser(std::span<const uint8_t> file, ParseOptions options, Sink* sink = nullptr);
  StreamParser(const StreamParser&) = delete;
  StreamParser& operator=(const StreamParser&) = delete;

  void set_sink(Sink* sink) { reader_.set_sink(sink); }

  // Reads the sample stream header; call once, first.
  [[nodiscard]] Status read_header();
  const SampleStreamV3cHeader& header() const { return header_; }

  // Reads the next unit into `unit` (opening the scope units[index] for the sink). Returns false
  // at the end of the file, after the checks of the whole stream (a diagnostic for a stream of
  // no unit, and for each component a VPS announces that no unit carries). A framing failure (a
  // unit past the end of the file) fails `status` and ends the stream; a failure inside a unit is
  // in unit.payload_status and parsing goes on, unless it is the kMaxFailedUnitsInARow-th unit in a
  // row to fail: then the framing is taken as lost (garbage, zeros: every byte a unit of its own)
  // and `status` fails too, ending the stream.
  bool next(SampleStreamV3cUnit& unit, Status& status);
  static constexpr unsigned kMaxFailedUnitsInARow = 8;

  uint64_t unit_index() const { return index_; }    // index of the unit last read
  uint64_t unit_offset() const { return offset_; }  // byte offset of its v3c_unit_header
  uint64_t position() const { return bits_.position() / 8; }
  const VpsStore& vps_store() const { return vps_; }
  // The NAL sub-bitstreams' parameter sets of an atlas received so far, or nullptr.
  const SubBitstreamSets* parameter_sets(uint32_t atlas_id) const {
    const auto it = parameter_sets_.find(atlas_id);
    return it == parameter_sets_.end() ? nullptr : &it->second;
  }

 private:
  void end_of_stream();

  std::span<const uint8_t> file_;
  ParseOptions options_;
  MemoryBudget budget_;
  BitReader bits_;
  PositionMap map_;
  Reader reader_;
  SampleStreamV3cHeader header_;
  VpsStore vps_;
  ParameterSetStore parameter_sets_;
  std::unique_ptr<HevcStreamParameterSets> video_parameter_sets_;  // video_headers only
  UnitContext context_;
  uint64_t index_ = 0;
  uint64_t next_index_ = 0;
  uint64_t offset_ = 0;
  ComponentPresence presence_;
  bool ended_ = false;
  unsigned failed_in_a_row_ = 0;
  uint64_t failed_from_ = 0;  // byte offset of the first unit of the failing run
};

}  // namespace v3c
