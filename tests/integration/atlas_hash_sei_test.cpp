// Decoded atlas information hash SEI messages: the standard's CRC and checksum on their check
// values; streams given the messages by `v3c rewrite --hash-sei` carry the reference decoders'
// own hashes (the MD5s of their HLS, atlas and tile logs, which hash the same byte strings);
// `v3c check` and `v3c conform` verify every hash type, and name the frame whose hash differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/atlas/atlas_hash.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_check.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sei/sei.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::vector<uint8_t> bytes_of(std::string_view s) { return {s.begin(), s.end()}; }

// CRC-16/AUG-CCITT's published check values: the standard's CRC (0xFFFF, then the bytes and 16
// zero bits through polynomial 0x1021) is that CRC.
TEST(AtlasHash, CrcIsTheAugmentedCcittCrc) {
  EXPECT_EQ(decoder::atlas_hash_crc(bytes_of("123456789")), 0xE5CC);
  EXPECT_EQ(decoder::atlas_hash_crc({}), 0x1D0F);
  EXPECT_EQ(decoder::atlas_hash_crc(bytes_of("A")), 0x9479);
}

TEST(AtlasHash, ChecksumMasksEachByteWithItsPosition) {
  EXPECT_EQ(decoder::atlas_hash_checksum(std::vector<uint8_t>{1, 2, 3}), 1u + (2 ^ 1) + (3 ^ 2));
  // 257 zero bytes: the masks 0..255, then (256 & 0xFF) ^ (256 >> 8) = 1.
  EXPECT_EQ(decoder::atlas_hash_checksum(std::vector<uint8_t>(257, 0)), 255u * 256 / 2 + 1);
  EXPECT_EQ(decoder::atlas_hash_checksum(std::vector<uint8_t>{0xFF, 0xFF}), 0xFFu + 0xFE);
}

// The decoded atlas information hash messages of a stream, in decoding order.
std::vector<DecodedAtlasInformationHash> hash_messages(const fs::path& file) {
  const std::vector<uint8_t> data = test::read_file(file);
  StreamParser parser(data, ParseOptions{Depth::full});
  std::vector<DecodedAtlasInformationHash> out;
  Status st = parser.read_header();
  SampleStreamV3cUnit unit;
  while (st.ok() && parser.next(unit, st))
    for (const NalUnit& n : unit.unit.nal_stream.nal_units)
      if (const auto* s = std::get_if<SeiRbsp>(&n.structure))
        for (const SeiMessage& m : s->messages)
          if (const auto* h = std::get_if<DecodedAtlasInformationHash>(&m.payload.data)) {
            EXPECT_EQ(n.header.nal_unit_type, NAL_SUFFIX_NSEI);
            out.push_back(*h);
          }
  EXPECT_TRUE(st.ok()) << st.describe();
  return out;
}

// Every value of `key` in the log, sorted.
std::vector<std::string> logged(const fs::path& log, const std::string& key) {
  const std::string text = test::slurp(log);
  const std::regex re(key + " = ([0-9a-f]{32})");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  std::sort(out.begin(), out.end());
  return out;
}

// The value of `key` in the lines of frame `frame` of a log ("AtlasFrameIndex = N" starts them).
std::string logged_at(const fs::path& log, const std::string& key, unsigned frame) {
  const std::string text = test::slurp(log);
  const std::string start = "AtlasFrameIndex = " + std::to_string(frame) + "\n";
  const size_t at = text.find(start);
  if (at == std::string::npos) return "";
  const std::string rest = text.substr(at + start.size());
  std::smatch m;
  if (!std::regex_search(rest, m, std::regex(key + " = ([0-9a-f]{32})"))) return "";
  return m[1].str();
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

class HashSei : public test::CliTest {
 protected:
  static fs::path vdmc_dir(const std::string& name) { return test::streams_dir() / "vdmc" / name; }
  fs::path hashed(const fs::path& stream, const std::string& type) const {
    const fs::path out = dir_ / (stream.stem().string() + "_" + type + stream.extension().string());
    const test::RunResult r =
        run("rewrite " + stream.string() + " -o " + out.string() + " --hash-sei " + type);
    EXPECT_EQ(r.code, 0) << r.err;
    return out;
  }
};

// The MD5s our messages carry are, frame for frame, those of the V-DMC test model's HLS, atlas
// and tile logs: one message a frame, random access (s11) and two tiles (s6) included.
TEST_F(HashSei, VdmcMessagesCarryTheTestModelsMd5s) {
  V3C_REQUIRE_STREAMS();
  for (const std::string name : {"s1_ai_gvd", "s6_ai_3submesh_2tiles", "s11_ra_inter_gvd"}) {
    SCOPED_TRACE(name);
    const fs::path dir = vdmc_dir(name);
    const std::string logs = (dir / (name + "_GOF_0_conformance_dec_")).string();
    const auto messages = hash_messages(hashed(dir / (name + ".vdmc"), "md5"));
    std::vector<std::string> high_level, atlas, tiles;
    for (const DecodedAtlasInformationHash& h : messages) {
      EXPECT_EQ(h.daih_hash_type, 0);
      EXPECT_FALSE(h.daih_decoded_atlas_b2p_hash_present_flag);  // mesh patches have no map
      high_level.push_back(decoder::hex_digest(h.high_level.daih_high_level_md5));
      atlas.push_back(decoder::hex_digest(h.atlas.daih_atlas_md5));
      for (const DecodedAtlasTileHash& t : h.tiles)
        tiles.push_back(decoder::hex_digest(t.daih_atlas_tile_md5));
    }
    EXPECT_EQ(sorted(high_level), logged(logs + "hls_md5.txt", "HLSMD5"));
    EXPECT_EQ(sorted(atlas), logged(logs + "atlas_log.txt", "ATLASMD5"));
    EXPECT_EQ(sorted(tiles), logged(logs + "tile_log.txt", "TILEMD5"));
    EXPECT_EQ(messages.size(), logged(logs + "atlas_log.txt", "ATLASMD5").size());
  }
}

// V-PCC: TMC2 checks these messages over the byte strings its logs hash; ours carry its logs'
// HLS, patch and block-to-patch MD5s, of the frame and of its one tile, intra and random access.
TEST_F(HashSei, VpccMessagesCarryTmc2sMd5s) {
  V3C_REQUIRE_STREAMS();
  for (const std::string name : {"bunny_vox9_AI_2f", "bunny_vox9_RA_4f"}) {
    SCOPED_TRACE(name);
    const fs::path logs = test::streams_dir() / "vpcc" / (name + "_tmc2");
    const auto messages =
        hash_messages(hashed(test::streams_dir() / "vpcc" / (name + ".vpcc"), "md5"));
    std::vector<std::string> high_level, atlas, b2p, tiles, tiles_b2p;
    for (const DecodedAtlasInformationHash& h : messages) {
      high_level.push_back(decoder::hex_digest(h.high_level.daih_high_level_md5));
      atlas.push_back(decoder::hex_digest(h.atlas.daih_atlas_md5));
      b2p.push_back(decoder::hex_digest(h.atlas_b2p.daih_atlas_b2p_md5));
      ASSERT_EQ(h.tiles.size(), 1u);
      ASSERT_EQ(h.tiles_b2p.size(), 1u);
      tiles.push_back(decoder::hex_digest(h.tiles[0].daih_atlas_tile_md5));
      tiles_b2p.push_back(decoder::hex_digest(h.tiles_b2p[0].daih_atlas_tile_b2p_md5));
    }
    const std::string stem = (logs / (name + "_dec_")).string();
    EXPECT_EQ(sorted(high_level), logged(stem + "hls_md5.txt", "HLSMD5"));
    EXPECT_EQ(sorted(atlas), logged(stem + "atlas_log.txt", "Atlas MD5"));
    EXPECT_EQ(sorted(b2p), logged(stem + "atlas_log.txt", "Atlas B2P MD5"));
    EXPECT_EQ(sorted(tiles), logged(stem + "tile_log.txt", "Tile MD5"));
    EXPECT_EQ(sorted(tiles_b2p), logged(stem + "tile_log.txt", "Tile B2P MD5"));
  }
}

// Every hash type verifies; a stream hashed anew has its old messages replaced, not doubled.
TEST_F(HashSei, EveryHashTypeVerifiesAndReplacesTheOld) {
  V3C_REQUIRE_STREAMS();
  const fs::path s6 = vdmc_dir("s6_ai_3submesh_2tiles") / "s6_ai_3submesh_2tiles.vdmc";
  const fs::path bunny = test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f.vpcc";
  for (const std::string type : {"md5", "crc", "checksum"}) {
    SCOPED_TRACE(type);
    const test::RunResult mesh = run("check " + hashed(s6, type).string());
    EXPECT_EQ(mesh.code, 0) << mesh.out;
    EXPECT_NE(mesh.out.find("15 of 15 SEI hashes match"), std::string::npos) << mesh.out;
    // The V-PCC stream has its known error (an ASPS without trailing bits), and its hashes.
    const test::RunResult pcc = run("check " + hashed(bunny, type).string());
    EXPECT_EQ(pcc.code, 3) << pcc.out;
    EXPECT_NE(pcc.out.find("1 error, 0 warnings, 10 of 10 SEI hashes match"), std::string::npos)
        << pcc.out;
  }
  const fs::path once = hashed(s6, "crc");
  const fs::path again = dir_ / "again.vdmc";
  ASSERT_EQ(
      run("rewrite " + hashed(s6, "md5").string() + " -o " + again.string() + " --hash-sei crc")
          .code,
      0);
  EXPECT_EQ(test::read_file(again), test::read_file(once));
  EXPECT_EQ(hash_messages(again).size(),
            logged(vdmc_dir("s6_ai_3submesh_2tiles") /
                       "s6_ai_3submesh_2tiles_GOF_0_conformance_dec_atlas_log.txt",
                   "ATLASMD5")
                .size());

  const test::RunResult bad =
      run("rewrite " + s6.string() + " -o " + (dir_ / "x").string() + " --hash-sei sha1");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--hash-sei takes md5, crc or checksum, not 'sha1'"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

// One changed byte in the atlas hash of frame 2: `check` and `conform` name that frame and hash.
TEST_F(HashSei, ChangedHashFailsThatFrame) {
  V3C_REQUIRE_STREAMS();
  const fs::path good = hashed(vdmc_dir("s3_ld_inter_gvd") / "s3_ld_inter_gvd.vdmc", "md5");
  const fs::path bad = dir_ / "changed.vdmc";
  {
    InputFile input;
    ASSERT_TRUE(input.open(good.string()).ok());
    std::FILE* out = std::fopen(bad.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    unsigned seen = 0;
    const Status st = write_back(input, out, {}, [&](SampleStreamV3cUnit& unit) {
      for (NalUnit& n : unit.unit.nal_stream.nal_units)
        if (auto* s = std::get_if<SeiRbsp>(&n.structure))
          for (SeiMessage& m : s->messages)
            if (auto* h = std::get_if<DecodedAtlasInformationHash>(&m.payload.data))
              if (seen++ == 2) h->atlas.daih_atlas_md5[0] ^= 0x01;
      return Status{};
    });
    std::fclose(out);
    ASSERT_TRUE(st.ok()) << st.describe();
  }
  const auto messages = hash_messages(bad);
  ASSERT_GE(messages.size(), 3u);
  const std::string changed = decoder::hex_digest(messages[2].atlas.daih_atlas_md5);
  const std::string frame2 =
      logged_at(vdmc_dir("s3_ld_inter_gvd") / "s3_ld_inter_gvd_GOF_0_conformance_dec_atlas_log.txt",
                "ATLASMD5", 2);
  ASSERT_EQ(frame2.size(), 32u);
  ASSERT_NE(changed, frame2);

  const test::RunResult check = run("check " + bad.string());
  EXPECT_EQ(check.code, 3);
  EXPECT_NE(check.out.find("atlas 0 frame 2: the decoded atlas information hash SEI message's "
                           "atlas MD5 is " +
                           changed + ", the frame's is " + frame2 + " [atlas-hash-mismatch]"),
            std::string::npos)
      << check.out;
  const test::RunResult json = run("check --format json " + bad.string());
  const Json j = Json::parse(json.out);
  EXPECT_EQ(j["files"][0]["hash_sei"]["differ"], 1);
  EXPECT_EQ(j["files"][0]["hash_sei"]["messages"], messages.size());

  const fs::path suite = dir_ / "suite.json";
  std::ofstream(suite) << Json{{"suite", "hash-sei"},
                               {"streams", Json::array({{{"name", "good"}, {"path", good}},
                                                        {{"name", "changed"}, {"path", bad}}})}}
                              .dump();
  const test::RunResult conform = run("conform " + suite.string() + " --format json");
  EXPECT_EQ(conform.code, 4) << conform.err;
  const Json report = Json::parse(conform.out);
  std::map<std::string, Json> by_name;
  for (const Json& s : report["streams"]) by_name[s["name"]] = s;
  EXPECT_EQ(by_name["good"]["verdict"], "pass");
  EXPECT_EQ(by_name["changed"]["verdict"], "fail");
  size_t failed = 0, hashes = 0;
  for (const Json& c : by_name["changed"]["checks"]) {
    if (c["component"] != "hash_sei") continue;
    ++hashes;
    if (c["verdict"] != "fail") continue;
    ++failed;
    EXPECT_EQ(c["frame"], 2);
    EXPECT_EQ(c["key"], "atlas MD5");
    EXPECT_EQ(c["expected"], changed);
    EXPECT_EQ(c["actual"], frame2);
  }
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(hashes, 3 * messages.size());
}

}  // namespace
}  // namespace v3c
