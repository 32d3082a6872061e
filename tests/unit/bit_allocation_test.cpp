// The bit allocation sink fed events by hand: its roll-up tree against a tally of the same
// events by path, and its patch-mode rows against the mode tables of ISO/IEC 23090-5 and -29.
#include "v3c/analyzer/bit_allocation.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace v3c::analyzer {
namespace {

Element element(const char* name, uint64_t len, uint64_t value = 0) {
  Element e;
  e.name = Name(name);
  e.len = len;
  e.value = value;
  return e;
}

// A V3C unit's header naming its type, as the parser reports it.
void unit_header(BitAllocation& a, uint64_t unit_type, uint64_t atlas_id = 0) {
  a.begin(Name("v3c_unit_header"));
  a.element(element("vuh_unit_type", 5, unit_type));
  a.element(element("vuh_atlas_id", 6, atlas_id));
  a.end();
}

// The same text at two addresses: the roll-up must merge them by text.
const char kElementX1[] = "e_x";
const char kElementX2[] = "e_x";
const char* const kElements[] = {kElementX1, kElementX2, "e_y", "e_z"};
const char* const kScopes[] = {"s_a", "s_b", "s_c"};

using Path = std::vector<std::string>;
struct Tally {
  uint64_t count = 0;
  uint64_t bits = 0;
};

// Random structures and elements under `path`, into the sink and the tally; runs of one element
// and the same names under different parents, as syntax has them. Returns the bits sent.
uint64_t random_payload(BitAllocation& a, std::map<Path, Tally>& tally, Path& path,
                        std::mt19937& random, int depth) {
  uint64_t bits = 0;
  const int items = static_cast<int>(random() % 6);
  for (int i = 0; i < items; ++i) {
    if (depth < 4 && random() % 3 == 0) {
      const char* scope = kScopes[random() % 3];
      path.push_back(scope);
      a.begin(Name(scope));
      const uint64_t inner = random_payload(a, tally, path, random, depth + 1);
      a.end();
      tally[path].count++;
      tally[path].bits += inner;
      path.pop_back();
      bits += inner;
    } else {
      const char* name = kElements[random() % 4];
      const uint64_t run = random() % 4 == 0 ? 1 + random() % 9 : 1;
      for (uint64_t r = 0; r < run; ++r) {
        const uint64_t len = 1 + random() % 32;
        a.element(element(name, len));
        path.push_back(name);
        tally[path].count++;
        tally[path].bits += len;
        path.pop_back();
        bits += len;
      }
    }
  }
  return bits;
}

const BitNode* child(const BitNode& node, const std::string& name) {
  for (const auto& c : node.children)
    if (c->name == name) return c.get();
  return nullptr;
}

// Every node under `node` is in the tally with its count and bits; returns the nodes seen.
size_t check_tree(const BitNode& node, Path& path, const std::map<Path, Tally>& tally) {
  size_t seen = 0;
  for (const auto& c : node.children) {
    path.push_back(c->name);
    const auto it = tally.find(path);
    std::string where;
    for (const std::string& p : path) where += "/" + p;
    if (it == tally.end()) {
      ADD_FAILURE() << "node " << where << " for no event";
    } else {
      EXPECT_EQ(c->count, it->second.count) << where;
      EXPECT_EQ(c->bits, it->second.bits) << where;
      seen += 1 + check_tree(*c, path, tally);
    }
    path.pop_back();
  }
  return seen;
}

TEST(BitAllocation, TheRollUpIsATallyOfTheEventsByPath) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    BitAllocation a;
    std::map<Path, Tally> tally;  // below the unit type's node
    uint64_t total = 0;
    for (int u = 0; u < 30; ++u) {
      a.begin(Name("units", u));
      unit_header(a, 0);  // V3C_VPS: a payload outside NAL units
      total += 11;
      Path path;
      total += random_payload(a, tally, path, random, 0);
      a.end();
    }
    a.finish(0);
    EXPECT_EQ(a.total_bits(), total);
    const BitNode* vps = child(a.tree(), "V3C_VPS");
    ASSERT_NE(vps, nullptr);
    EXPECT_EQ(vps->count, 30u);
    EXPECT_EQ(vps->bits, total);
    const BitNode* header = child(*vps, "v3c_unit_header");
    ASSERT_NE(header, nullptr);
    EXPECT_EQ(header->count, 30u);
    EXPECT_EQ(header->bits, 30u * 11);
    tally[{"v3c_unit_header"}] = {30, 30 * 11};
    tally[{"v3c_unit_header", "vuh_unit_type"}] = {30, 30 * 5};
    tally[{"v3c_unit_header", "vuh_atlas_id"}] = {30, 30 * 6};
    Path path;
    EXPECT_EQ(check_tree(*vps, path, tally), tally.size());
  }
}

// One NAL unit of an atlas unit: its header naming its type, then `payload`.
template <class Payload>
void nal_unit(BitAllocation& a, int index, uint64_t nal_unit_type, Payload&& payload) {
  a.begin(Name("nal_units", index));
  a.begin(Name("nal_unit_header"));
  a.element(element("nal_forbidden_zero_bit", 1));
  a.element(element("nal_unit_type", 6, nal_unit_type));
  a.end();
  payload();
  a.end();
}

void asps(BitAllocation& a, int index, bool vdmc_extension) {
  nal_unit(a, index, 36, [&] {  // NAL_ASPS
    a.begin(Name("atlas_sequence_parameter_set_rbsp"));
    a.element(element("asps_vdmc_extension_present_flag", 1, vdmc_extension));
    a.end();
  });
}

// A P tile (ath_type 0) of one patch of mode `mode`.
void p_tile(BitAllocation& a, int index, uint64_t mode) {
  nal_unit(a, index, 1, [&] {  // NAL_TRAIL_R
    a.begin(Name("atlas_tile_layer_rbsp"));
    a.begin(Name("atlas_tile_header"));
    a.element(element("ath_type", 1, 0));
    a.end();
    a.begin(Name("atlas_tile_data_unit"));
    a.element(element("atdu_patch_mode", 3, mode));
    a.end();
    a.end();
  });
}

TEST(BitAllocation, APatchModeIsNamedByTheAtlasSequenceParameterSetInForce) {
  // Mode 4 of a P tile: P_RAW in V-PCC (ISO/IEC 23090-5), reserved in V-DMC (ISO/IEC 23090-29),
  // whose atlas has asps_vdmc_extension_present_flag set.
  BitAllocation a;
  a.begin(Name("units", 0));
  unit_header(a, 1);  // V3C_AD
  asps(a, 0, true);
  p_tile(a, 1, 4);
  asps(a, 2, false);
  p_tile(a, 3, 4);
  p_tile(a, 4, 4);
  a.end();
  a.finish(0);
  std::map<std::string, uint64_t> counts;
  for (const PatchModeStats& m : a.patch_modes()) counts[m.mode] += m.count;
  const std::map<std::string, uint64_t> want{{"mode_4", 1}, {"P_RAW", 2}};
  EXPECT_EQ(counts, want);
}

}  // namespace
}  // namespace v3c::analyzer
