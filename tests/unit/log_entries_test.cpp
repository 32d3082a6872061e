// Conformance logs as checks: each value named by its frame, component and key, in the layouts of
// the reference decoders' logs (lines as s1's, s6's and s8's logs and TMC2's have them).
#include <gtest/gtest.h>

#include "v3c/conformance/log_entries.hpp"

namespace v3c::conformance {
namespace {

std::string where(const LogEntry& e) {
  return (e.frame ? std::to_string(*e.frame) : std::string("-")) + " " + e.component + " " + e.key +
         "=" + e.value;
}

std::vector<std::string> all(const std::vector<LogEntry>& entries) {
  std::vector<std::string> out;
  for (const LogEntry& e : entries) out.push_back(where(e));
  return out;
}

TEST(LogEntries, PictureLogSectionsMapsAndFrames) {
  const char* text =
      "**********VIDEO BITSTREAMS**********\n"
      "Geometry\n"
      "MapIdx = 0, AuxiliaryVideoFlag = 0\n"
      " IdxOutOrderCntVal = 0,  MD5checksumChan0 = a0,  MD5checksumChan1 = a1,  MD5checksumChan2 "
      "= a2 \n"
      " IdxOutOrderCntVal = 1,  MD5checksumChan0 = b0,  MD5checksumChan1 = b1,  MD5checksumChan2 "
      "= b2 \n"
      "Width =  256, Height = 128 \n"
      "Attribute\n"
      "MapIdx = 0, AuxiliaryVideoFlag = 0, AttrIdx = 0, AttrPartIdx = 0, AttrTypeID = 0\n"
      " IdxOutOrderCntVal = 0,  MD5checksumChan0 = c0,  MD5checksumChan1 = c1,  MD5checksumChan2 "
      "= c2 \n"
      "Width =  1024, Height = 1024 \n";
  const std::vector<std::string> expected = {
      "- picture.geometry.map0 AuxiliaryVideoFlag=0",
      "0 picture.geometry.map0 MD5checksumChan0=a0",
      "0 picture.geometry.map0 MD5checksumChan1=a1",
      "0 picture.geometry.map0 MD5checksumChan2=a2",
      "1 picture.geometry.map0 MD5checksumChan0=b0",
      "1 picture.geometry.map0 MD5checksumChan1=b1",
      "1 picture.geometry.map0 MD5checksumChan2=b2",
      "- picture.geometry.map0 Width=256",
      "- picture.geometry.map0 Height=128",
      "- picture.attribute.map0.attr0.part0 AuxiliaryVideoFlag=0",
      "- picture.attribute.map0.attr0.part0 AttrTypeID=0",
      "0 picture.attribute.map0.attr0.part0 MD5checksumChan0=c0",
      "0 picture.attribute.map0.attr0.part0 MD5checksumChan1=c1",
      "0 picture.attribute.map0.attr0.part0 MD5checksumChan2=c2",
      "- picture.attribute.map0.attr0.part0 Width=1024",
      "- picture.attribute.map0.attr0.part0 Height=1024"};
  EXPECT_EQ(all(log_entries("picture_log", 0, text)), expected);
}

TEST(LogEntries, SubmeshesTilesAndAtlases) {
  const char* basemesh =
      "**********BASEMESH BITSTREAM**********\n"
      "IdxOutOrderCntVal = 0, NumSubmeshes = 2,\n"
      "SubmeshID = 0, NumVertices = 115, NumAttributes = 1, MD5checkSumSubmesh = m0,\n"
      "SubmeshID = 1, NumVertices = 146, NumAttributes = 1, MD5checkSumSubmesh = m1,\n";
  const std::vector<std::string> expected = {"0 atlas1.basemesh NumSubmeshes=2",
                                             "0 atlas1.basemesh.submesh0 NumVertices=115",
                                             "0 atlas1.basemesh.submesh0 NumAttributes=1",
                                             "0 atlas1.basemesh.submesh0 MD5checkSumSubmesh=m0",
                                             "0 atlas1.basemesh.submesh1 NumVertices=146",
                                             "0 atlas1.basemesh.submesh1 NumAttributes=1",
                                             "0 atlas1.basemesh.submesh1 MD5checkSumSubmesh=m1"};
  EXPECT_EQ(all(log_entries("basemesh_log", 1, basemesh)), expected);

  // TMC2's tile log: a key with a space in it, the frame on a line of its own.
  const char* tile =
      "AtlasFrameIndex = 3\n"
      "TileID = 0, AtlasFrameOrderCntVal = 3, Tile MD5 = t0, Tile B2P MD5 = p0\n";
  const std::vector<std::string> tiles = {"3 tile.tile0 AtlasFrameOrderCntVal=3",
                                          "3 tile.tile0 TileMD5=t0", "3 tile.tile0 TileB2PMD5=p0"};
  EXPECT_EQ(all(log_entries("tile_log", 0, tile)), tiles);
}

TEST(LogEntries, WholeStreamValuesTextAndRepeatedKeys) {
  EXPECT_EQ(
      all(log_entries("bitstream_md5", 0, "**********VDMC BITSTREAM**********\nBITSTRMD5 = x\n")),
      std::vector<std::string>{"- bitstream_md5 BITSTRMD5=x"});
  EXPECT_EQ(all(log_entries("dscr_bitstr", 0, "*****\n (add description here)")),
            std::vector<std::string>{"- dscr_bitstr text=(adddescriptionhere)"});
  // A key twice under one frame and component is told apart by its count.
  EXPECT_EQ(all(log_entries("hls_md5", 0, "AtlasFrameIndex = 0, HLSMD5 = a\nHLSMD5 = b\n")),
            (std::vector<std::string>{"0 hls_md5 HLSMD5=a", "0 hls_md5 HLSMD5#2=b"}));
}

}  // namespace
}  // namespace v3c::conformance
