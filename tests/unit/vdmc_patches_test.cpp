// Hand-built V-DMC mesh patches of every kind, with edge values, through Writer, Reader and Writer
// again in atlas_tile_data_unit (same bytes, same bit count, all read); and the failures: a
// truncated patch names the element it ends in, a patch of the wrong kind for its mode, a reserved
// mode, an inferred value the structure contradicts, a missing boxed structure.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "v3c/syntax/atlas/atlas_tile_layer.hpp"
#include "v3c/syntax/atlas/vdmc_patches.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {
namespace {

constexpr int32_t kSeMax = std::numeric_limits<int32_t>::max();  // the largest |se(v)| written
constexpr int32_t kSeMin = -kSeMax;
constexpr uint32_t kUeMax = 0xFFFFFFFEu;  // the largest ue(v) written

// The parameter sets of the rich context: every patch feature enabled.
AtlasSequenceParameterSet rich_asps() {
  AtlasSequenceParameterSet a;
  a.asps_extended_projection_enabled_flag = true;  // si_projection_id is u(5)
  a.asps_log2_patch_packing_block_size = 7;        // mdu_last_pos_in_block is u(14)
  a.asps_extension_present_flag = true;
  a.asps_vdmc_extension_present_flag = true;
  auto& e = a.vdmc;
  e.asve_subdivision_iteration_count = 3;
  e.asve_edge_based_subdivision_flag = true;
  e.asve_quantization_parameters_present_flag = true;
  e.asve_inverse_quantization_offset_present_flag = true;
  e.asve_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  e.asve_lifting_offset_present_flag = true;
  e.asve_directional_lifting_present_flag = true;
  e.asve_attribute_information_present_flag = true;
  e.asve_attribute_frame_size_count = 1;
  e.asve_attribute_frame_width = {1024};
  e.asve_attribute_frame_height = {1024};
  e.asve_attribute_subtexture_enabled_flag = {1};
  e.asve_projection_texcoord_enable_flag = true;
  e.asve_projection_texcoord_bbox_bias_enable_flag = true;
  e.asve_projection_raw_texcoord_present_flag = true;
  e.asve_projection_raw_texcoord_bit_depth_minus1 = 15;
  return a;
}

AtlasFrameParameterSet rich_afps() {
  AtlasFrameParameterSet f;
  f.afps_extension_present_flag = true;
  f.afps_vdmc_extension_present_flag = true;
  f.afps_num_ref_idx_default_active_minus1 = 0;
  auto& e = f.vdmc;
  e.afve_subdivision_iteration_count = 3;
  e.afve_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  e.afmi_num_submeshes_in_atlas_frame_minus1 = 1;
  e.afmi_submesh_id = {5, 9};
  e.afve_projection_texcoord_present_flag = {0, 1};  // submesh 9 has projected texcoords
  e.afve_projection_texcoord_width = {0, 256};
  e.afve_projection_texcoord_height = {0, 256};
  e.afve_projection_texcoord_gutter = {0, 4};
  return f;
}

AtlasTileHeader tile_header(uint32_t type, uint32_t num_ref_idx_active) {
  AtlasTileHeader h;
  h.ath_type = type;
  if (num_ref_idx_active > 0) {
    h.ath_num_ref_idx_active_override_flag = true;
    h.ath_num_ref_idx_active_minus1 = num_ref_idx_active - 1;
  }
  return h;
}

std::vector<VdmcIqOffset> iq_offsets(unsigned lods, unsigned components) {
  std::vector<VdmcIqOffset> out;
  for (unsigned n = 0; n < lods * components * 3; ++n) {
    VdmcIqOffset o;
    o.iq_offset_sign = static_cast<uint8_t>(n & 1);
    o.iq_offset_first_precision = n % 5 == 0 ? kSeMin : static_cast<int32_t>(n) - 7;
    o.iq_offset_second_precision = n % 7 == 0 ? kSeMax : -static_cast<int32_t>(n);
    out.push_back(o);
  }
  return out;
}

VdmcLiftingTransformParameters lifting(unsigned count) {
  VdmcLiftingTransformParameters l;
  l.vltp_adaptive_update_weight_flag = true;
  l.vltp_valence_update_weight_flag = true;
  for (unsigned i = 0; i < count; ++i) {
    l.vltp_lifting_update_weight_numerator.push_back(i == 0 ? kUeMax : i);
    l.vltp_lifting_update_weight_denominator_minus1.push_back(i * 3);
  }
  l.vltp_adaptive_prediction_weight_flag = true;
  l.vltp_lifting_prediction_weight_numerator.assign(count, 1);
  l.vltp_lifting_prediction_weight_denominator_minus1.assign(count, kUeMax);
  l.vltp_directional_lifting_scale1 = 7;
  l.vltp_directional_lifting_delta_scale2 = 0;
  l.vltp_directional_lifting_delta_scale3 = kUeMax;
  l.vltp_directional_lifting_scale_denominator_minus1 = 99;
  return l;
}

SubpatchInformation subpatch(uint8_t projection) {
  SubpatchInformation s;
  s.si_projection_id = projection;
  s.si_orientation_id = 7;
  s.si_2d_pos_x = kUeMax;
  s.si_2d_pos_y = 0;
  s.si_2d_pos_bias_x = 1;
  s.si_2d_pos_bias_y = 2;
  s.si_2d_size_x_minus1 = kSeMin;
  s.si_2d_size_y_minus1 = kSeMax;
  s.si_scale_present_flag = true;
  s.si_subpatch_scale = 3;
  return s;
}

SubpatchRawInformation raw_subpatch() {
  SubpatchRawInformation r;
  r.sri_num_raw_uv_minus1 = 2;
  r.sri_u_coord = {0, 65535, 17};
  r.sri_v_coord = {65535, 0, 18};
  return r;
}

// An intra patch with every override: 7 iterations, every optional structure.
MeshPatchDataUnit full_intra() {
  MeshPatchDataUnit m;
  m.mdu_submesh_id = 9;
  m.mdu_geometry_2d_pos_x = kUeMax;
  m.mdu_geometry_2d_pos_y = 0;
  m.mdu_geometry_2d_size_x_minus1 = 1;
  m.mdu_geometry_2d_size_y_minus1 = kUeMax;
  m.mdu_parameters_override_flag = true;
  m.mdu_subdivision_iteration_count_present_flag = true;
  m.mdu_subdivision_iteration_count = 7;
  m.mdu_transform_method_present_flag = true;
  m.mdu_subdivision_method_present_flag = true;    // inferred: the count is present
  m.mdu_quantization_present_flag = true;          // inferred: the count is present
  m.mdu_transform_parameters_present_flag = true;  // inferred: the method is present
  m.mdu_lod_adaptive_subdivision_flag = true;
  m.mdu_subdivision_method = {0, 1, 2, 3, 4, 5, 7};
  m.mdu_edge_based_subdivision_flag = true;
  m.mdu_subdivision_min_edge_length = 65535;
  auto& q = m.quantization.emplace();
  q.vqp_lod_quantization_flag = true;
  q.vqp_lod_delta_quantization_parameter_value.assign(8, {kUeMax, 0, 3});
  q.vqp_lod_delta_quantization_parameter_sign.assign(8, {1, 0, 0});
  q.vqp_bit_depth_offset = kSeMin;
  m.mdu_inverse_quantization_offset_enable_flag = true;
  m.iq_offsets = iq_offsets(8, 3);
  m.mdu_displacement_coordinate_system = true;
  m.mdu_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  m.mdu_lifting_offset_present_flag = true;
  for (unsigned i = 0; i < 7; ++i)
    m.lifting_offsets.push_back({i == 0 ? kSeMin : static_cast<int32_t>(i), i == 6 ? kUeMax : i});
  m.mdu_directional_lifting_present_flag = true;
  m.mdu_directional_lifting_mean_num = kSeMin;
  m.mdu_directional_lifting_mean_deno_minus1 = kUeMax;
  m.mdu_directional_lifting_std_num = 0;
  m.mdu_directional_lifting_std_deno_minus1 = 1;
  m.lifting.emplace() = lifting(7);
  for (uint32_t i = 0; i < 8; ++i) m.blocks.push_back({i == 0 ? kUeMax : i, i == 7 ? 16383u : i});
  auto& t = m.texture_projection.emplace();
  t.tpi_face_id_present_flag = true;
  t.tpi_frame_upscale_minus1 = (uint64_t{1} << 40) - 1;
  t.tpi_frame_downscale = 63;
  t.tpi_subpatch_count_minus1 = 1;
  t.tpi_subpatch_raw_enable_flag = true;
  t.tpi_face_id2subpatch_idx = {kUeMax, 0};
  t.tpi_subpatch_raw_present_flag = {1, 0};
  t.subpatch = {SubpatchInformation{}, subpatch(31)};
  t.subpatch_raw = {raw_subpatch(), SubpatchRawInformation{}};
  return m;
}

// An intra patch without override: everything from the AFPS (3 iterations, lifting).
MeshPatchDataUnit plain_intra() {
  MeshPatchDataUnit m;
  m.mdu_submesh_id = 5;
  m.mdu_geometry_2d_size_x_minus1 = 3;
  m.mdu_subdivision_iteration_count = 3;
  m.mdu_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  for (uint32_t i = 0; i < 4; ++i) m.blocks.push_back({1, 215 * i});
  return m;
}

InterMeshPatchDataUnit full_inter() {
  InterMeshPatchDataUnit m;
  m.imdu_ref_index = 2;
  m.imdu_patch_index = kSeMin;
  m.imdu_2d_delta_pos_x = kSeMax;
  m.imdu_2d_delta_pos_y = -1;
  m.imdu_2d_delta_size_x = 0;
  m.imdu_2d_delta_size_y = 1;
  m.imdu_subdivision_iteration_count_present_flag = true;
  m.imdu_subdivision_iteration_count = 7;
  m.imdu_inverse_quantization_offset_enable_flag = true;
  m.iq_offsets = iq_offsets(8, 3);
  m.imdu_transform_parameters_present_flag = true;
  m.imdu_transform_method_present_flag = true;
  m.imdu_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  m.imdu_lifting_offset_present_flag = true;
  for (int32_t i = 0; i < 7; ++i) m.lifting_offsets.push_back({i - 3, i == 0 ? kSeMax : -i});
  m.imdu_directional_lifting_present_flag = true;
  m.directional_lifting = {kSeMin, kSeMax, 0, -5};
  m.lifting.emplace() = lifting(7);
  m.imdu_texture_projection_present_flag = true;
  auto& t = m.texture_projection.emplace();
  t.tpii_frame_upscale_minus1 = 12345678901;
  t.tpii_frame_downscale = 1;
  t.tpii_subpatch_count_minus1 = 2;
  t.tpii_subpatch_inter_enable_flag = true;
  t.tpii_subpatch_raw_enable_flag = true;
  t.tpii_face_id2subpatch_idx = {0, 1, 2};  // inferred: no face ids
  t.tpii_update_flag = {1, 0, 0};
  t.tpii_subpatch_raw_present_flag = {1, 1, 0};  // the update wins over raw for subpatch 0
  t.subpatch_inter = {SubpatchInterInformation{kSeMin, kSeMax, -1, 1, 0, -2, 2}, {}, {}};
  t.subpatch_raw = {{}, raw_subpatch(), {}};
  t.subpatch = {{}, {}, subpatch(0)};
  for (int32_t i = 0; i < 8; ++i) m.blocks.push_back({i == 3 ? kSeMin : -i, i == 4 ? kSeMax : i});
  return m;
}

MergeMeshPatchDataUnit full_merge() {
  MergeMeshPatchDataUnit m;
  m.mmdu_ref_index = kUeMax;
  m.mmdu_subdivision_iteration_count_present_flag = true;
  m.mmdu_subdivision_iteration_count = 0;  // one level of offsets, no lifting offsets
  m.mmdu_inverse_quantization_offset_enable_flag = true;
  m.iq_offsets = iq_offsets(1, 3);
  m.mmdu_lifting_offset_present_flag = true;
  m.mmdu_directional_lifting_present_flag = true;
  m.directional_lifting = {1, -1, kSeMax, kSeMin};
  m.mmdu_texture_projection_present_flag = true;
  auto& t = m.texture_projection.emplace();
  t.tpmi_subpatch_merge_present_flag = true;
  t.tpmi_subpatch_count_minus1 = 1;
  t.subpatch_merge = {SubpatchMergeInformation{kUeMax, kSeMin, kSeMax, 0, 1, -1, 2},
                      SubpatchMergeInformation{0, 0, 0, 0, 0, 0, 0}};
  return m;
}

MeshPatchDataUnit attribute_intra(uint32_t submesh) {
  MeshPatchDataUnit m;
  m.mdu_submesh_id = submesh;
  m.mdu_attributes_2d_pos_x = kUeMax;
  m.mdu_attributes_2d_pos_y = 0;
  m.mdu_attributes_2d_size_x_minus1 = 1023;
  m.mdu_attributes_2d_size_y_minus1 = 1;
  return m;
}

AtlasTileDataUnit tile(std::vector<uint32_t> modes, std::vector<VdmcPatch> patches) {
  AtlasTileDataUnit d;
  d.atdu_patch_mode = std::move(modes);
  d.atdu_patch_mode.push_back(vdmc_patch_mode::END);
  d.vdmc = std::move(patches);
  return d;
}

struct Written {
  Status status;
  std::vector<uint8_t> bytes;
  uint64_t bits = 0;
};

Written write_tile(const AtlasTileDataUnit& d, const AtlasTileContext& ctx) {
  BitWriter bw;
  Writer w(&bw);
  Written out;
  out.status = atlas_tile_data_unit(w, d, ctx);
  out.bits = w.position();
  out.bytes = bw.take();
  return out;
}

// Writer, Reader, Writer: the same bits, all of them read; returns what was read.
AtlasTileDataUnit round_trip(const AtlasTileDataUnit& d, const AtlasTileContext& ctx) {
  const Written first = write_tile(d, ctx);
  EXPECT_TRUE(first.status.ok()) << first.status.describe();
  BitReader br(first.bytes);
  PositionMap map;
  Reader r(br, map);
  AtlasTileDataUnit back;
  const Status st = atlas_tile_data_unit(r, back, ctx);
  EXPECT_TRUE(st.ok()) << st.describe();
  EXPECT_EQ(r.position(), first.bits);
  const Written second = write_tile(back, ctx);
  EXPECT_TRUE(second.status.ok()) << second.status.describe();
  EXPECT_EQ(second.bytes, first.bytes);
  EXPECT_EQ(second.bits, first.bits);
  EXPECT_EQ(back.atdu_patch_mode, d.atdu_patch_mode);
  return back;
}

struct Context {
  AtlasSequenceParameterSet asps = rich_asps();
  AtlasFrameParameterSet afps = rich_afps();
  AtlasTileHeader ath;
  AtlasTileContext ctx() const { return AtlasTileContext{asps, afps, ath, 1}; }
};

TEST(VdmcPatches, IntraTileRoundTrip) {
  Context c;
  c.ath = tile_header(I_TILE, 0);
  const auto back = round_trip(tile({0, 0}, {full_intra(), plain_intra()}), c.ctx());
  ASSERT_EQ(back.vdmc.size(), 2u);
  const auto* m = std::get_if<MeshPatchDataUnit>(&back.vdmc[0]);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->mdu_subdivision_method[6], 7);
  EXPECT_EQ(m->iq_offsets.size(), 8u * 3 * 3);
  EXPECT_EQ(m->iq_offsets[0].iq_offset_first_precision, kSeMin);
  EXPECT_EQ(m->blocks.back().mdu_last_pos_in_block, 16383u);
  ASSERT_TRUE(m->texture_projection);
  EXPECT_EQ(m->texture_projection.get()->subpatch_raw[0].sri_u_coord[1], 65535u);
  EXPECT_EQ(m->texture_projection.get()->subpatch[1].si_projection_id, 31);
  const auto* p = std::get_if<MeshPatchDataUnit>(&back.vdmc[1]);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->mdu_subdivision_iteration_count, 3);  // inferred from the AFPS
  EXPECT_FALSE(p->quantization);
  EXPECT_FALSE(p->texture_projection);  // submesh 5 has no projected texcoords
}

TEST(VdmcPatches, PTileRoundTripEveryKind) {
  Context c;
  c.ath = tile_header(P_TILE, 3);  // three active references: the reference indices are coded
  const auto back = round_trip(tile({3, 2, 1, 0, 2}, {full_intra(), full_inter(), full_merge(),
                                                      SkipMeshPatchDataUnit{}, full_inter()}),
                               c.ctx());
  ASSERT_EQ(back.vdmc.size(), 5u);
  EXPECT_TRUE(std::holds_alternative<MeshPatchDataUnit>(back.vdmc[0]));
  EXPECT_TRUE(std::holds_alternative<InterMeshPatchDataUnit>(back.vdmc[1]));
  EXPECT_TRUE(std::holds_alternative<MergeMeshPatchDataUnit>(back.vdmc[2]));
  EXPECT_TRUE(std::holds_alternative<SkipMeshPatchDataUnit>(back.vdmc[3]));
  const auto& inter = std::get<InterMeshPatchDataUnit>(back.vdmc[1]);
  EXPECT_EQ(inter.imdu_patch_index, kSeMin);
  ASSERT_TRUE(inter.texture_projection);
  EXPECT_EQ(inter.texture_projection.get()->subpatch_inter[0].sii_subpatch_idx_diff, kSeMin);
  EXPECT_EQ(inter.texture_projection.get()->tpii_frame_upscale_minus1, 12345678901u);
  const auto& merge = std::get<MergeMeshPatchDataUnit>(back.vdmc[2]);
  EXPECT_EQ(merge.mmdu_ref_index, kUeMax);
  EXPECT_TRUE(merge.lifting_offsets.empty());
  EXPECT_EQ(merge.texture_projection.get()->subpatch_merge[0].smi_subpatch_idx, kUeMax);
}

TEST(VdmcPatches, MinimalMergeAndSkipTakeNoBits) {
  // One active reference and no offsets or projection: a merge patch is empty, as a skip patch.
  Context c;
  c.asps.vdmc.asve_inverse_quantization_offset_present_flag = false;
  c.asps.vdmc.asve_lifting_offset_present_flag = false;
  c.asps.vdmc.asve_directional_lifting_present_flag = false;
  c.asps.vdmc.asve_projection_texcoord_enable_flag = false;
  c.ath = tile_header(P_TILE, 0);
  MergeMeshPatchDataUnit merge;
  merge.mmdu_subdivision_iteration_count = 3;  // inferred from the AFPS
  const auto d = tile({1, 0}, {merge, SkipMeshPatchDataUnit{}});
  const Written w = write_tile(d, c.ctx());
  ASSERT_TRUE(w.status.ok()) << w.status.describe();
  EXPECT_EQ(w.bits, 3u + 1 + 7);  // ue(1), ue(0), ue(14)
  round_trip(d, c.ctx());
}

TEST(VdmcPatches, LodPatchesAndDisplacementIds) {
  Context c;
  c.asps.vdmc.asve_lod_patches_enable_flag = true;
  c.asps.vdmc.asve_projection_texcoord_enable_flag = false;
  c.ath = tile_header(P_TILE, 0);
  // LoD 0 carries the parameters and one block count; the other LoDs only their placement.
  MeshPatchDataUnit lod0 = plain_intra();
  lod0.blocks.resize(1);
  MeshPatchDataUnit lod2;
  lod2.mdu_lod_idx = 2;
  lod2.mdu_geometry_2d_pos_x = 2;
  lod2.blocks = {{kUeMax, 16383}};
  InterMeshPatchDataUnit inter_lod1;
  inter_lod1.imdu_lod_idx = 1;
  inter_lod1.imdu_patch_index = -1;
  inter_lod1.blocks = {{kSeMax, kSeMin}};
  const auto back = round_trip(tile({3, 3, 2}, {lod0, lod2, inter_lod1}), c.ctx());
  EXPECT_EQ(std::get<MeshPatchDataUnit>(back.vdmc[1]).mdu_lod_idx, 2);

  // With displacement ids, patches have no placement and a block count per level.
  c.asps.vdmc.asve_displacement_id_present_flag = true;
  MeshPatchDataUnit displ = plain_intra();
  displ.mdu_displacement_id = kUeMax;
  displ.mdu_geometry_2d_size_x_minus1 = 0;
  InterMeshPatchDataUnit inter;
  inter.imdu_subdivision_iteration_count = 3;
  inter.imdu_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  inter.blocks.assign(4, {});
  round_trip(tile({3, 2}, {displ, inter}), c.ctx());
}

TEST(VdmcPatches, AttributeTiles) {
  Context c;
  c.ath = tile_header(I_TILE_ATTR, 0);
  round_trip(tile({0, 0}, {attribute_intra(5), attribute_intra(kUeMax)}), c.ctx());
  // P_TILE_ATTR follows the spec's enumeration: 0 P_SKIP_ATTR, 1 P_INTRA_ATTR.
  c.ath = tile_header(P_TILE_ATTR, 0);
  const auto back =
      round_trip(tile({1, 0}, {attribute_intra(9), SkipMeshPatchDataUnit{}}), c.ctx());
  EXPECT_TRUE(std::holds_alternative<MeshPatchDataUnit>(back.vdmc[0]));
  EXPECT_TRUE(std::holds_alternative<SkipMeshPatchDataUnit>(back.vdmc[1]));
  // Without sub-textures an attribute patch is its submesh id alone.
  c.asps.vdmc.asve_attribute_subtexture_enabled_flag = {0};
  MeshPatchDataUnit bare;
  bare.mdu_submesh_id = 1;
  const auto d = tile({1}, {bare});
  EXPECT_EQ(write_tile(d, c.ctx()).bits, 3u + 3 + 7);  // ue(1), ue(1), ue(14)
  round_trip(d, c.ctx());
}

// Records element events, to find where an element lies.
class ElementSink final : public Sink {
 public:
  void element(const Element& e) override { elements.push_back(e); }
  std::vector<Element> elements;
};

TEST(VdmcPatches, TruncatedPatchNamesTheElement) {
  Context c;
  c.ath = tile_header(I_TILE, 0);
  const auto d = tile({0}, {full_intra()});
  const Written w = write_tile(d, c.ctx());
  ASSERT_TRUE(w.status.ok());
  ElementSink sink;
  {
    Measurer m(&sink);
    ASSERT_TRUE(atlas_tile_data_unit(m, d, c.ctx()).ok());
  }
  // Cut inside `at`: the failure names `named` and says `why`. A list whose entries no longer fit
  // fails at its count, before anything is allocated.
  struct Cut {
    const char* at;
    const char* named;
    const char* why;
  };
  for (const Cut& k :
       {Cut{"mdu_subdivision_min_edge_length", "mdu_subdivision_min_edge_length", "unexpected end"},
        Cut{"mdu_directional_lifting_mean_deno_minus1", "mdu_directional_lifting_mean_deno_minus1",
            "unexpected end"},
        Cut{"mdu_last_pos_in_block", "mdu_last_pos_in_block", "unexpected end"},
        Cut{"tpi_frame_upscale_minus1", "tpi_frame_upscale_minus1", "unexpected end"},
        Cut{"sri_v_coord", "sri_num_raw_uv_minus1", "bits are left"}}) {
    const Element* target = nullptr;
    for (const auto& e : sink.elements)
      if (std::string(e.name.text) == k.at) target = &e;  // the last one
    ASSERT_NE(target, nullptr) << k.at;
    ASSERT_GT(target->len, 8u) << k.at;  // crosses a byte boundary
    // Keep the bytes up to the one holding the element's last bit, which is lost.
    const auto keep = static_cast<std::ptrdiff_t>((target->bit + target->len - 1) / 8);
    const std::vector<uint8_t> cut(w.bytes.begin(), w.bytes.begin() + keep);
    BitReader br(cut);
    PositionMap map;
    Reader r(br, map);
    AtlasTileDataUnit back;
    const Status st = atlas_tile_data_unit(r, back, c.ctx());
    ASSERT_FALSE(st.ok()) << k.at;
    EXPECT_NE(st.error().message.find(k.named), std::string::npos) << st.describe();
    EXPECT_NE(st.error().message.find(k.why), std::string::npos) << st.describe();
    EXPECT_NE(st.error().path.find("mesh_patch_data_unit"), std::string::npos) << st.describe();
  }
}

TEST(VdmcPatches, WrongKindForTheModeFailsWriting) {
  Context c;
  c.ath = tile_header(P_TILE, 3);
  const Written w = write_tile(tile({2}, {full_merge()}), c.ctx());
  ASSERT_FALSE(w.status.ok());
  const std::string& msg = w.status.error().message;
  EXPECT_NE(msg.find("P_INTER"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inter_mesh_patch_data_unit"), std::string::npos) << msg;
  EXPECT_NE(msg.find("merge_mesh_patch_data_unit"), std::string::npos) << msg;
  const Written empty = write_tile(tile({0}, {VdmcPatch{}}), c.ctx());
  ASSERT_FALSE(empty.status.ok());
  EXPECT_NE(empty.status.error().message.find("no patch data unit"), std::string::npos)
      << empty.status.error().message;
}

TEST(VdmcPatches, ReservedModesFail) {
  Context c;
  struct Case {
    uint32_t type;
    uint32_t mode;
    const char* tile;
  };
  for (const Case& k :
       {Case{I_TILE, 1, "I_TILE"}, Case{P_TILE, 4, "P_TILE"}, Case{I_TILE_ATTR, 3, "I_TILE_ATTR"},
        Case{P_TILE_ATTR, 2, "P_TILE_ATTR"}, Case{7, 0, "ath_type 7"}}) {
    c.ath = tile_header(k.type, 0);
    // Writing.
    const Written w = write_tile(tile({k.mode}, {MeshPatchDataUnit{}}), c.ctx());
    ASSERT_FALSE(w.status.ok()) << k.tile;
    const std::string& msg = w.status.error().message;
    EXPECT_NE(msg.find("atdu_patch_mode " + std::to_string(k.mode)), std::string::npos) << msg;
    EXPECT_NE(msg.find(k.tile), std::string::npos) << msg;
    // Reading: the mode, then nothing the patch could be read from.
    BitWriter bw;
    bw.write_ue(k.mode);
    bw.write(0, 7);
    const auto bytes = bw.take();
    BitReader br(bytes);
    PositionMap map;
    Reader r(br, map);
    AtlasTileDataUnit back;
    const Status st = atlas_tile_data_unit(r, back, c.ctx());
    ASSERT_FALSE(st.ok()) << k.tile;
    EXPECT_NE(st.error().message.find(k.tile), std::string::npos) << st.describe();
  }
}

TEST(VdmcPatches, WriterChecksInferredValuesAndBoxes) {
  Context c;
  c.ath = tile_header(I_TILE, 0);
  MeshPatchDataUnit m = plain_intra();
  m.mdu_subdivision_iteration_count = 2;  // not coded: shall equal the AFPS count, 3
  Written w = write_tile(tile({0}, {m}), c.ctx());
  ASSERT_FALSE(w.status.ok());
  EXPECT_NE(w.status.error().message.find("mdu_subdivision_iteration_count"), std::string::npos)
      << w.status.error().message;

  m = full_intra();
  m.quantization.reset();
  w = write_tile(tile({0}, {m}), c.ctx());
  ASSERT_FALSE(w.status.ok());
  EXPECT_NE(w.status.error().message.find("mdu_quantization_present_flag"), std::string::npos)
      << w.status.error().message;

  m = full_intra();
  m.iq_offsets.pop_back();
  w = write_tile(tile({0}, {m}), c.ctx());
  ASSERT_FALSE(w.status.ok());
  EXPECT_NE(w.status.error().message.find("inverse quantization offsets"), std::string::npos)
      << w.status.error().message;

  // A submesh id the AFPS does not list, where projected texcoords are enabled.
  m = plain_intra();
  m.mdu_submesh_id = 6;
  w = write_tile(tile({0}, {m}), c.ctx());
  ASSERT_FALSE(w.status.ok());
  EXPECT_NE(w.status.error().message.find("mdu_submesh_id 6"), std::string::npos)
      << w.status.error().message;
}

TEST(VdmcPatches, ReferenceIndicesFollowNumRefIdxActive) {
  Context c;
  // No override: the AFPS default (1) bounded by the reference list: one reference, not coded.
  c.ath = tile_header(P_TILE, 0);
  c.ath.ref_list.num_ref_entries = 4;
  EXPECT_EQ(num_ref_idx_active(c.ctx()), 1u);
  c.afps.afps_num_ref_idx_default_active_minus1 = 2;
  EXPECT_EQ(num_ref_idx_active(c.ctx()), 3u);
  c.ath.ref_list.num_ref_entries = 2;
  EXPECT_EQ(num_ref_idx_active(c.ctx()), 2u);
  c.ath = tile_header(P_TILE, 5);
  EXPECT_EQ(num_ref_idx_active(c.ctx()), 5u);
  c.ath = tile_header(I_TILE, 0);
  EXPECT_EQ(num_ref_idx_active(c.ctx()), 0u);
}

TEST(VdmcPatches, PatchesStayLean) {
  // A stream may hold millions of patches: the large optional parts are boxed.
  EXPECT_LE(sizeof(VdmcPatch), 200u);
  EXPECT_EQ(sizeof(Boxed<TextureProjectionInformation>), sizeof(void*));
  // Boxes copy deeply.
  MeshPatchDataUnit a = full_intra();
  MeshPatchDataUnit b = a;
  b.texture_projection.get()->tpi_frame_downscale = 1;
  EXPECT_EQ(a.texture_projection.get()->tpi_frame_downscale, 63);
}

}  // namespace
}  // namespace v3c
