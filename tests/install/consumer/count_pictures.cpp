// Decodes an Annex-B HEVC stream through the installed decoder library: count_pictures FILE
#include <cstdio>
#include <fstream>
#include <iterator>
#include <v3c/decoder/video/video_decoder.hpp>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 1;
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<uint8_t> stream((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
  int pictures = 0;
  const v3c::Status st =
      v3c::video::decode_annex_b(stream, v3c::VideoCodec::hevc, argv[1], [&](const auto&) {
        ++pictures;
        return true;
      });
  if (!st.ok()) {
    std::fprintf(stderr, "%s\n", st.describe().c_str());
    return 3;
  }
  std::printf("%d pictures\n", pictures);
  return 0;
}
