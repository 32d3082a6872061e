// A stream's units through frame assembly, for the tests of the decoder (header only: the
// support library does not link the decoder).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/parser/stream.hpp"

namespace v3c::test {

struct Assembled {
  std::vector<decoder::AssembledFrame> frames;
  std::vector<std::string> diagnostics;
};

// Every unit fed `times(unit)` times (0 drops it; once without `times`); each unit and the
// stream must read without a failure.
inline Assembled assemble(const std::filesystem::path& path,
                          decoder::FrameAssembler::Options options = {},
                          const std::function<int(const SampleStreamV3cUnit&)>& times = {}) {
  std::unique_ptr<Stream> stream;
  EXPECT_TRUE(Stream::open(path.string(), ParseOptions{Depth::full}, stream).ok()) << path;
  decoder::FrameAssembler assembler(options);
  Assembled out;
  Status st;
  for (UnitRef unit; stream && stream->next(unit, st);) {
    EXPECT_TRUE(unit->payload_status.ok()) << unit->payload_status.describe();
    const V3cParameterSet* vps = stream->vps_of(unit->unit.header);
    for (int i = times ? times(*unit) : 1; i > 0; --i) assembler.add(unit, vps);
    while (auto f = assembler.pop()) out.frames.push_back(std::move(*f));
  }
  EXPECT_TRUE(st.ok()) << st.describe();
  assembler.finish();
  while (auto f = assembler.pop()) out.frames.push_back(std::move(*f));
  for (const decoder::FrameDiagnostic& d : assembler.diagnostics())
    out.diagnostics.push_back(d.message);
  return out;
}

}  // namespace v3c::test
