// The descriptors of video_component_information.hpp and their instantiations.
#include "v3c/syntax/v3c/video_component_information.hpp"

namespace v3c {

template <class V, class O>
Status occupancy_information(V& v, O& o, unsigned j) {
  auto scope = v.scope(Name("occupancy_information", j), "ISO/IEC 23090-5 8.3.4.3");
  TRY(v.u(8, Name("oi_occupancy_codec_id", j), o.oi_occupancy_codec_id));
  TRY(v.u(8, Name("oi_lossy_occupancy_compression_threshold", j),
          o.oi_lossy_occupancy_compression_threshold));
  TRY(v.u(5, Name("oi_occupancy_2d_bit_depth_minus1", j), o.oi_occupancy_2d_bit_depth_minus1));
  TRY(v.u(1, Name("oi_occupancy_msb_align_flag", j), o.oi_occupancy_msb_align_flag));
  return {};
}

template <class V, class G>
Status geometry_information(V& v, G& g, unsigned j, bool auxiliary_video) {
  auto scope = v.scope(Name("geometry_information", j), "ISO/IEC 23090-5 8.3.4.4");
  TRY(v.u(8, Name("gi_geometry_codec_id", j), g.gi_geometry_codec_id));
  TRY(v.u(5, Name("gi_geometry_2d_bit_depth_minus1", j), g.gi_geometry_2d_bit_depth_minus1));
  TRY(v.u(1, Name("gi_geometry_msb_align_flag", j), g.gi_geometry_msb_align_flag));
  TRY(v.u(5, Name("gi_geometry_3d_coordinates_bit_depth_minus1", j),
          g.gi_geometry_3d_coordinates_bit_depth_minus1));
  if (auxiliary_video)
    TRY(v.u(8, Name("gi_auxiliary_geometry_codec_id", j), g.gi_auxiliary_geometry_codec_id));
  return {};
}

template <class V, class C>
Status partition_channels(V& v, const char* name, C& channels, unsigned j, unsigned i, int64_t d,
                          unsigned m) {
  TRY(v.resize(channels, m + 1u, 1, name));
  for (unsigned k = 0; k < m; ++k) {
    if (static_cast<int64_t>(m - k) == d) {
      TRY(v.infer(Name(name, j, i, k), channels[k], 0));
    } else {
      TRY(v.ue(Name(name, j, i, k), channels[k]));
    }
    d -= static_cast<int64_t>(channels[k]) + 1;
  }
  if (d < 0) {
    v.diagnose(Severity::error, "partition-channels",
               std::string(name) + ": the partitions use more channels than the attribute has");
    d = 0;
  }
  TRY(v.infer(Name(name, j, i, m), channels[m], d));
  return {};
}

template <class V, class A>
Status attribute_information(V& v, A& a, unsigned j, bool auxiliary_video,
                             unsigned map_count_minus1) {
  auto scope = v.scope(Name("attribute_information", j), "ISO/IEC 23090-5 8.3.4.5");
  TRY(v.u(7, Name("ai_attribute_count", j), a.ai_attribute_count));
  TRY(v.resize(a.attributes, a.ai_attribute_count, 25, "ai_attribute_count"));
  for (unsigned i = 0; i < a.ai_attribute_count; ++i) {
    auto& e = a.attributes[i];
    TRY(v.u(4, Name("ai_attribute_type_id", j, i), e.ai_attribute_type_id, names::attribute_type));
    TRY(v.u(8, Name("ai_attribute_codec_id", j, i), e.ai_attribute_codec_id));
    if (auxiliary_video)
      TRY(v.u(8, Name("ai_auxiliary_attribute_codec_id", j, i), e.ai_auxiliary_attribute_codec_id));
    if (map_count_minus1 > 0) {
      TRY(v.u(1, Name("ai_attribute_map_absolute_coding_persistence_flag", j, i),
              e.ai_attribute_map_absolute_coding_persistence_flag));
    } else {
      TRY(v.infer(Name("ai_attribute_map_absolute_coding_persistence_flag", j, i),
                  e.ai_attribute_map_absolute_coding_persistence_flag, 1));
    }
    TRY(v.u(6, Name("ai_attribute_dimension_minus1", j, i), e.ai_attribute_dimension_minus1));
    if (e.ai_attribute_dimension_minus1 > 0) {
      TRY(v.u(6, Name("ai_attribute_dimension_partitions_minus1", j, i),
              e.ai_attribute_dimension_partitions_minus1));
      TRY(partition_channels(
          v, "ai_attribute_partition_channels_minus1", e.ai_attribute_partition_channels_minus1, j,
          i, e.ai_attribute_dimension_minus1, e.ai_attribute_dimension_partitions_minus1));
    }
    TRY(v.u(5, Name("ai_attribute_2d_bit_depth_minus1", j, i), e.ai_attribute_2d_bit_depth_minus1));
    TRY(v.u(1, Name("ai_attribute_msb_align_flag", j, i), e.ai_attribute_msb_align_flag));
  }
  return {};
}

template Status attribute_information(Measurer&, AttributeInformation&, unsigned int, bool,
                                      unsigned int);
template Status attribute_information(Measurer&, const AttributeInformation&, unsigned int, bool,
                                      unsigned int);
template Status attribute_information(Reader&, AttributeInformation&, unsigned int, bool,
                                      unsigned int);
template Status attribute_information(Writer&, AttributeInformation&, unsigned int, bool,
                                      unsigned int);
template Status attribute_information(Writer&, const AttributeInformation&, unsigned int, bool,
                                      unsigned int);
template Status geometry_information(Measurer&, GeometryInformation&, unsigned int, bool);
template Status geometry_information(Measurer&, const GeometryInformation&, unsigned int, bool);
template Status geometry_information(Reader&, GeometryInformation&, unsigned int, bool);
template Status geometry_information(Writer&, GeometryInformation&, unsigned int, bool);
template Status geometry_information(Writer&, const GeometryInformation&, unsigned int, bool);
template Status occupancy_information(Measurer&, OccupancyInformation&, unsigned int);
template Status occupancy_information(Measurer&, const OccupancyInformation&, unsigned int);
template Status occupancy_information(Reader&, OccupancyInformation&, unsigned int);
template Status occupancy_information(Writer&, OccupancyInformation&, unsigned int);
template Status occupancy_information(Writer&, const OccupancyInformation&, unsigned int);
template Status partition_channels(Measurer&, const char*,
                                   const std::vector<unsigned int, std::allocator<unsigned int> >&,
                                   unsigned int, unsigned int, long, unsigned int);
template Status partition_channels(Measurer&, const char*,
                                   std::vector<unsigned int, std::allocator<unsigned int> >&,
                                   unsigned int, unsigned int, long, unsigned int);
template Status partition_channels(Reader&, const char*,
                                   std::vector<unsigned int, std::allocator<unsigned int> >&,
                                   unsigned int, unsigned int, long, unsigned int);
template Status partition_channels(Writer&, const char*,
                                   const std::vector<unsigned int, std::allocator<unsigned int> >&,
                                   unsigned int, unsigned int, long, unsigned int);
template Status partition_channels(Writer&, const char*,
                                   std::vector<unsigned int, std::allocator<unsigned int> >&,
                                   unsigned int, unsigned int, long, unsigned int);

}  // namespace v3c
