#include "v3c/parser/stream.hpp"

#include <utility>

namespace v3c {
namespace {

// A unit and what its views point into.
struct HeldUnit {
  SampleStreamV3cUnit unit;
  std::shared_ptr<const InputFile> file;
};

}  // namespace

Stream::Stream(std::span<const uint8_t> data, ParseOptions options, Sink* sink)
    : parser_(data, options, sink) {}

Stream::Stream(std::shared_ptr<InputFile> file, ParseOptions options, Sink* sink)
    : file_(std::move(file)), parser_(file_->data(), options, sink) {}

Status Stream::open(const std::string& path, ParseOptions options, std::unique_ptr<Stream>& out) {
  auto file = std::make_shared<InputFile>();
  TRY(file->open(path));
  out = std::make_unique<Stream>(std::move(file), options);
  return out->read_header();
}

bool Stream::next(UnitRef& unit, Status& status) {
  auto held = std::make_shared<HeldUnit>();
  held->file = file_;
  if (!parser_.next(held->unit, status)) {
    unit.reset();
    return false;
  }
  if (file_) file_->release_before(parser_.unit_offset());
  unit = UnitRef(held, &held->unit);
  return true;
}

}  // namespace v3c
