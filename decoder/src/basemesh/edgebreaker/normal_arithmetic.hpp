// The fixed-point arithmetic of MPEG Edgebreaker's normal prediction (ISO/IEC 23090-29 Annex I,
// I.9.7: normals), as the test model v14.0 computes it, which is what its streams decode to:
// normal values are floats holding integers, the predictions' scaling and the octahedral mapping
// are 64-bit fixed point, and the model converts between the two where shown. Products and
// shifts wrap as the model's 64-bit ones do; nothing here is undefined for any input.
#pragma once

#include <array>
#include <cstdint>

namespace v3c::decoder::edgebreaker {

using Normal = std::array<float, 3>;
using Octahedral = std::array<float, 2>;

// Bit depths (of a normal's components and of its octahedral coordinates) decoded here: the model
// keeps normals in floats, whose integers are exact to 2^24, and decoded values within 20 bits.
inline constexpr int kMaxNormalBitDepth = 20;

// About 2^log2_scale / b (three Newton iterations from a linear first estimate).
int64_t approximate_reciprocal(int64_t b, int32_t& log2_scale);

// The sum of a vertex's normal estimates made a unit vector, at bit depth qn, offset to unsigned.
Normal scale_prediction(const Normal& sum, int qn);

// A normal at bit depth qn (offset to unsigned) to its octahedral coordinates at bit depth
// qp_octa, and back.
Octahedral to_octahedral(const Normal& n, int qn, int qp_octa);
Normal from_octahedral(const Octahedral& o, int qn, int qp_octa);

// The octahedral coordinates of the prediction plus the residual, wrapped into range (the model
// always wraps), back to 3-D.
Normal octahedral_reconstruction(const Normal& prediction, const int32_t* residual, int qn,
                                 int qp_octa);

}  // namespace v3c::decoder::edgebreaker
