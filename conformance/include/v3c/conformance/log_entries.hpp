// A conformance log as checks: each `Key = value` of each line, named by the frame and the
// component it belongs to, so that two logs (or a log and a suite manifest) are compared value by
// value and a difference is named where it is (docs/conformance.md, "Checks").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace v3c::conformance {

struct LogEntry {
  std::string kind;  // the log's kind: "rec_mframe_log", "picture_log", ...
  // The frame (the last IdxOutOrderCntVal or AtlasFrameIndex before or on the line); none for a
  // value of the whole stream or of a picture-log section (its Width and Height).
  std::optional<uint64_t> frame;
  // The kind without "_log", then the section and the ids the line is under, as
  // "basemesh.submesh2", "picture.attribute.map0.attr0.part0", "tile.tile1"; "atlas<j>." first for
  // atlas j > 0.
  std::string component;
  std::string key;  // "MD5checksum"; "key#2" for the second of a name under one frame/component
  std::string value;
  size_t line = 0;  // in the log, from 1
};

// A component's name in atlas `atlas_id`: `name`, "atlas<j>.<name>" for atlas j > 0.
std::string atlas_component(uint32_t atlas_id, std::string_view name);

// The checks of a log of atlas `atlas_id`. A line without `=` is a section name (of the picture
// log) or, where no section is expected, a value with the key "text".
std::vector<LogEntry> log_entries(std::string_view kind, uint32_t atlas_id, std::string_view text);

}  // namespace v3c::conformance
