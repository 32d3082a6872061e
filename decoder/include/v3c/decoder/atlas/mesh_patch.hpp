// A V-DMC mesh patch as the atlas decoding process leaves it (ISO/IEC 23090-29 atlas decoding;
// the test model v14's atlas decoder): every value the reconstruction takes from the patch, with
// what the patch inherits from its reference patch, its AFPS and its ASPS resolved.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace v3c::decoder {

// A rectangle in frame samples. The default is the model's (a 1 x 1 area at the origin), which
// its logs hash for patches it leaves undecoded.
struct PatchArea {
  uint32_t x = 0, y = 0, width = 1, height = 1;
};

// Inverse quantization of the displacements: QuantizationParameter[][] per level of detail and
// component, from the patch, the AFPS or the ASPS (qpIndex 2, 1, 0).
struct DisplacementQuantization {
  bool lod_quantization = false;     // vqp_lod_quantization_flag
  bool direct_quantization = false;  // vqp_direct_quantization_enabled_flag
  int32_t bit_depth_offset = 0;      // vqp_bit_depth_offset
  std::array<uint32_t, 3> log2_lod_inverse_scale{};
  std::vector<std::array<double, 3>> lod_qp;         // [lod][component]
  std::vector<std::array<double, 3>> inverse_scale;  // [lod][component]
};

struct LiftingParameters {
  bool skip_update = false;
  bool valence_update_weight = false;
  std::vector<double> update_weight;      // [iteration]
  std::vector<double> prediction_weight;  // [iteration]
  // Lifting offsets: numerator and denominator minus 1 per iteration, and their quotient.
  std::vector<int32_t> offset_numerator;
  std::vector<int32_t> offset_denominator_minus1;
  std::vector<double> offset;
  bool directional = false;
  double directional_scale[3] = {0, 0, 0};
  int32_t mean_numerator = 0, mean_denominator = 0;  // the patch's directional lifting
  int32_t std_numerator = 0, std_denominator = 0;    // statistics (denominators, not minus 1)
  double mean = 0, std_deviation = 0;                // their quotients
};

struct ProjectionSubpatch {
  int32_t face_id = -1;
  uint32_t projection_id = 0;  // the raw sub-patches take the raw projection id (6, or 18)
  uint32_t orientation_id = 0;
  uint64_t pos_x = 0, pos_y = 0;
  uint64_t bias_x = 0, bias_y = 0;
  uint64_t size_x_minus1 = 0, size_y_minus1 = 0;
  bool scale_present = false;
  uint32_t subpatch_scale = 0;
  uint32_t num_raw_uv_minus1 = 0;
  std::vector<float> u, v;  // raw texture coordinates in [0, 1]
};

struct TextureProjection {
  bool present = false;
  int64_t frame_upscale = 1;
  uint32_t frame_downscale = 0;
  double frame_scale = 1;
  std::vector<ProjectionSubpatch> subpatches;
};

struct MeshPatch {
  uint32_t submesh_id = 0;
  uint32_t displacement_id = 0;
  uint32_t lod_idx = 0;
  PatchArea geometry{0, 0, 0, 0};
  std::vector<PatchArea> attribute;  // per attribute frame size
  int32_t subdivision_iteration_count = 0;
  std::vector<int32_t> subdivision_method;  // [iteration]
  int32_t subdivision_min_edge_length = 0;
  bool displacement_coordinate_system = true;  // 1: local
  uint8_t transform_method = 0;
  bool inverse_quantization_skip = true;  // no quantization parameters anywhere
  DisplacementQuantization quantization;
  bool inverse_quantization_offset = false;
  // [lod][component][zone] as (sign, first precision, second precision), 8-bit as in the model.
  std::vector<std::array<std::array<std::array<int8_t, 3>, 3>, 3>> inverse_quantization_offsets;
  LiftingParameters lifting;
  std::vector<uint32_t> block_count;        // [lod]
  std::vector<uint32_t> last_pos_in_block;  // [lod]
  TextureProjection projection;
};

}  // namespace v3c::decoder
