// v3c_video_bench STREAM.hevc RUNS: decodes an Annex-B HEVC stream (as `v3c extract` writes it)
// through v3c::video::decode_annex_b RUNS times, pictures handed to a callback that keeps
// nothing, and prints the best time as `key=value` lines (run by scripts/bench-video.sh).
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "v3c/decoder/video/video_decoder.hpp"

int main(int argc, char** argv) {
  uint64_t runs = 0;
  if (argc != 3) {
    std::fputs("Usage: v3c_video_bench STREAM.hevc RUNS\n", stderr);
    return 1;
  }
  const std::string_view runs_text = argv[2];
  const auto [ptr, ec] =
      std::from_chars(runs_text.data(), runs_text.data() + runs_text.size(), runs);
  if (ec != std::errc{} || runs == 0) {
    std::fprintf(stderr, "v3c_video_bench: bad RUNS: %s\n", argv[2]);
    return 1;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<uint8_t> stream((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "v3c_video_bench: cannot read %s\n", argv[1]);
    return 1;
  }
  double best = 0;
  uint64_t pictures = 0;
  for (uint64_t run = 0; run < runs; ++run) {
    uint64_t count = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const v3c::Status st = v3c::video::decode_annex_b(stream, v3c::VideoCodec::hevc, argv[1],
                                                      [&count](const v3c::video::Picture&) {
                                                        ++count;
                                                        return true;
                                                      });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!st.ok()) {
      std::fprintf(stderr, "v3c_video_bench: %s\n", st.describe().c_str());
      return 3;
    }
    if (run == 0 || s < best) best = s;
    pictures = count;
  }
  std::printf("pictures=%llu\nseconds=%.6f\npictures_per_second=%.2f\n",
              static_cast<unsigned long long>(pictures), best,
              static_cast<double>(pictures) / best);
  return 0;
}
