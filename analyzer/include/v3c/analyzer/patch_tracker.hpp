// Patch coherence of the atlas sub-bitstreams (docs/stats.md): per atlas frame, the patches
// coded new (intra, raw, EOM) and carried forward from a reference frame (inter, merge, skip),
// and the share of the frame their rectangles cover; per patch lineage, how many frames it
// lives. A patch coded new starts a lineage; a predicted patch continues its reference patch's.
// The reference patch and the placement of a predicted patch are the atlas decoding process's
// (decoder::AtlasDecoder: ISO/IEC 23090-5 9.2.7 for V-PCC; for V-DMC, the test model v14's).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "v3c/analyzer/row_store.hpp"
#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::analyzer {

// A rectangle in frame samples.
struct PatchRect {
  uint64_t x = 0, y = 0, width = 0, height = 0;
};

struct PatchFrame {
  uint32_t atlas_id = 0;
  uint64_t decode_index = 0;  // atlas frame in decoding order
  uint32_t cvs = 0;           // coded atlas sequence (IDR, BLA and the like start one)
  int64_t order = 0;          // atlas frame order count
  uint64_t patches = 0;
  uint64_t new_patches = 0;
  uint64_t carried_patches = 0;
  // The geometry atlas frame (asps_frame_width x height) and the area the patches cover in it
  // (their union); no area where the placement is not coded (V-DMC displacement ids) or the
  // patches are too many to tell (a warning).
  uint64_t frame_width = 0, frame_height = 0;
  std::optional<uint64_t> covered_area;
  // V-DMC attribute tiles: the frame of attribute 0 and the area its patches cover.
  uint64_t attribute_frame_width = 0, attribute_frame_height = 0;
  std::optional<uint64_t> attribute_covered_area;
};

// With Options::keep_rectangles: a frame's geometry and attribute rectangles, in frame samples.
struct PatchFrameRects {
  std::vector<PatchRect> rects, attribute_rects;
};

struct Lifespans {
  uint64_t lineages = 0;
  std::map<uint64_t, uint64_t> histogram;  // frames lived -> lineages
  uint64_t longest = 0;
  double mean = 0;
};

// One patch as the tracker derived it (Options::keep_links), for checking against what the
// test model's decoder logs: the reference frame (order count) and patch index of a predicted
// patch (-1 for a new one) and the placement.
struct PatchLink {
  uint32_t atlas_id = 0;
  uint64_t decode_index = 0;
  uint32_t tile_id = 0;
  uint64_t patch_index = 0;
  std::string mode;
  int64_t ref_order = -1;
  int64_t ref_patch = -1;
  bool attribute = false;         // a patch of an attribute tile (its rect: texture placement)
  std::optional<PatchRect> rect;  // in frame samples, where the placement is known
};

class PatchTracker {
 public:
  struct Options {
    bool keep_rectangles = false;  // rectangles() (tests)
    bool keep_links = false;       // links()
    RowPaging paging;              // of frames() and the lineages
  };
  PatchTracker();
  explicit PatchTracker(Options options);
  ~PatchTracker();
  PatchTracker(const PatchTracker&) = delete;
  PatchTracker& operator=(const PatchTracker&) = delete;

  // Every parsed unit, in stream order; units other than atlas units are ignored. A frame is
  // added when the first tile of the next one comes, or at finish().
  void add_unit(const SampleStreamV3cUnit& unit);
  // After the last unit: the cover of each atlas's last frame.
  void finish();

  // Atlas frames in decoding order, atlas after atlas as they came (paged: memory does not grow
  // with the stream's length).
  const RowStore<PatchFrame>& frames() const { return frames_; }
  // With keep_rectangles, by row of frames().
  const std::vector<PatchFrameRects>& rectangles() const { return rectangles_; }
  Lifespans lifespans() const;
  const std::vector<PatchLink>& links() const { return links_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Atlas;
  void add_frame(Atlas& a, const decoder::DecodedAtlasFrame& frame);
  Options options_;
  std::map<uint32_t, std::unique_ptr<Atlas>> atlases_;
  RowStore<PatchFrame> frames_;
  std::vector<PatchFrameRects> rectangles_;
  struct Lineage {
    uint32_t frames = 0;         // frames lived
    uint64_t last = UINT64_MAX;  // the frames_ row it was last seen in
  };
  RowStore<Lineage> lineages_;  // by lineage id
  std::vector<PatchLink> links_;
  std::vector<std::string> warnings_;
};

// The area of the union of rectangles, clipped to width x height. Exact for up to `limit`
// rectangles; more return nullopt-like UINT64_MAX (the caller reports it unknown).
uint64_t union_area(const std::vector<PatchRect>& rects, uint64_t width, uint64_t height,
                    size_t limit = 4096);

}  // namespace v3c::analyzer
