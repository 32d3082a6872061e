// The entropy layer of MPEG Edgebreaker (arithmetic decoder, contexts, binarisations, packets)
// on every MPEG Edgebreaker payload of the V-DMC streams, against a second decoder: the V-DMC test
// model v14.0's own Edgebreaker decoder (source/lib/ebDecoder, unmodified, run on each payload),
// whose decoded arrays (CLERS symbols, handles, position residuals and duplicate flags, texture
// coordinate residuals, orientations, seams and duplicate flags) were printed one list a line,
// "name v v v", and hashed. The MD5s below are of that text; ours is made the same way.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/parser/stream.hpp"

namespace v3c::decoder::edgebreaker {
namespace {

namespace fs = std::filesystem;

// By stream, the MD5 of each MPEG Edgebreaker payload's decoded arrays, in stream order.
const std::map<std::string, std::vector<std::string>> kModel = {
    {"s1_ai_gvd",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d", "07dc1eda955df7b9a487e32f5530e2bd"}},
    {"s2_ai_acd",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d", "07dc1eda955df7b9a487e32f5530e2bd"}},
    {"s3_ld_inter_gvd",
     {"a5f3832bd85208aec940eb34a5edbdee", "07dc1eda955df7b9a487e32f5530e2bd",
      "8a83764ac439d077ae522582fbcc330f"}},
    {"s4_ai_lossless", {"6c440388ac7ac5a033e6579aae4e029e", "40818b5e0b41a7da0740f3fa1accca31"}},
    {"s5_ld_inter_acd", {"a5f3832bd85208aec940eb34a5edbdee", "07dc1eda955df7b9a487e32f5530e2bd"}},
    {"s6_ai_3submesh_2tiles",
     {"6579146e3d59b3f2db65d9565a96f7dc", "51a84d9ce3445f6cebfbbcb11e02514c",
      "a3734da682d9fb7209d34e475d873589", "0a6892727f47b617888a966a3628737e",
      "87c454b346c85259c0709192f18c9369", "6bb70513e188d82c217190da098c9c43",
      "ed8e713f1ee4e7b8c5aa6e44a8aa8268", "9eb9c698052d533dff00df0d88a4e5c8",
      "5fc09371733a1804be69fe27eba71a44"}},
    {"s8_ai_packed_video",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d"}},
    {"s9_ai_lod_patches",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d"}},
    {"s10_ai_disp3d_444",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d"}},
    {"s11_ra_inter_gvd",
     {"a5f3832bd85208aec940eb34a5edbdee", "3b705fbbc6519e7bb93bacdb482528de",
      "c1413f1cd6487ba8621c74946da4a601"}},
    {"s12_ai_lodquant_adaptive",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d"}},
    {"s13_ai_geometry_only",
     {"21ed14abc3937c60eb3feb2c38bf56a3", "6f5a9131fe597d2de329936d0ea58f7f",
      "343af371142ca0bd21fd7c915cdc622d"}},
    {"s14_ai_zippering",
     {"67c373a253bf027ad44d626510bba351", "99004285bf619cdfae3981ccc0bda0b2",
      "0a0fa14e6a317377a187c8543b9e5084", "24e45e0e31b04d0d9c2e3c1f9a54ce5f"}},
    {"s15_ai_subdiv_method",
     {"3fcec2ba47f3f0bc96b202d621d5dfc4", "1217bf6f80bf7fab90ec0dcbcd9ce42e"}},
    {"s16_ai_lifting_options",
     {"3fcec2ba47f3f0bc96b202d621d5dfc4", "1217bf6f80bf7fab90ec0dcbcd9ce42e"}},
    {"s17_ai_projection_uv",
     {"ecb4252aaecc656b6d727f8202816d70", "0dbb1871c9bb8968aeeedcf14e64a2d9"}},
    {"s18_ai_eb_packets", {"4e85704339299e555eb6b62b078de473", "bf212042812e488048dbd011ff8967e9"}},
    {"s19_ld_skip", {"3fcec2ba47f3f0bc96b202d621d5dfc4"}},
    {"s20_ai_edge_subdiv",
     {"3fcec2ba47f3f0bc96b202d621d5dfc4", "1217bf6f80bf7fab90ec0dcbcd9ce42e"}},
};

template <class T>
void list(std::string& out, const char* name, const std::vector<T>& values) {
  out += name;
  for (const T& v : values) out += " " + std::to_string(static_cast<int64_t>(v));
  out += "\n";
}

std::string text_of(const MeshCoding& coding, const Symbols& s) {
  std::string out = "clers " + s.clers + "\n";
  list(out, "handles", s.handles);
  list(out, "fine", s.position_fine);
  list(out, "coarse", s.position_coarse);
  list(out, "dup", s.position_is_duplicate);
  for (size_t i = 0; i < s.attributes.size(); ++i) {
    const AttributeSymbols& a = s.attributes[i];
    if (coding.header.attributes[i].mesh_attribute_type != MEB_ATTR_TEXCOORD) {
      out += "other-attribute\n";
      continue;
    }
    list(out, "uvfine", a.fine);
    list(out, "uvcoarse", a.coarse);
    list(out, "orient", a.stretch_orientations);
    list(out, "seams", a.seams);
    list(out, "uvdup", a.is_duplicate);
  }
  return out;
}

TEST(EdgebreakerSymbols, EveryPayloadDecodesAsTheModelDecodesIt) {
  V3C_REQUIRE_STREAMS();
  for (const auto& [name, expected] : kModel) {
    SCOPED_TRACE(name);
    std::unique_ptr<Stream> stream;
    const fs::path path = test::streams_dir() / "vdmc" / name / (name + ".vdmc");
    ASSERT_TRUE(Stream::open(path.string(), ParseOptions{Depth::full}, stream).ok());
    size_t n = 0;
    Status st;
    for (UnitRef u; stream->next(u, st);) {
      if (u->unit.header.vuh_unit_type != V3C_BMD) continue;
      for (const NalUnit& nal : u->unit.nal_stream.nal_units) {
        const auto* layer = std::get_if<BaseMeshSubmeshLayer>(&nal.structure);
        if (!layer || layer->header.smh_type != I_BASEMESH) continue;
        const MeshCoding& coding = layer->intra.payload.meb;
        Symbols symbols;
        const Status d = decode_symbols(coding, uint64_t{1} << 20, symbols);
        ASSERT_TRUE(d.ok()) << d.describe();
        ASSERT_LT(n, expected.size());
        const std::string text = text_of(coding, symbols);
        EXPECT_EQ(md5_hex({reinterpret_cast<const uint8_t*>(text.data()), text.size()}),
                  expected[n])
            << "payload " << n << ":\n"
            << text.substr(0, 400);
        ++n;
      }
    }
    EXPECT_EQ(n, expected.size());
  }
}

}  // namespace
}  // namespace v3c::decoder::edgebreaker
