#include "v3c/parser/stream_parser.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>
#include <string_view>

namespace v3c {

StreamParser::StreamParser(std::span<const uint8_t> file, ParseOptions options, Sink* sink)
    : file_(file),
      options_(options),
      budget_{options.limits, 0},
      bits_(file),
      reader_(bits_, map_, sink) {
  reader_.set_budget(&budget_);
  context_.depth = options_.depth;
  context_.salvage_cut_unit = options_.salvage_cut_unit;
  context_.vps_by_id = [this](unsigned id) { return vps_.get(id); };
  context_.parameter_sets = &parameter_sets_;
  if (options_.video_headers) {
    video_parameter_sets_ = std::make_unique<HevcStreamParameterSets>();
    context_.video_parameter_sets = video_parameter_sets_.get();
  }
}

namespace {

bool starts_with(std::span<const uint8_t> data, size_t at, std::string_view bytes) {
  if (data.size() < at + bytes.size()) return false;
  for (size_t i = 0; i < bytes.size(); ++i)
    if (data[at + i] != static_cast<uint8_t>(bytes[i])) return false;
  return true;
}

// What a file that is no V3C sample stream is, when its first bytes say so. Any first byte is a
// sample_stream_v3c_header, so without this such a file parses as units of garbage.
std::optional<std::string> foreign_format(std::span<const uint8_t> data) {
  using namespace std::string_view_literals;
  if (starts_with(data, 0, "\0\0\0\1"sv) || starts_with(data, 0, "\0\0\1"sv))
    return "this is an Annex-B byte stream (start codes), such as a raw HEVC stream, not a V3C "
           "sample stream; an HEVC decoder reads it as it is";
  if (starts_with(data, 0, "DRACO"))
    return "this is a Draco file, not a V3C sample stream; draco_decoder decodes it";
  if (starts_with(data, 4, "ftyp"))
    return "this is an ISOBMFF (MP4) file, not a V3C sample stream: V3C carried in ISOBMFF "
           "(ISO/IEC 23090-10) is not read; take the V3C bitstream out of it first";
  return std::nullopt;
}

}  // namespace

Status StreamParser::read_header() {
  if (file_.empty()) return Status(Error{"the file is empty: no sample_stream_v3c_header", "", 0});
  if (auto what = foreign_format(file_)) return Status(Error{*what, "", 0});
  return sample_stream_v3c_header(reader_, header_);
}

bool StreamParser::next(SampleStreamV3cUnit& unit, Status& status) {
  status = {};
  if (bits_.bits_left() == 0) {
    if (!ended_) end_of_stream();
    return false;
  }
  // The buffer of NAL units is kept from unit to unit, empty. Made again for every unit, its
  // growth moved every NAL unit again and again, and, depending on what else the heap held, the
  // allocator gave the freed buffer back to the system and took it again page by page (the
  // stats bench's atlas of 1M patches in 1916 units: 730 K page faults, 8.5 s instead of 1.4).
  std::vector<NalUnit> nal_units = std::move(unit.unit.nal_stream.nal_units);
  nal_units.clear();
  unit = SampleStreamV3cUnit{};
  unit.unit.nal_stream.nal_units = std::move(nal_units);
  budget_.used = 0;
  index_ = next_index_++;
  auto scope = reader_.scope(Name("units", index_), "ISO/IEC 23090-5 C.2.2");
  const unsigned size_bytes = header_.size_bytes();
  offset_ = bits_.position() / 8 + size_bytes;
  if (bits_.bits_left() >= 8u * size_bytes) {
    reader_.attribute("offset", offset_);
    reader_.attribute("size", bits_.peek(8 * size_bytes));
  }
  status = sample_stream_v3c_unit(reader_, unit, header_, context_);
  if (!status.ok()) return true;
  if (unit.ssvu_v3c_unit_size >= 4) presence_.saw(unit.unit.header);
  failed_in_a_row_ = unit.payload_status.ok() ? 0 : failed_in_a_row_ + 1;
  if (failed_in_a_row_ == kMaxFailedUnitsInARow) {
    status =
        Status(Error{fmt::format("{} V3C units in a row failed: this is not a V3C sample stream "
                                 "from byte {} on, and the rest of the file is not read",
                                 kMaxFailedUnitsInARow, failed_from_),
                     fmt::format("units[{}]", index_), bits_.position()});
    return true;
  }
  if (failed_in_a_row_ == 1) failed_from_ = offset_ - size_bytes;
  if (unit.payload_status.ok() && !unit.unit.opaque_payload &&
      unit.unit.header.vuh_unit_type == V3C_VPS)
    vps_.put(unit.unit.vps);
  return true;
}

void StreamParser::end_of_stream() {
  ended_ = true;
  if (!presence_.saw_any_unit()) {
    reader_.diagnose(Severity::error, "no-v3c-unit",
                     "the sample stream has no V3C unit: a V3C bitstream has at least its VPS");
    return;
  }
  for (std::string& m : presence_.missing(vps_))
    reader_.diagnose(Severity::error, "component-missing", std::move(m));
}

}  // namespace v3c
