// A V3C sample stream as the decoding processes see it: its units one at a time, each a shared,
// immutable value that stays valid (bytes included) for as long as someone holds it, and the
// parameter sets received so far, read-only. Memory is bounded by the units the caller keeps, not
// by the file: the pages of the file before the unit being read are given back to the system
// (and read again if a unit still held touches them).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c {

// A unit of a stream; its payloads view the stream's bytes, which it keeps alive.
using UnitRef = std::shared_ptr<const SampleStreamV3cUnit>;

class Stream {
 public:
  // Reads `data`, which the caller keeps alive while it holds the stream or one of its units.
  explicit Stream(std::span<const uint8_t> data, ParseOptions options = {}, Sink* sink = nullptr);
  // Reads an open file, which the stream and every unit it gives out keep mapped.
  explicit Stream(std::shared_ptr<InputFile> file, ParseOptions options = {}, Sink* sink = nullptr);
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;

  // Opens `path` ("-": standard input) and reads its sample stream header.
  [[nodiscard]] static Status open(const std::string& path, ParseOptions options,
                                   std::unique_ptr<Stream>& out);

  // Reads the sample stream header; call once, first (open() does).
  [[nodiscard]] Status read_header() { return parser_.read_header(); }
  const SampleStreamV3cHeader& header() const { return parser_.header(); }

  // The next unit, as StreamParser::next reads it (`status` and the end of the stream alike).
  bool next(UnitRef& unit, Status& status);

  // The VPS a unit refers to, as received before it; nullptr for none.
  const V3cParameterSet* vps_of(const V3cUnitHeader& h) const {
    return parser_.vps_store().get(h.vuh_v3c_parameter_set_id);
  }
  const VpsStore& vps_store() const { return parser_.vps_store(); }
  // The atlas, base-mesh and displacement parameter sets of an atlas received so far; nullptr
  // before the first NAL unit of that atlas.
  const SubBitstreamSets* parameter_sets(uint32_t atlas_id) const {
    return parser_.parameter_sets(atlas_id);
  }

  uint64_t unit_index() const { return parser_.unit_index(); }
  uint64_t unit_offset() const { return parser_.unit_offset(); }
  uint64_t position() const { return parser_.position(); }
  // The file read, or nullptr for bytes given.
  const InputFile* file() const { return file_.get(); }

 private:
  std::shared_ptr<InputFile> file_;
  StreamParser parser_;
};

}  // namespace v3c
