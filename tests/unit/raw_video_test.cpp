// Raw video file layouts from their names, against FFmpeg's pixel format definitions: plane
// sizes of 4:2:0, 4:4:4 and 4:0:0 at 8 and 10 bits, odd sizes rounded up, and the names refused.
#include <gtest/gtest.h>

#include "v3c/decoder/video/raw_video.hpp"

namespace v3c::video {
namespace {

TEST(RawVideo, LayoutFromTheName) {
  const auto a = raw_video_layout("unit004_avd_atlas0_attr0_map0_1024x1024_yuv420p10le.yuv");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->stem, "unit004_avd_atlas0_attr0_map0");
  EXPECT_EQ(a->width, 1024u);
  EXPECT_EQ(a->height, 1024u);
  EXPECT_EQ(a->bit_depth, 10);
  EXPECT_EQ(a->chroma_format, ChromaFormat::yuv420);
  EXPECT_EQ(a->plane_bytes, (std::vector<size_t>{2u << 20, 2u << 18, 2u << 18}));
  EXPECT_EQ(a->picture_bytes(), 3u << 20);

  const auto odd = raw_video_layout("s1_0003_17x9_yuv420p.yuv");  // chroma 9 x 5
  ASSERT_TRUE(odd);
  EXPECT_EQ(odd->stem, "s1_0003");
  EXPECT_EQ(odd->plane_bytes, (std::vector<size_t>{153, 45, 45}));

  const auto full = raw_video_layout("t_16x8_yuv444p.yuv");
  ASSERT_TRUE(full);
  EXPECT_EQ(full->chroma_format, ChromaFormat::yuv444);
  EXPECT_EQ(full->plane_bytes, (std::vector<size_t>{128, 128, 128}));

  const auto gray = raw_video_layout("g_16x8_gray10le.yuv");
  ASSERT_TRUE(gray);
  EXPECT_EQ(gray->chroma_format, ChromaFormat::yuv400);
  EXPECT_EQ(gray->plane_bytes, (std::vector<size_t>{256}));
}

TEST(RawVideo, NamesThatAreNotPlanarYuvAreRefused) {
  for (const char* name :
       {"x_16x8_rgb24.yuv", "x_16x8_nv12.yuv", "x_16x8_yuv420p10be.yuv", "x_16x8_yuva420p.yuv",
        "x_16x8_notaformat.yuv", "x_0x8_yuv420p.yuv", "x_16x_yuv420p.yuv", "x_16x8_yuv420p.rgb",
        "16x8_yuv420p.yuv", "x_99999x8_yuv420p.yuv", "x.yuv"})
    EXPECT_FALSE(raw_video_layout(name)) << name;
}

}  // namespace
}  // namespace v3c::video
