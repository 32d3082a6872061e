// video_pictures: HEVC NAL units grouped into pictures (ITU-T H.265 7.4.2.4.4), with their
// picture order counts (8.3.1).
//   1. Hand-made NAL sequences: access-unit boundaries (parameter sets, AUD and prefix SEI
//      between pictures, suffix SEI, FD, EOS and EOB), POC wrap-around and prevTid0Pic, CVS
//      starts, output order, and the failures (missing PPS or SPS, unreadable header, codec).
//   2. Every video unit of every stream: the picture count of the MANIFEST (V-PCC) or of the
//      reference decoder's picture log (V-DMC), the bits summing to the unit's size (which the
//      MANIFEST gives for V-DMC).
//   3. Every video unit, each unit again with AUD, SEI, parameter sets and filler data between
//      its pictures and twice over with an EOS between, and girlshy.h265, against FFmpeg's
//      ffprobe: per frame in output order, the access unit's position and size in the Annex-B
//      file (so the decoding order and the boundaries) and pict_type.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/cli.hpp"
#include "support/picture_log.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/video/video_pictures.hpp"
#include "v3c/parser/annexb.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
using video::video_pictures;
using video::VideoPicture;

// ---------------------------------------------------------------- hand-made NAL sequences

// nal_unit_type values (H.265 Table 7-1).
enum : uint8_t {
  TRAIL_N = 0,
  TRAIL_R = 1,
  RASL_N = 8,
  IDR_W_RADL = 19,
  IDR_N_LP = 20,
  CRA = 21,
  VPS = 32,
  SPS = 33,
  PPS = 34,
  AUD = 35,
  EOS = 36,
  EOB = 37,
  FD = 38,
  PREFIX_SEI = 39,
  SUFFIX_SEI = 40,
};
constexpr char kI = 2, kP = 1, kB = 0;  // slice_type

VideoNalUnit nal_unit(uint8_t type, std::vector<uint8_t> payload, uint8_t temporal_id_plus1 = 1,
                      uint8_t layer = 0) {
  VideoNalUnit n;
  n.header.nal_unit_type = type;
  n.header.nuh_layer_id = layer;
  n.header.nuh_temporal_id_plus1 = temporal_id_plus1;
  n.nal_unit_length = static_cast<uint32_t>(2 + payload.size());
  n.payload = Bytes(std::move(payload));
  return n;
}

// A whole NAL unit (from its header) as a VideoNalUnit of a sub-bitstream.
VideoNalUnit from_nal_bytes(const std::vector<uint8_t>& bytes) {
  EXPECT_GE(bytes.size(), 2u);
  const auto type = static_cast<uint8_t>((bytes[0] >> 1) & 0x3f);
  const auto layer = static_cast<uint8_t>(((bytes[0] & 1) << 5) | (bytes[1] >> 3));
  const auto tid = static_cast<uint8_t>(bytes[1] & 7);
  return nal_unit(type, {bytes.begin() + 2, bytes.end()}, tid, layer);
}

VideoNalUnitHeader header_of(uint8_t type) {
  VideoNalUnitHeader h;
  h.nal_unit_type = type;
  return h;
}

// A small Main SPS with 4-bit POC LSBs (MaxPicOrderCntLsb 16).
VideoNalUnit sps_nal(uint32_t id = 0) {
  HevcSps s;
  s.profile_tier_level.general.profile_idc = 1;
  s.profile_tier_level.general.profile_compatibility_flag[1] = true;
  s.sps_seq_parameter_set_id = id;
  s.pic_width_in_luma_samples = 64;
  s.pic_height_in_luma_samples = 64;
  s.sub_layer_ordering.resize(1);
  s.log2_diff_max_min_luma_coding_block_size = 1;
  s.log2_max_pic_order_cnt_lsb_minus4 = 0;
  std::vector<uint8_t> bytes;
  const Status st = write_hevc_sps_nal_unit(header_of(SPS), s, bytes);
  EXPECT_TRUE(st.ok()) << st.describe();
  return from_nal_bytes(bytes);
}

VideoNalUnit pps_nal(uint32_t id = 0, uint32_t sps_id = 0, uint8_t extra_bits = 0,
                     bool output_flag_present = false) {
  HevcPps p;
  p.pps_pic_parameter_set_id = id;
  p.pps_seq_parameter_set_id = sps_id;
  p.num_extra_slice_header_bits = extra_bits;
  p.output_flag_present_flag = output_flag_present;
  std::vector<uint8_t> bytes;
  const Status st = write_hevc_pps_nal_unit(header_of(PPS), p, nullptr, bytes);
  EXPECT_TRUE(st.ok()) << st.describe();
  return from_nal_bytes(bytes);
}

struct Slice {
  uint8_t type = TRAIL_R;
  bool first = true;  // first_slice_segment_in_pic_flag
  char slice_type = kP;
  uint32_t poc_lsb = 0;
  uint8_t temporal_id_plus1 = 1;
  uint32_t pps_id = 0;
  uint8_t extra_bits = 0;  // num_extra_slice_header_bits of the PPS
  bool output_flag_present = false;
  bool pic_output_flag = true;
};

// A slice segment NAL unit: the header as 7.3.6.1 codes it for the small SPS (4-bit POC LSB),
// then bytes standing for the rest of the header and the slice data.
VideoNalUnit slice_nal(const Slice& s) {
  BitWriter w;
  w.write(s.first, 1);
  if (s.type >= 16 && s.type <= 23) w.write(0, 1);  // no_output_of_prior_pics_flag
  w.write_ue(s.pps_id);
  if (!s.first) {
    w.write(5, 6);  // slice_segment_address and more: not read
  } else {
    w.write(0x55, s.extra_bits);  // slice_reserved_flag
    w.write_ue(static_cast<uint64_t>(s.slice_type));
    if (s.output_flag_present) w.write(s.pic_output_flag, 1);
    if (s.type != IDR_W_RADL && s.type != IDR_N_LP) w.write(s.poc_lsb, 4);
  }
  w.write(1, 1);
  while (!w.byte_aligned()) w.write(0, 1);
  w.write_bytes(std::vector<uint8_t>{0x00, 0x00, 0x01, 0x9a, 0x00, 0x00, 0x00, 0x42});
  return nal_unit(s.type, insert_emulation_prevention(w.buffer()), s.temporal_id_plus1);
}

VideoSubBitstream stream(std::vector<VideoNalUnit> nal_units) {
  VideoSubBitstream v;
  v.codec = VideoCodec::hevc;
  v.nal_units = std::move(nal_units);
  return v;
}

std::vector<VideoPicture> pictures_of(const VideoSubBitstream& v) {
  std::vector<VideoPicture> out;
  const Status st = video_pictures(v, out);
  EXPECT_TRUE(st.ok()) << st.describe();
  return out;
}

// Every NAL unit in exactly one picture, in order; bits of each as the brief defines them.
void expect_partition(const VideoSubBitstream& v, const std::vector<VideoPicture>& pictures) {
  size_t next = 0;
  for (const VideoPicture& p : pictures) {
    EXPECT_EQ(p.first_nal, next);
    EXPECT_GT(p.nal_count, 0u);
    uint64_t bits = 0;
    for (size_t i = p.first_nal; i < p.first_nal + p.nal_count && i < v.nal_units.size(); ++i)
      bits += 8 * (4 + uint64_t{v.nal_units[i].nal_unit_length});
    EXPECT_EQ(p.bits, bits) << "picture " << p.decode_index;
    next = p.first_nal + p.nal_count;
  }
  if (!pictures.empty()) {
    EXPECT_EQ(next, v.nal_units.size());
  }
}

TEST(VideoPictures, AccessUnitBoundaries) {
  const VideoSubBitstream v = stream({
      nal_unit(VPS, {0x0c, 0x01, 0xff}),                            // 0  picture 0
      sps_nal(),                                                    // 1
      pps_nal(),                                                    // 2
      nal_unit(PREFIX_SEI, {0x05, 0x01, 0x80}),                     // 3
      slice_nal({.type = IDR_W_RADL, .slice_type = kI}),            // 4
      slice_nal({.type = IDR_W_RADL, .first = false}),              // 5
      nal_unit(SUFFIX_SEI, {0x84, 0x01, 0x80}),                     // 6
      nal_unit(AUD, {0x50}),                                        // 7  picture 1
      nal_unit(PREFIX_SEI, {0x05, 0x01, 0x80}),                     // 8
      slice_nal({.poc_lsb = 1}),                                    // 9
      nal_unit(FD, {0xff, 0xff, 0x80}),                             // 10
      pps_nal(),                                                    // 11 picture 2: a PPS re-sent
      slice_nal({.slice_type = kB, .poc_lsb = 2}),                  // 12
      nal_unit(PREFIX_SEI, {0x05, 0x01, 0x80}),                     // 13 between two segments
      slice_nal({.type = TRAIL_R, .first = false}),                 // 14
      nal_unit(SUFFIX_SEI, {0x84, 0x01, 0x80}),                     // 15
      nal_unit(EOS, {}),                                            // 16
      slice_nal({.type = CRA, .slice_type = kI, .poc_lsb = 5}),     // 17 picture 3, new CVS
      slice_nal({.type = RASL_N, .slice_type = kB, .poc_lsb = 3}),  // 18 picture 4
      nal_unit(EOB, {}),                                            // 19
  });
  const auto pictures = pictures_of(v);
  ASSERT_EQ(pictures.size(), 5u);
  expect_partition(v, pictures);
  const std::vector<std::pair<size_t, size_t>> extents = {
      {0, 7}, {7, 4}, {11, 6}, {17, 1}, {18, 2}};
  const std::vector<int64_t> pocs = {0, 1, 2, 5, 3};
  const std::vector<uint32_t> cvss = {0, 0, 0, 1, 1};
  const std::vector<uint64_t> output = {0, 1, 2, 4, 3};
  const std::string types = "IPBIB";
  const std::vector<uint8_t> nal_types = {IDR_W_RADL, TRAIL_R, TRAIL_R, CRA, RASL_N};
  for (size_t k = 0; k < pictures.size(); ++k) {
    SCOPED_TRACE("picture " + std::to_string(k));
    const VideoPicture& p = pictures[k];
    EXPECT_EQ(p.decode_index, k);
    EXPECT_EQ(p.first_nal, extents[k].first);
    EXPECT_EQ(p.nal_count, extents[k].second);
    EXPECT_EQ(p.poc, pocs[k]);
    EXPECT_EQ(p.cvs, cvss[k]);
    EXPECT_EQ(p.output_index, output[k]);
    EXPECT_EQ(p.slice_type, types[k]);
    EXPECT_EQ(p.nal_unit_type, nal_types[k]);
  }
  // The RASL picture of a CRA that starts a CVS is not output (8.1.3); the others are.
  EXPECT_FALSE(pictures[4].pic_output_flag);
  for (size_t k = 0; k < 4; ++k) EXPECT_TRUE(pictures[k].pic_output_flag) << k;
  // Bits: picture 0 holds NAL units 0..6, each with its 4-byte length field.
  uint64_t bytes = 0;
  for (size_t i = 0; i < 7; ++i) bytes += 4 + v.nal_units[i].nal_unit_length;
  EXPECT_EQ(pictures[0].bits, 8 * bytes);
}

TEST(VideoPictures, NonVclUnitsAfterTheLastPictureStayInIt) {
  // Parameter sets after the last picture: no VCL NAL unit follows, so they stay in it.
  const VideoSubBitstream v =
      stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_N_LP, .slice_type = kI}), sps_nal(),
              pps_nal(), nal_unit(PREFIX_SEI, {0x05, 0x01, 0x80})});
  const auto pictures = pictures_of(v);
  ASSERT_EQ(pictures.size(), 1u);
  EXPECT_EQ(pictures[0].nal_count, 6u);
  expect_partition(v, pictures);
}

TEST(VideoPictures, PictureOrderCountWrapsAndFollowsPrevTid0Pic) {
  const VideoSubBitstream v = stream({
      sps_nal(), pps_nal(), slice_nal({.type = IDR_W_RADL, .slice_type = kI}),  // 0
      slice_nal({.poc_lsb = 6}),                                                // 6
      slice_nal({.poc_lsb = 12}),                                               // 12
      slice_nal({.poc_lsb = 2}),  // 12 -> 2 wraps: 16 + 2
      // Not prevTid0Pic: a sub-layer non-reference picture, then TemporalId 1.
      slice_nal({.type = TRAIL_N, .poc_lsb = 9}),                          // 16 + 9
      slice_nal({.type = TRAIL_R, .poc_lsb = 0, .temporal_id_plus1 = 2}),  // 16 + 0
      // prevTid0Pic is still the POC-18 picture: lsb 14 is 12 below 2 + 16, not 12 above 2.
      slice_nal({.poc_lsb = 14}),  // 14
      // A CRA that is neither first nor after an EOS: no new CVS, its POC MSB continues.
      slice_nal({.type = CRA, .slice_type = kI, .poc_lsb = 3}),  // 14 -> 3 wraps: 16 + 3
      slice_nal({.type = IDR_N_LP, .slice_type = kI}),           // new CVS, POC 0
      slice_nal({.poc_lsb = 15}),                                // 0 -> 15: 15 - 16 = -1
  });
  const auto pictures = pictures_of(v);
  ASSERT_EQ(pictures.size(), 10u);
  expect_partition(v, pictures);
  const std::vector<int64_t> pocs = {0, 6, 12, 18, 25, 16, 14, 19, 0, -1};
  const std::vector<uint32_t> cvss = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1};
  const std::vector<uint64_t> output = {0, 1, 2, 5, 7, 4, 3, 6, 9, 8};
  for (size_t k = 0; k < pictures.size(); ++k) {
    EXPECT_EQ(pictures[k].poc, pocs[k]) << k;
    EXPECT_EQ(pictures[k].cvs, cvss[k]) << k;
    EXPECT_EQ(pictures[k].output_index, output[k]) << k;
  }
  EXPECT_EQ(pictures[0].first_nal, 0u);  // the parameter sets before the first picture
  EXPECT_EQ(pictures[0].nal_count, 3u);
}

TEST(VideoPictures, HierarchicalBOutputOrderAndSliceHeaderOptions) {
  // SPS 3 and PPS 9, with 2 extra slice header bits and pic_output_flag present.
  auto slices = [](uint32_t pps_id) {
    std::vector<VideoNalUnit> units = {sps_nal(3), pps_nal(9, 3, 2, true)};
    const std::vector<std::tuple<uint8_t, char, uint32_t, bool>> pictures = {
        {IDR_W_RADL, kI, 0, true},
        {TRAIL_R, kP, 4, true},
        {TRAIL_R, kB, 2, true},
        {TRAIL_N, kB, 1, false},
        {TRAIL_N, kB, 3, true}};
    for (const auto& [type, slice_type, lsb, output] : pictures)
      units.push_back(slice_nal({.type = type,
                                 .slice_type = slice_type,
                                 .poc_lsb = lsb,
                                 .pps_id = pps_id,
                                 .extra_bits = 2,
                                 .output_flag_present = true,
                                 .pic_output_flag = output}));
    return stream(std::move(units));
  };
  const VideoSubBitstream v = slices(9);
  const auto pictures = pictures_of(v);
  ASSERT_EQ(pictures.size(), 5u);
  expect_partition(v, pictures);
  const std::vector<int64_t> pocs = {0, 4, 2, 1, 3};
  const std::vector<uint64_t> output = {0, 4, 2, 1, 3};
  const std::string types = "IPBBB";
  for (size_t k = 0; k < pictures.size(); ++k) {
    EXPECT_EQ(pictures[k].poc, pocs[k]) << k;
    EXPECT_EQ(pictures[k].output_index, output[k]) << k;
    EXPECT_EQ(pictures[k].slice_type, types[k]) << k;
    EXPECT_EQ(pictures[k].pic_output_flag, k != 3) << k;  // pic_output_flag 0
  }
  // The same slices referring to PPS 0, which was not sent.
  std::vector<VideoPicture> out;
  const Status st = video_pictures(slices(0), out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("video NAL unit 2"), std::string::npos) << st.describe();
  EXPECT_TRUE(out.empty());
}

TEST(VideoPictures, MissingParameterSetsFailWithTheNalUnit) {
  {
    const VideoSubBitstream v = stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_W_RADL}),
                                        nal_unit(AUD, {0x50}), slice_nal({.pps_id = 3})});
    std::vector<VideoPicture> out;
    const Status st = video_pictures(v, out);
    ASSERT_FALSE(st.ok());
    const std::string& m = st.error().message;
    EXPECT_NE(m.find("video NAL unit 4"), std::string::npos) << m;
    EXPECT_NE(m.find("TRAIL_R"), std::string::npos) << m;
    EXPECT_NE(m.find("slice_pic_parameter_set_id 3"), std::string::npos) << m;
    EXPECT_NE(m.find("PPS"), std::string::npos) << m;
    EXPECT_EQ(st.error().path.rfind("nal_units[4].slice_segment_header", 0), 0u) << st.error().path;
    // Within the sub-bitstream: the payload of NAL unit 4 starts after 4 length fields, 4 units
    // and its own length field and header.
    uint64_t payload = 0;
    for (size_t i = 0; i < 4; ++i) payload += 4 + v.nal_units[i].nal_unit_length;
    payload += 4 + 2;
    EXPECT_GE(st.error().bit, 8 * payload);
    EXPECT_LT(st.error().bit, 8 * payload + 16);
    EXPECT_TRUE(out.empty());
  }
  {  // A PPS whose SPS was never sent.
    const VideoSubBitstream v = stream({sps_nal(0), pps_nal(0, 1), slice_nal({.type = CRA})});
    std::vector<VideoPicture> out;
    const Status st = video_pictures(v, out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("video NAL unit 2"), std::string::npos) << st.describe();
    EXPECT_NE(st.error().message.find("SPS 1"), std::string::npos) << st.describe();
  }
  {  // No parameter sets at all.
    std::vector<VideoPicture> out;
    const Status st = video_pictures(stream({slice_nal({.type = IDR_N_LP})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("video NAL unit 0"), std::string::npos) << st.describe();
  }
}

// The parameter sets of one sub-bitstream are not those of another, though the sets seen before
// are kept to be taken again when re-sent unchanged: a sub-bitstream that lacks them fails, one
// that sends them again reads as the first did.
TEST(VideoPictures, ParameterSetsAreThoseOfTheSubBitstream) {
  const VideoSubBitstream full =
      stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_W_RADL}), slice_nal({.poc_lsb = 1})});
  const std::vector<VideoPicture> first = pictures_of(full);
  ASSERT_EQ(first.size(), 2u);
  {  // No SPS and no PPS: those of `full` are not this sub-bitstream's.
    std::vector<VideoPicture> out;
    const Status st = video_pictures(stream({slice_nal({.type = IDR_N_LP})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("has not been received"), std::string::npos) << st.describe();
  }
  {  // The same PPS again, but not its SPS.
    std::vector<VideoPicture> out;
    const Status st = video_pictures(stream({pps_nal(), slice_nal({.type = IDR_N_LP})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("SPS 0"), std::string::npos) << st.describe();
  }
  {  // The SPS again, not the PPS.
    std::vector<VideoPicture> out;
    const Status st = video_pictures(stream({sps_nal(), slice_nal({.type = IDR_N_LP})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("PPS"), std::string::npos) << st.describe();
  }
  // Both again: the pictures of the first time.
  const std::vector<VideoPicture> again = pictures_of(full);
  ASSERT_EQ(again.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(again[i].poc, first[i].poc);
    EXPECT_EQ(again[i].output_index, first[i].output_index);
    EXPECT_EQ(again[i].nal_count, first[i].nal_count);
    EXPECT_EQ(again[i].bits, first[i].bits);
  }
}

// A PPS may come before its SPS: it reads the same without it (the SPS only checks it), and
// taken again from the sets seen before it gives the pictures it gave when read.
TEST(VideoPictures, APpsBeforeItsSpsReadsAsAfterIt) {
  const VideoSubBitstream after =
      stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_W_RADL}), slice_nal({.poc_lsb = 1})});
  const VideoSubBitstream before =
      stream({pps_nal(), sps_nal(), slice_nal({.type = IDR_W_RADL}), slice_nal({.poc_lsb = 1})});
  const std::vector<VideoPicture> want = pictures_of(after);
  ASSERT_EQ(want.size(), 2u);
  for (int pass = 0; pass < 2; ++pass) {  // read, then taken again
    for (const VideoSubBitstream* v : {&before, &after}) {
      const std::vector<VideoPicture> got = pictures_of(*v);
      ASSERT_EQ(got.size(), want.size()) << "pass " << pass;
      for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(got[i].poc, want[i].poc) << "pass " << pass << ", picture " << i;
        EXPECT_EQ(got[i].output_index, want[i].output_index);
        EXPECT_EQ(got[i].nal_count, want[i].nal_count);
        EXPECT_EQ(got[i].bits, want[i].bits);
      }
    }
  }
}

TEST(VideoPictures, UnreadableInputFails) {
  std::vector<VideoPicture> out;
  {  // A slice segment header cut after slice_pic_parameter_set_id's leading zeros.
    const Status st =
        video_pictures(stream({sps_nal(), pps_nal(), nal_unit(IDR_W_RADL, {0x80})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("video NAL unit 2"), std::string::npos) << st.describe();
    EXPECT_NE(st.error().message.find("slice_pic_parameter_set_id"), std::string::npos)
        << st.describe();
  }
  {  // An empty slice segment payload.
    const Status st = video_pictures(stream({sps_nal(), pps_nal(), nal_unit(TRAIL_R, {})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("first_slice_segment_in_pic_flag"), std::string::npos)
        << st.describe();
  }
  {  // slice_type 3.
    BitWriter w;
    w.write(0b10, 2);  // first_slice_segment_in_pic_flag, no_output_of_prior_pics_flag
    w.write_ue(0);
    w.write_ue(3);
    w.write(0xff, 8);
    const Status st =
        video_pictures(stream({sps_nal(), pps_nal(), nal_unit(IDR_N_LP, w.take())}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("slice_type"), std::string::npos) << st.describe();
  }
  {  // A truncated SPS.
    VideoNalUnit sps = sps_nal();
    const std::vector<uint8_t> cut(sps.payload.view().begin(), sps.payload.view().begin() + 6);
    sps = nal_unit(SPS, cut);
    const Status st = video_pictures(stream({nal_unit(VPS, {1}), sps}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("video NAL unit 1 (SPS"), std::string::npos) << st.describe();
  }
  {  // The first slice segment is not the first of a picture.
    const Status st =
        video_pictures(stream({sps_nal(), pps_nal(), slice_nal({.first = false})}), out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("starts no picture"), std::string::npos) << st.describe();
  }
  {  // Not HEVC.
    VideoSubBitstream v = stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_N_LP})});
    v.codec = VideoCodec::vvc;
    const Status st = video_pictures(v, out);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("not supported"), std::string::npos) << st.describe();
    EXPECT_NE(st.error().message.find("VVC"), std::string::npos) << st.describe();
  }
}

TEST(VideoPictures, NoVclNoPicturesAndOtherLayersStartNone) {
  EXPECT_TRUE(pictures_of(stream({})).empty());
  EXPECT_TRUE(
      pictures_of(stream({sps_nal(), pps_nal(), nal_unit(PREFIX_SEI, {5, 1, 0x80})})).empty());
  // A NAL unit of layer 1 (not read: its payload is no slice header) and one too short for a
  // header belong to the picture they follow.
  VideoNalUnit short_unit = nal_unit(FD, {});
  short_unit.nal_unit_length = 1;
  short_unit.payload = Bytes(std::vector<uint8_t>{0x02});  // what the parser keeps of it
  const VideoSubBitstream v =
      stream({sps_nal(), pps_nal(), slice_nal({.type = IDR_W_RADL, .slice_type = kI}),
              nal_unit(TRAIL_R, {0x00}, 1, 1), nal_unit(SPS, {0x00}, 1, 1), short_unit,
              slice_nal({.poc_lsb = 1})});
  const auto pictures = pictures_of(v);
  ASSERT_EQ(pictures.size(), 2u);
  EXPECT_EQ(pictures[0].nal_count, 6u);
  expect_partition(v, pictures);
}

TEST(VideoPictures, ArbitraryNalUnitsNeverCrash) {
  std::mt19937 rng(7);
  const std::vector<uint8_t> types = {0, 1, 8, 9, 16, 19, 20, 21, 22, 32, 33, 34, 35, 36, 39, 40};
  size_t ok = 0;
  for (int round = 0; round < 3000; ++round) {
    std::vector<VideoNalUnit> units = {sps_nal(), pps_nal()};
    const size_t count = rng() % 12;
    for (size_t i = 0; i < count; ++i) {
      std::vector<uint8_t> payload(rng() % 12);
      for (uint8_t& b : payload) b = static_cast<uint8_t>(rng());
      if (rng() % 3 == 0 && !payload.empty()) payload[0] &= 0x83;  // likely PPS 0
      units.push_back(nal_unit(types[rng() % types.size()], std::move(payload),
                               static_cast<uint8_t>(rng() % 8)));
    }
    const VideoSubBitstream v = stream(std::move(units));
    std::vector<VideoPicture> out;
    if (video_pictures(v, out).ok()) {
      expect_partition(v, out);
      ++ok;
    } else {
      EXPECT_TRUE(out.empty());
    }
  }
  EXPECT_GT(ok, 100u);
}

// ---------------------------------------------------------------- the streams

using test::slurp;

const char* unit_name(uint8_t type) {
  switch (type) {
    case V3C_OVD:
      return "OVD";
    case V3C_GVD:
      return "GVD";
    case V3C_AVD:
      return "AVD";
    case V3C_PVD:
      return "PVD";
    default:
      return "?";
  }
}

// A video unit of a stream, its pictures and what it was read from.
struct Unit {
  uint64_t index = 0;
  V3cUnitHeader header;
  uint64_t size = 0;        // ssvu_v3c_unit_size: the 4-byte v3c_unit_header and the payload
  VideoSubBitstream video;  // views into the stream's bytes
  std::vector<VideoPicture> pictures;
  Status status;
};

struct Stream {
  fs::path path;
  std::vector<uint8_t> data;
  std::vector<Unit> units;
};

Stream read_stream(const fs::path& path) {
  Stream s;
  s.path = path;
  s.data = test::read_file(path);
  StreamParser parser(s.data, ParseOptions{Depth::nal});
  Status st = parser.read_header();
  EXPECT_TRUE(st.ok()) << path << ": " << st.describe();
  SampleStreamV3cUnit unit;
  while (st.ok() && parser.next(unit, st)) {
    if (!st.ok() || !is_video_unit(unit.unit.header.vuh_unit_type)) continue;
    EXPECT_TRUE(unit.payload_status.ok()) << path << ": " << unit.payload_status.describe();
    Unit u;
    u.index = parser.unit_index();
    u.header = unit.unit.header;
    u.size = unit.ssvu_v3c_unit_size;
    u.video = unit.unit.video;
    u.status = video_pictures(u.video, u.pictures);
    s.units.push_back(std::move(u));
  }
  EXPECT_TRUE(st.ok()) << path << ": " << st.describe();
  return s;
}

bool is_vpcc(const fs::path& p) { return p.extension() == ".vpcc"; }

// MANIFEST, V-PCC table: ("AI_2f", "OVD") -> pictures.
std::map<std::pair<std::string, std::string>, size_t> manifest_vpcc_pictures() {
  std::map<std::pair<std::string, std::string>, size_t> rows;
  const std::regex row(R"(^\| (\w+) \| (OVD|GVD|AVD) \| [^|]+ \| (\d+) \| [0-9a-f]{32} \|)");
  std::istringstream in(slurp(test::streams_dir() / "MANIFEST.md"));
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) rows[{m[1], m[2]}] = std::stoul(m[3]);
  }
  return rows;
}

// MANIFEST, V-DMC table: ("s1_ai_gvd", "GVD") -> the unit's size in bytes ("GVD(4094)").
std::map<std::pair<std::string, std::string>, uint64_t> manifest_vdmc_unit_sizes() {
  std::map<std::pair<std::string, std::string>, uint64_t> sizes;
  const std::regex row(R"(^\| (s\d+_\w+) \| \d+ \| \d+ \|.*\|([^|]*)\|\s*$)");
  const std::regex unit(R"((OVD|GVD|AVD|PVD)\((\d+)\))");
  std::istringstream in(slurp(test::streams_dir() / "MANIFEST.md"));
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const std::string name = m[1], units = m[2];
    for (std::sregex_iterator it(units.begin(), units.end(), unit), end; it != end; ++it)
      sizes[{name, (*it)[1]}] = std::stoull((*it)[2]);
  }
  return sizes;
}

using test::find_section;
using test::picture_log;
using LogSection = test::PictureLogSection;

TEST(VideoPicturesStreams, CountsAndBitsMatchTheManifestAndPictureLogs) {
  V3C_REQUIRE_STREAMS();
  const auto vpcc = manifest_vpcc_pictures();
  const auto vdmc_sizes = manifest_vdmc_unit_sizes();
  ASSERT_EQ(vpcc.size(), 6u) << "the MANIFEST's V-PCC video table";
  ASSERT_EQ(vdmc_sizes.size(), 21u) << "the MANIFEST's V-DMC table";
  size_t units = 0, vdmc_units = 0;
  uint64_t pictures = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    const Stream s = read_stream(path);
    std::vector<LogSection> log;
    if (!is_vpcc(path)) {
      log = picture_log(path.parent_path());
      EXPECT_EQ(s.units.size(), log.size()) << path.filename();
    }
    for (const Unit& u : s.units) {
      const std::string type = unit_name(u.header.vuh_unit_type);
      SCOPED_TRACE(path.filename().string() + " unit " + std::to_string(u.index) + " " + type);
      ASSERT_TRUE(u.status.ok()) << u.status.describe();
      expect_partition(u.video, u.pictures);
      uint64_t bits = 0;
      for (const VideoPicture& p : u.pictures) bits += p.bits;
      EXPECT_EQ(bits, 8 * (u.size - 4)) << "the bits of the pictures are the unit's payload";
      if (is_vpcc(path)) {
        const std::string key =
            std::regex_replace(path.stem().string(), std::regex("^bunny_vox9_"), "");
        const auto row = vpcc.find({key, type});
        ASSERT_NE(row, vpcc.end());
        EXPECT_EQ(u.pictures.size(), row->second);
      } else {
        const LogSection* section = find_section(log, u.header);
        ASSERT_NE(section, nullptr) << "no picture log section for this unit";
        EXPECT_EQ(u.pictures.size(), section->pictures.size());
        // The MANIFEST gives the unit sizes of s1-s13 (its first V-DMC table), not of s14-s20.
        const auto size = vdmc_sizes.find({path.stem().string(), type});
        if (size != vdmc_sizes.end()) {
          EXPECT_EQ(u.size, size->second) << "the MANIFEST's unit size";
          ++vdmc_units;
        }
      }
      // output_index is a permutation.
      std::vector<bool> seen(u.pictures.size());
      for (const VideoPicture& p : u.pictures) {
        ASSERT_LT(p.output_index, seen.size());
        EXPECT_FALSE(seen[p.output_index]);
        seen[p.output_index] = true;
        EXPECT_TRUE(p.pic_output_flag);
      }
      ++units;
      pictures += u.pictures.size();
    }
  }
  // 6 V-PCC; 21 V-DMC in s1-s13 (8 streams with GVD and AVD, s2, s4 and s5 AVD only, s8 PVD,
  // s13 GVD), checked against the MANIFEST's sizes; 14 in s14-s20 (GVD and AVD each).
  EXPECT_EQ(units, 27u + 14u);
  EXPECT_EQ(vdmc_units, 21u);
  RecordProperty("pictures", std::to_string(pictures));
}

// ---------------------------------------------------------------- against ffprobe

// One frame as ffprobe lists it, in output order.
struct ProbeFrame {
  uint64_t pkt_pos = 0;
  uint64_t pkt_size = 0;
  char pict_type = '?';
};

bool run(const std::string& command, std::string& output) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return false;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  return pclose(pipe) == 0;
}

bool have_ffprobe() {
  std::string out;
  return run("ffprobe -version 2>/dev/null", out) && out.find("ffprobe") != std::string::npos;
}

// The frames ffprobe decodes from an Annex-B HEVC file. FFmpeg 5.1's HEVC decoder leaves
// coded_picture_number 0, so the decoding order is taken from pkt_pos: the byte position in the
// file of the access unit (packet) the frame was decoded from, with pkt_size its size.
std::vector<ProbeFrame> probe(const std::vector<uint8_t>& annex_b, const std::string& name) {
  const fs::path file =
      fs::temp_directory_path() / ("v3c_video_pictures_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(annex_b.data()),
             static_cast<std::streamsize>(annex_b.size()));
  std::string out;
  const bool ok =
      run("ffprobe -v error -f hevc -show_frames "
          "-show_entries frame=pkt_pos,pkt_size,pict_type -of csv=nk=0 '" +
              file.string() + "'",
          out);
  fs::remove(file);
  EXPECT_TRUE(ok) << "ffprobe failed on " << name;
  std::vector<ProbeFrame> frames;
  const std::regex pos_re(R"(pkt_pos=(\d+))"), size_re(R"(pkt_size=(\d+))"),
      type_re(R"(pict_type=(\w))");
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("frame,", 0) != 0) continue;
    std::smatch m;
    ProbeFrame f;
    EXPECT_TRUE(std::regex_search(line, m, pos_re)) << line;
    if (!m.empty()) f.pkt_pos = std::stoull(m[1]);
    EXPECT_TRUE(std::regex_search(line, m, size_re)) << line;
    if (!m.empty()) f.pkt_size = std::stoull(m[1]);
    EXPECT_TRUE(std::regex_search(line, m, type_re)) << line;
    if (!m.empty()) f.pict_type = m.str(1)[0];
    frames.push_back(f);
  }
  return frames;
}

// The pictures of `video` against ffprobe's frames: the same count; frame k is the picture of
// output rank k: its access unit is where and as large as ffprobe's packet, its type the same.
void expect_matches_ffprobe(const VideoSubBitstream& video,
                            const std::vector<VideoPicture>& pictures, const std::string& name) {
  const std::vector<uint8_t> annex_b = to_annex_b(video);
  const std::vector<ProbeFrame> frames = probe(annex_b, name);
  // Where each NAL unit's 4-byte start code 00 00 00 01 is in the Annex-B form (start codes
  // take the place of the 4-byte lengths).
  std::vector<uint64_t> nal_pos(video.nal_units.size() + 1, 0);
  for (size_t i = 0; i < video.nal_units.size(); ++i)
    nal_pos[i + 1] = nal_pos[i] + 4 + video.nal_units[i].nal_unit_length;
  EXPECT_EQ(nal_pos.back(), annex_b.size());
  // FFmpeg 5.1's HEVC parser differs from H.265 in two places, both at packet starts:
  // - it cuts before the 3-byte start code prefix 00 00 01, so the zero_byte before it stays with
  //   the previous packet (B.2 puts it in the next byte_stream_nal_unit): an access unit starting
  //   at NAL unit i > 0 is at nal_pos[i] + 1 for it;
  // - it starts a packet at an EOS or EOB NAL unit, which 7.4.2.4.4 makes the last NAL unit of the
  //   access unit it ends: those go with the next packet.
  auto packet_start = [&](size_t first_nal) -> uint64_t {
    size_t i = first_nal;
    while (i > 0 && (video.nal_units[i - 1].header.nal_unit_type == EOS ||
                     video.nal_units[i - 1].header.nal_unit_type == EOB))
      --i;
    return i == 0 ? 0 : nal_pos[i] + 1;
  };
  std::map<uint64_t, const VideoPicture*> picture_at;  // packet position -> picture
  for (const VideoPicture& p : pictures) picture_at[packet_start(p.first_nal)] = &p;

  std::vector<const VideoPicture*> by_output(pictures.size());
  for (const VideoPicture& p : pictures) by_output.at(p.output_index) = &p;
  std::vector<uint64_t> ours, theirs;
  std::string our_types, their_types;
  for (const VideoPicture* p : by_output) {
    if (!p->pic_output_flag) continue;
    ours.push_back(p->decode_index);
    our_types += p->slice_type;
  }
  for (const ProbeFrame& f : frames) {
    const auto at = picture_at.find(f.pkt_pos);
    if (at == picture_at.end()) {
      ADD_FAILURE() << name << ": ffprobe's frame at byte " << f.pkt_pos
                    << " starts no picture of ours";
      theirs.push_back(~uint64_t{0});
    } else {
      const VideoPicture& p = *at->second;
      const size_t end_nal = p.first_nal + p.nal_count;
      const uint64_t end =
          end_nal == video.nal_units.size() ? annex_b.size() : packet_start(end_nal);
      EXPECT_EQ(f.pkt_size, end - f.pkt_pos) << name << ": the size of picture " << p.decode_index;
      theirs.push_back(p.decode_index);
    }
    their_types += f.pict_type;
  }
  EXPECT_EQ(ours.size(), frames.size()) << name << ": pictures output";
  EXPECT_EQ(ours, theirs) << name << ": decode indices in output order";
  EXPECT_EQ(our_types, their_types) << name << ": slice types in output order";
}

TEST(VideoPicturesStreams, OutputOrderAndTypesMatchFfprobe) {
  V3C_REQUIRE_STREAMS();
  if (!have_ffprobe()) GTEST_SKIP() << "ffprobe (Debian package ffmpeg) not found";
  size_t units = 0;
  bool reordered = false;  // some unit's output order differs from its decoding order
  for (const fs::path& path : test::all_v3c_streams()) {
    const Stream s = read_stream(path);
    for (const Unit& u : s.units) {
      const std::string name = path.stem().string() + "_unit" + std::to_string(u.index) + "_" +
                               unit_name(u.header.vuh_unit_type) + ".h265";
      SCOPED_TRACE(name);
      ASSERT_TRUE(u.status.ok()) << u.status.describe();
      expect_matches_ffprobe(u.video, u.pictures, name);
      for (const VideoPicture& p : u.pictures) reordered |= p.output_index != p.decode_index;
      ++units;
    }
  }
  EXPECT_EQ(units, 27u + 14u);  // as in CountsAndBitsMatchTheManifestAndPictureLogs
  EXPECT_TRUE(reordered) << "the random-access streams reorder pictures";
}

// `video` twice, an EOS between, with non-VCL NAL units FFmpeg's parser must place by the same
// rules: before each slice segment that starts a picture (first_slice_segment_in_pic_flag, the
// payload's first bit) but the first, an AUD, a prefix SEI and the parameter sets again; after
// each slice segment a suffix SEI and filler data.
VideoSubBitstream with_non_vcl_units(const VideoSubBitstream& video) {
  // user_data_unregistered (D.2.7): payloadType 5, payloadSize 17, a UUID and one byte.
  std::vector<uint8_t> sei = {5, 17};
  for (uint8_t k = 0; k < 17; ++k) sei.push_back(static_cast<uint8_t>(0x11 * (k % 15 + 1)));
  sei.push_back(0x80);
  std::vector<VideoNalUnit> parameter_sets;
  for (const VideoNalUnit& n : video.nal_units)
    if (n.header.nal_unit_type >= VPS && n.header.nal_unit_type <= PPS) parameter_sets.push_back(n);
  std::vector<VideoNalUnit> out;
  for (int copy = 0; copy < 2; ++copy) {
    if (copy == 1) out.push_back(nal_unit(EOS, {}));
    bool first_picture = true;
    for (const VideoNalUnit& n : video.nal_units) {
      const bool vcl = n.header.nal_unit_type < 32;
      if (vcl && !n.payload.empty() && (n.payload.data()[0] & 0x80) != 0) {
        if (!first_picture) {
          out.push_back(nal_unit(AUD, {0x50}));  // pic_type 2
          out.push_back(nal_unit(PREFIX_SEI, sei));
          out.insert(out.end(), parameter_sets.begin(), parameter_sets.end());
        }
        first_picture = false;
      }
      out.push_back(n);
      if (vcl) {
        out.push_back(nal_unit(SUFFIX_SEI, sei));
        out.push_back(nal_unit(FD, {0xff, 0xff, 0x80}));
      }
    }
  }
  return stream(std::move(out));
}

TEST(VideoPicturesStreams, NonVclUnitsBetweenPicturesAndTwoSequencesMatchFfprobe) {
  V3C_REQUIRE_STREAMS();
  if (!have_ffprobe()) GTEST_SKIP() << "ffprobe (Debian package ffmpeg) not found";
  size_t units = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    const Stream s = read_stream(path);
    for (const Unit& u : s.units) {
      const std::string name =
          path.stem().string() + "_unit" + std::to_string(u.index) + "_spliced.h265";
      SCOPED_TRACE(name);
      ASSERT_TRUE(u.status.ok()) << u.status.describe();
      const VideoSubBitstream spliced = with_non_vcl_units(u.video);
      const auto pictures = pictures_of(spliced);
      ASSERT_EQ(pictures.size(), 2 * u.pictures.size());
      expect_partition(spliced, pictures);
      const uint32_t cvs_count = u.pictures.back().cvs + 1;
      for (size_t k = 0; k < u.pictures.size(); ++k) {
        const VideoPicture& a = u.pictures[k];
        const VideoPicture& b = pictures[k + u.pictures.size()];
        EXPECT_EQ(b.poc, a.poc);
        EXPECT_EQ(b.cvs, a.cvs + cvs_count);
        EXPECT_EQ(b.output_index, a.output_index + u.pictures.size());
      }
      expect_matches_ffprobe(spliced, pictures, name);
      ++units;
    }
  }
  EXPECT_EQ(units, 27u + 14u);  // as in CountsAndBitsMatchTheManifestAndPictureLogs
}

// The NAL units of an Annex-B byte stream, each from its header on (trailing zero bytes
// dropped: they are trailing_zero_8bits or the zero_byte of the next start code).
std::vector<std::vector<uint8_t>> split_annex_b(const std::vector<uint8_t>& data) {
  std::vector<std::vector<uint8_t>> units;
  size_t i = 0, start = std::string::npos;
  auto close = [&](size_t end) {
    if (start == std::string::npos) return;
    while (end > start && data[end - 1] == 0) --end;
    units.emplace_back(data.begin() + static_cast<std::ptrdiff_t>(start),
                       data.begin() + static_cast<std::ptrdiff_t>(end));
  };
  while (i + 3 <= data.size()) {
    if (data[i] == 0 && data[i + 1] == 0 && data[i + 2] == 1) {
      close(i);
      i += 3;
      start = i;
    } else {
      ++i;
    }
  }
  close(data.size());
  return units;
}

TEST(VideoPicturesStreams, GirlshyMatchesFfprobeAndTheManifest) {
  V3C_REQUIRE_STREAMS();
  if (!have_ffprobe()) GTEST_SKIP() << "ffprobe (Debian package ffmpeg) not found";
  const std::string manifest = slurp(test::streams_dir() / "MANIFEST.md");
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(manifest, m, std::regex(R"(girlshy\.h265[^\n]*\n[^\n]*?(\d+) frames)")))
      << "the MANIFEST's hevc section";
  const size_t frames = std::stoul(m[1]);
  const std::vector<uint8_t> data = test::read_file(test::streams_dir() / "hevc" / "girlshy.h265");
  std::vector<VideoNalUnit> units;
  for (const auto& bytes : split_annex_b(data)) units.push_back(from_nal_bytes(bytes));
  const VideoSubBitstream video = stream(std::move(units));
  const auto pictures = pictures_of(video);
  EXPECT_EQ(pictures.size(), frames);
  expect_partition(video, pictures);
  expect_matches_ffprobe(video, pictures, "girlshy.h265");
  size_t b = 0;
  for (const VideoPicture& p : pictures) b += p.slice_type == 'B';
  EXPECT_GT(b, 0u) << "girlshy has B pictures";
}

}  // namespace
}  // namespace v3c
