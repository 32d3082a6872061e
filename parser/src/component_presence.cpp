#include "v3c/parser/component_presence.hpp"

#include <fmt/format.h>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c {

void ComponentPresence::saw(const V3cUnitHeader& h) {
  ++units_;
  const uint8_t t = h.vuh_unit_type;
  if (!has_parameter_set_id(t)) return;
  const uint8_t atlas = has_atlas_id(t) ? h.vuh_atlas_id : 0;
  const uint8_t attribute = t == V3C_AVD ? h.vuh_attribute_index : 0;
  const uint8_t map = t == V3C_AVD || t == V3C_GVD ? h.vuh_map_index : 0;
  // An auxiliary video unit does not stand for the main video of its component.
  if ((t == V3C_AVD || t == V3C_GVD) && h.vuh_auxiliary_video_flag) return;
  seen_.emplace(h.vuh_v3c_parameter_set_id, atlas, t, attribute, map);
}

std::vector<AnnouncedComponent> announced_components(const V3cParameterSet& vps) {
  std::vector<AnnouncedComponent> out;
  const VpsExtension* packed = vps.find_extension(VPS_EXT_PACKED);
  const VpsExtension* vdmc = vps.find_extension(VPS_EXT_VDMC);
  for (size_t k = 0; k < vps.atlases.size(); ++k) {
    const VpsAtlas& a = vps.atlases[k];
    const uint8_t j = a.vps_atlas_id;
    auto add = [&](uint8_t type, uint8_t attribute, uint8_t map, const char* what,
                   const char* flag) {
      out.push_back({j, type, attribute, map, what, flag});
    };
    add(V3C_AD, 0, 0, "an atlas sub-bitstream", "vps_atlas_id");
    const unsigned maps =
        a.vps_multiple_map_streams_present_flag ? a.vps_map_count_minus1 + 1u : 1u;
    if (a.vps_occupancy_video_present_flag)
      add(V3C_OVD, 0, 0, "occupancy video", "vps_occupancy_video_present_flag");
    for (unsigned m = 0; m < maps; ++m) {
      const auto map = static_cast<uint8_t>(m);
      if (a.vps_geometry_video_present_flag)
        add(V3C_GVD, 0, map, "geometry video", "vps_geometry_video_present_flag");
      if (a.vps_attribute_video_present_flag)
        for (unsigned i = 0; i < a.attribute.ai_attribute_count; ++i)
          add(V3C_AVD, static_cast<uint8_t>(i), map, "attribute video",
              "vps_attribute_video_present_flag");
    }
    if (packed && k < packed->packed.vps_packed_video_present_flag.size() &&
        packed->packed.vps_packed_video_present_flag[k])
      add(V3C_PVD, 0, 0, "packed video", "vps_packed_video_present_flag");
    if (vdmc && k < vdmc->vdmc.atlases.size()) {
      add(V3C_BMD, 0, 0, "a base mesh", "vps_vdmc_extension");
      if (vdmc->vdmc.atlases[k].vps_ext_ac_displacement_present_flag)
        add(V3C_ADD, 0, 0, "arithmetic-coded displacements",
            "vps_ext_ac_displacement_present_flag");
    }
  }
  return out;
}

std::vector<std::string> ComponentPresence::missing(const VpsStore& store) const {
  std::vector<std::string> out;
  for (unsigned id = 0; id < VpsStore::kIds; ++id) {
    const V3cParameterSet* vps = store.get(id);
    if (!vps) continue;
    for (const AnnouncedComponent& c : announced_components(*vps)) {
      if (seen_.count(
              {static_cast<uint8_t>(id), c.atlas_id, c.unit_type, c.attribute_index, c.map_index}))
        continue;
      out.push_back(fmt::format("atlas {} of VPS {} has {} ({}), but the stream has no {}",
                                c.atlas_id, id, c.what, c.flag, names::v3c_unit_type(c.unit_type)) +
                    (c.unit_type == V3C_AVD
                         ? fmt::format(" unit of attribute {}", c.attribute_index)
                         : " unit") +
                    (c.map_index > 0 ? fmt::format(" of map {}", c.map_index) : "") + " for it");
    }
  }
  return out;
}

}  // namespace v3c
