// The V-DMC mesh patch data units (ISO/IEC 23090-29; 8.3.7.3 to 8.3.7.6 of the V-DMC test model
// v14): intra (geometry and attribute tiles), skip, merge and inter mesh patches.
//
// Per-patch memory matters (a stream may hold millions of patches): the common parts are inline,
// the large and rarely present ones (parameter overrides, texture projection) are boxed, and the
// per-level lists are single vectors of small records.
//
// No element of a patch depends on earlier patches or on the reference frame: the inter and merge
// patches code their own subdivision iteration count, or take the AFPS one, and code their
// reference (imdu_patch_index, mmdu_ref_index) without prediction at parse level.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "v3c/syntax/atlas/mesh_texture_projection.hpp"
#include "v3c/syntax/atlas/tile_context.hpp"
#include "v3c/syntax/atlas/vdmc_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// A heap-held optional structure, copied deeply: the large and rarely present parts of a patch
// cost one pointer in the patches that lack them.
template <class T>
class Boxed {
 public:
  Boxed() = default;
  Boxed(const Boxed& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
  Boxed(Boxed&&) noexcept = default;
  Boxed& operator=(const Boxed& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
    return *this;
  }
  Boxed& operator=(Boxed&&) noexcept = default;
  ~Boxed() = default;

  T& emplace() {
    p_ = std::make_unique<T>();
    return *p_;
  }
  void reset() { p_.reset(); }
  T* get() { return p_.get(); }
  const T* get() const { return p_.get(); }
  explicit operator bool() const { return p_ != nullptr; }

 private:
  std::unique_ptr<T> p_;
};

// The structure in a box: made when reading, the one held when writing (nullptr when empty).
template <class V, class B>
auto* boxed_structure(B& b) {
  if constexpr (V::reading) {
    return &b.emplace();
  } else {
    return b.get();
  }
}

// ---------------------------------------------------------------------------------------------
// What the patches take from the tile header and the parameter sets.

// The AFPS subdivision iteration count and transform method a patch falls back on; without an
// afps_vdmc_extension, those of the ASPS extension.
inline unsigned afps_subdivision_iteration_count(const AtlasTileContext& ctx) {
  return ctx.afps.afps_vdmc_extension_present_flag ? ctx.afps.vdmc.afve_subdivision_iteration_count
                                                   : ctx.asps.vdmc.asve_subdivision_iteration_count;
}
inline unsigned afps_transform_method(const AtlasTileContext& ctx) {
  return ctx.afps.afps_vdmc_extension_present_flag ? ctx.afps.vdmc.afve_transform_method
                                                   : ctx.asps.vdmc.asve_transform_method;
}

// NumRefIdxActive of the tile (ISO/IEC 23090-5 8.4.6.11): the override of the tile header, else
// the AFPS default bounded by the entries of the reference list; 0 in tiles other than P tiles.
inline unsigned num_ref_idx_active(const AtlasTileContext& ctx) {
  const AtlasTileHeader& h = ctx.ath;
  if (h.ath_type != P_TILE && h.ath_type != P_TILE_ATTR) return 0;
  if (h.ath_num_ref_idx_active_override_flag) return h.ath_num_ref_idx_active_minus1 + 1u;
  const uint64_t by_default = uint64_t{ctx.afps.afps_num_ref_idx_default_active_minus1} + 1;
  return static_cast<unsigned>(
      std::min<uint64_t>(by_default, h.active_ref_list(ctx.asps).num_ref_entries));
}

// ---------------------------------------------------------------------------------------------
// Lists shared by the three coded patch kinds.

// One inverse quantization offset: level of detail i, displacement component j, zone k (0 the
// dead zone, 1 the positive and 2 the negative non-dead zone).
struct VdmcIqOffset {
  int32_t iq_offset_first_precision = 0;
  int32_t iq_offset_second_precision = 0;
  uint8_t iq_offset_sign = 0;
};

struct IqOffsetNames {
  const char* sign;
  const char* first_precision;
  const char* second_precision;
};
inline constexpr IqOffsetNames kMduIqOffsetNames{
    "mdu_iq_offset_sign", "mdu_iq_offset_first_precision", "mdu_iq_offset_second_precision"};
inline constexpr IqOffsetNames kImduIqOffsetNames{
    "imdu_iq_offset_sign", "imdu_iq_offset_first_precision", "imdu_iq_offset_second_precision"};
inline constexpr IqOffsetNames kMmduIqOffsetNames{
    "mmdu_iq_offset_sign", "mmdu_iq_offset_first_precision", "mmdu_iq_offset_second_precision"};

// The offsets of `lods` levels of `components` components, three zones each, in the order coded:
// offsets[(i * components + j) * 3 + k].
template <class V, class O>
Status iq_offset_values(V& v, O& offsets, const IqOffsetNames& nm, unsigned lods,
                        unsigned components) {
  TRY(v.resize(offsets, uint64_t{lods} * components * 3, 3, "inverse quantization offsets"));
  size_t x = 0;
  for (unsigned i = 0; i < lods; ++i) {
    for (unsigned j = 0; j < components; ++j) {
      for (unsigned k = 0; k < 3; ++k, ++x) {
        TRY(v.u(1, Name(nm.sign, i, j, k), offsets[x].iq_offset_sign));
        TRY(v.se(Name(nm.first_precision, i, j, k), offsets[x].iq_offset_first_precision));
        TRY(v.se(Name(nm.second_precision, i, j, k), offsets[x].iq_offset_second_precision));
      }
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// mesh_patch_data_unit (8.3.7.3): I_INTRA and P_INTRA patches, and the intra patches of
// attribute tiles.

struct MduLiftingOffset {
  int32_t mdu_lifting_offset_values_numerator = 0;
  uint32_t mdu_lifting_offset_values_denominator_minus1 = 0;
};

struct MduBlock {
  uint32_t mdu_block_count = 0;
  uint32_t mdu_last_pos_in_block = 0;
};

struct MeshPatchDataUnit {
  static constexpr const char* kStructure = "mesh_patch_data_unit";
  uint32_t mdu_submesh_id = 0;
  uint32_t mdu_displacement_id = 0;
  uint32_t mdu_geometry_2d_pos_x = 0;
  uint32_t mdu_geometry_2d_pos_y = 0;
  uint32_t mdu_geometry_2d_size_x_minus1 = 0;
  uint32_t mdu_geometry_2d_size_y_minus1 = 0;
  uint8_t mdu_lod_idx = 0;
  bool mdu_parameters_override_flag = false;
  bool mdu_subdivision_iteration_count_present_flag = false;
  uint8_t mdu_subdivision_iteration_count = 0;
  bool mdu_transform_method_present_flag = false;
  bool mdu_subdivision_method_present_flag = false;
  bool mdu_quantization_present_flag = false;
  bool mdu_transform_parameters_present_flag = false;
  bool mdu_lod_adaptive_subdivision_flag = false;
  bool mdu_edge_based_subdivision_flag = false;
  uint16_t mdu_subdivision_min_edge_length = 0;
  std::array<uint8_t, 7> mdu_subdivision_method{};  // [iteration], where coded or inferred
  bool mdu_inverse_quantization_offset_enable_flag = false;
  bool mdu_displacement_coordinate_system = false;
  uint8_t mdu_transform_method = 0;
  bool mdu_lifting_offset_present_flag = false;
  bool mdu_directional_lifting_present_flag = false;
  int32_t mdu_directional_lifting_mean_num = 0;
  uint32_t mdu_directional_lifting_mean_deno_minus1 = 0;
  uint32_t mdu_directional_lifting_std_num = 0;
  uint32_t mdu_directional_lifting_std_deno_minus1 = 0;
  uint32_t mdu_attributes_2d_pos_x = 0;  // attribute tiles
  uint32_t mdu_attributes_2d_pos_y = 0;
  uint32_t mdu_attributes_2d_size_x_minus1 = 0;
  uint32_t mdu_attributes_2d_size_y_minus1 = 0;
  std::vector<VdmcIqOffset> iq_offsets;            // iq_offset_values(), kMduIqOffsetNames
  std::vector<MduLiftingOffset> lifting_offsets;   // [i]
  std::vector<MduBlock> blocks;                    // [i]
  Boxed<VdmcQuantizationParameters> quantization;  // vdmc_quantization_parameters(2)
  Boxed<VdmcLiftingTransformParameters> lifting;   // vdmc_lifting_transform_parameters(2)
  Boxed<TextureProjectionInformation> texture_projection;
};

template <class V, class M>
Status mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx);

// ---------------------------------------------------------------------------------------------
// skip_mesh_patch_data_unit (8.3.7.4): P_SKIP and P_SKIP_ATTR patches, no syntax.

struct SkipMeshPatchDataUnit {
  static constexpr const char* kStructure = "skip_mesh_patch_data_unit";
};

template <class V, class S>
Status skip_mesh_patch_data_unit(V& v, S& /*s*/);

// ---------------------------------------------------------------------------------------------
// merge_mesh_patch_data_unit (8.3.7.5): P_MERGE patches.

// The lifting offsets of inter and merge patches, as deltas to the reference patch's.
struct LiftingOffsetDelta {
  int32_t lifting_offset_delta_values_numerator = 0;
  int32_t lifting_offset_delta_values_denominator = 0;
};

// The directional lifting statistics of inter and merge patches, as deltas.
struct DirectionalLiftingDelta {
  int32_t directional_lifting_delta_mean_num = 0;
  int32_t directional_lifting_delta_mean_deno = 0;
  int32_t directional_lifting_delta_std_num = 0;
  int32_t directional_lifting_delta_std_deno = 0;
};

struct DeltaNames {
  const char* lifting_offset_delta_values_numerator;
  const char* lifting_offset_delta_values_denominator;
  const char* directional_lifting_delta_mean_num;
  const char* directional_lifting_delta_mean_deno;
  const char* directional_lifting_delta_std_num;
  const char* directional_lifting_delta_std_deno;
};
inline constexpr DeltaNames kImduDeltaNames{
    "imdu_lifting_offset_delta_values_numerator", "imdu_lifting_offset_delta_values_denominator",
    "imdu_directional_lifting_delta_mean_num",    "imdu_directional_lifting_delta_mean_deno",
    "imdu_directional_lifting_delta_std_num",     "imdu_directional_lifting_delta_std_deno"};
inline constexpr DeltaNames kMmduDeltaNames{
    "mmdu_lifting_offset_delta_values_numerator", "mmdu_lifting_offset_delta_values_denominator",
    "mmdu_directional_lifting_delta_mean_num",    "mmdu_directional_lifting_delta_mean_deno",
    "mmdu_directional_lifting_delta_std_num",     "mmdu_directional_lifting_delta_std_deno"};

template <class V, class O>
Status lifting_offset_deltas(V& v, O& offsets, const DeltaNames& nm, unsigned count) {
  TRY(v.resize(offsets, count, 2, "subdivision iteration count"));
  for (unsigned i = 0; i < count; ++i) {
    TRY(v.se(Name(nm.lifting_offset_delta_values_numerator, i),
             offsets[i].lifting_offset_delta_values_numerator));
    TRY(v.se(Name(nm.lifting_offset_delta_values_denominator, i),
             offsets[i].lifting_offset_delta_values_denominator));
  }
  return {};
}

struct MergeMeshPatchDataUnit {
  static constexpr const char* kStructure = "merge_mesh_patch_data_unit";
  uint32_t mmdu_ref_index = 0;
  bool mmdu_subdivision_iteration_count_present_flag = false;
  uint8_t mmdu_subdivision_iteration_count = 0;
  bool mmdu_inverse_quantization_offset_enable_flag = false;
  bool mmdu_lifting_offset_present_flag = false;
  bool mmdu_directional_lifting_present_flag = false;
  bool mmdu_texture_projection_present_flag = false;
  DirectionalLiftingDelta directional_lifting;      // mmdu_directional_lifting_delta_*
  std::vector<VdmcIqOffset> iq_offsets;             // iq_offset_values(), kMmduIqOffsetNames
  std::vector<LiftingOffsetDelta> lifting_offsets;  // [i], mmdu_lifting_offset_delta_values_*
  Boxed<TextureProjectionMergeInformation> texture_projection;
};

template <class V, class M>
Status merge_mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx);

// ---------------------------------------------------------------------------------------------
// inter_mesh_patch_data_unit (8.3.7.6): P_INTER patches.

struct ImduBlock {
  int32_t imdu_delta_block_count = 0;
  int32_t imdu_delta_last_pos_in_block = 0;
};

struct InterMeshPatchDataUnit {
  static constexpr const char* kStructure = "inter_mesh_patch_data_unit";
  uint32_t imdu_ref_index = 0;
  int32_t imdu_patch_index = 0;
  int32_t imdu_2d_delta_pos_x = 0;
  int32_t imdu_2d_delta_pos_y = 0;
  int32_t imdu_2d_delta_size_x = 0;
  int32_t imdu_2d_delta_size_y = 0;
  uint8_t imdu_lod_idx = 0;
  bool imdu_subdivision_iteration_count_present_flag = false;
  uint8_t imdu_subdivision_iteration_count = 0;
  bool imdu_inverse_quantization_offset_enable_flag = false;
  bool imdu_transform_parameters_present_flag = false;
  bool imdu_transform_method_present_flag = false;
  uint8_t imdu_transform_method = 0;
  bool imdu_lifting_offset_present_flag = false;
  bool imdu_directional_lifting_present_flag = false;
  bool imdu_texture_projection_present_flag = false;
  DirectionalLiftingDelta directional_lifting;      // imdu_directional_lifting_delta_*
  std::vector<VdmcIqOffset> iq_offsets;             // iq_offset_values(), kImduIqOffsetNames
  std::vector<LiftingOffsetDelta> lifting_offsets;  // [i], imdu_lifting_offset_delta_values_*
  std::vector<ImduBlock> blocks;                    // [i]
  Boxed<VdmcLiftingTransformParameters> lifting;    // vdmc_lifting_transform_parameters(2)
  Boxed<TextureProjectionInterInformation> texture_projection;
};

template <class V, class M>
Status inter_mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx);

}  // namespace v3c
