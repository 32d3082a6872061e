// Atlas throughput benchmark (run by scripts/bench.sh).
//
//   v3c_atlas_bench make SOURCE OUT MIN_PATCHES
//     Writes OUT, a V3C sample stream of atlas data only: the VPS of SOURCE, then V3C_AD units
//     through our Writer: the first with SOURCE's atlas parameter sets, every one with
//     SOURCE's atlas tile layers repeated, until OUT carries at least MIN_PATCHES patches.
//   v3c_atlas_bench read FILE RUNS
//     Parses FILE at full depth with no sink RUNS times and prints the best time and the patch
//     data units per second, as `key=value` lines.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <variant>
#include <vector>

#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"

namespace {

constexpr size_t kTileLayersPerUnit = 256;  // keeps each unit, read whole, small

int fail(const std::string& message) {
  std::fprintf(stderr, "v3c_atlas_bench: %s\n", message.c_str());
  return 1;
}

bool parse_count(std::string_view text, uint64_t& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc{} && ptr == end && value > 0;
}

size_t patches_of(const v3c::NalUnit& n) {
  const auto* l = std::get_if<v3c::AtlasTileLayer>(&n.structure);
  return l ? l->data.patch_count() : 0;
}

size_t patches_of(const v3c::V3cUnit& u) {
  size_t count = 0;
  for (const auto& n : u.nal_stream.nal_units) count += patches_of(n);
  return count;
}

int make(const std::string& source_path, const std::string& out_path, uint64_t min_patches) {
  v3c::InputFile input;
  if (v3c::Status st = input.open(source_path); !st.ok()) return fail(st.error().message);
  v3c::StreamParser parser(input.data(), v3c::ParseOptions{v3c::Depth::full});
  if (v3c::Status st = parser.read_header(); !st.ok())
    return fail(source_path + ": " + st.describe());

  // The source's VPS and first atlas unit; the parsed units keep their RBSP buffers.
  std::vector<v3c::SampleStreamV3cUnit> units;
  v3c::SampleStreamV3cUnit unit;
  v3c::Status st;
  constexpr size_t none = static_cast<size_t>(-1);
  size_t vps_index = none;
  size_t atlas_index = none;
  while ((vps_index == none || atlas_index == none) && parser.next(unit, st)) {
    if (!st.ok()) return fail(source_path + ": " + st.describe());
    if (!unit.payload_status.ok()) return fail(source_path + ": " + unit.payload_status.describe());
    const auto type = unit.unit.header.vuh_unit_type;
    if (type == v3c::V3C_VPS && vps_index == none) vps_index = units.size();
    if (type == v3c::V3C_AD && atlas_index == none) atlas_index = units.size();
    units.push_back(std::move(unit));
  }
  if (vps_index == none || atlas_index == none)
    return fail(source_path + " has no VPS or no atlas unit");
  const v3c::SampleStreamV3cUnit* vps = &units[vps_index];
  const v3c::SampleStreamV3cUnit* atlas = &units[atlas_index];

  std::vector<v3c::NalUnit> parameter_sets;
  std::vector<v3c::NalUnit> tile_layers;
  for (const auto& n : atlas->unit.nal_stream.nal_units) {
    if (!n.rbsp_parsed) continue;
    if (std::holds_alternative<v3c::AtlasTileLayer>(n.structure))
      tile_layers.push_back(n);
    else if (std::holds_alternative<v3c::AtlasSequenceParameterSet>(n.structure) ||
             std::holds_alternative<v3c::AtlasFrameParameterSet>(n.structure))
      parameter_sets.push_back(n);
  }
  size_t patches_per_round = 0;
  for (const auto& n : tile_layers) patches_per_round += patches_of(n);
  if (patches_per_round == 0) return fail(source_path + ": its atlas carries no patch");

  std::FILE* out = std::fopen(out_path.c_str(), "wb");
  if (!out) return fail("cannot write " + out_path + ": " + std::strerror(errno));
  std::vector<char> buffer(size_t{1} << 20);
  std::setvbuf(out, buffer.data(), _IOFBF, buffer.size());

  v3c::SampleStreamV3cHeader header = parser.header();
  header.ssvh_unit_size_precision_bytes_minus1 = 3;  // room for units of any size here
  v3c::StreamWriter writer(out);
  v3c::ParameterSetStore sets;
  st = writer.write_header(header);
  if (st.ok()) st = writer.write_unit(*vps);
  uint64_t patches = 0;
  uint64_t ad_units = 0;
  while (st.ok() && patches < min_patches) {
    v3c::SampleStreamV3cUnit ad;
    ad.unit.header = atlas->unit.header;
    ad.unit.nal_stream.header = atlas->unit.nal_stream.header;
    auto& nal_units = ad.unit.nal_stream.nal_units;
    if (ad_units == 0) nal_units = parameter_sets;
    while (nal_units.size() < kTileLayersPerUnit && patches < min_patches) {
      for (const auto& n : tile_layers) nal_units.push_back(n);
      patches += patches_per_round;
    }
    st = v3c::finalize_sizes(ad, &sets);
    if (st.ok()) st = writer.write_unit(ad);
    ++ad_units;
  }
  const bool closed = std::fclose(out) == 0;
  if (!st.ok()) return fail(out_path + ": " + st.describe());
  if (!closed) return fail("writing " + out_path + " failed: " + std::strerror(errno));
  std::printf("file=%s\nbytes=%llu\npatches=%llu\natlas_units=%llu\n", out_path.c_str(),
              static_cast<unsigned long long>(writer.bytes_written()),
              static_cast<unsigned long long>(patches), static_cast<unsigned long long>(ad_units));
  return 0;
}

int read(const std::string& path, uint64_t runs) {
  v3c::InputFile input;
  if (v3c::Status st = input.open(path); !st.ok()) return fail(st.error().message);
  double best = 0;
  uint64_t patches = 0;
  for (uint64_t run = 0; run < runs; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    v3c::StreamParser parser(input.data(), v3c::ParseOptions{v3c::Depth::full});
    if (v3c::Status st = parser.read_header(); !st.ok()) return fail(path + ": " + st.describe());
    v3c::SampleStreamV3cUnit unit;
    v3c::Status st;
    uint64_t count = 0;
    while (parser.next(unit, st)) {
      if (!st.ok()) return fail(path + ": " + st.describe());
      if (!unit.payload_status.ok()) return fail(path + ": " + unit.payload_status.describe());
      count += patches_of(unit.unit);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (run == 0 || s < best) best = s;
    patches = count;
  }
  std::printf("bytes=%zu\npatches=%llu\nseconds=%.6f\npdus_per_second=%.0f\nmb_per_second=%.1f\n",
              input.data().size(), static_cast<unsigned long long>(patches), best,
              static_cast<double>(patches) / best,
              static_cast<double>(input.data().size()) / best / 1e6);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view usage =
      "Usage: v3c_atlas_bench make SOURCE OUT MIN_PATCHES\n"
      "       v3c_atlas_bench read FILE RUNS\n";
  uint64_t count = 0;
  if (argc == 5 && std::string_view(argv[1]) == "make" && parse_count(argv[4], count))
    return make(argv[2], argv[3], count);
  if (argc == 4 && std::string_view(argv[1]) == "read" && parse_count(argv[3], count))
    return read(argv[2], count);
  std::fputs(usage.data(), stderr);
  return 1;
}
