// Decoded atlas information hash SEI messages over a whole stream: every message a stream
// carries, checked against the frame it follows; and a unit editor that gives every atlas frame
// one (for `v3c rewrite --hash-sei`), so that streams carrying them can be made from any stream.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/decoder/atlas/atlas_hash.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::decoder {

struct FrameHashCheck {
  uint32_t atlas_id = 0;
  uint64_t frame_index = 0;  // DecodedAtlasFrame::frame_index
  AtlasHashCheck check;
};

struct StreamHashChecks {
  std::vector<FrameHashCheck> checks;
  uint64_t messages = 0;  // the messages found, cancel ones included
  uint64_t reserved = 0;  // of them, with a reserved hash type (nothing to check)
};

// Decodes the atlas sub-bitstreams of a V3C sample stream and checks every decoded atlas
// information hash message of each frame. Fails where the stream cannot be read on (the checks
// up to there are kept).
[[nodiscard]] Status check_stream_atlas_hashes(std::span<const uint8_t> file, const Limits& limits,
                                               StreamHashChecks& out);

// Gives each atlas frame of the atlas data units it is shown, in stream order, one suffix SEI
// NAL unit after its last tile with a decoded atlas information hash message of `hash_type`
// (replacing the SEI NAL units of such messages it had), and resizes the unit. A frame whose
// hashes v3c does not compute gets none (counted in `unhashed`). An atlas frame ends with its
// unit. Units of other types are left as they are.
class AtlasHashInserter {
 public:
  explicit AtlasHashInserter(uint8_t hash_type) : hash_type_(hash_type) {}
  [[nodiscard]] Status edit(SampleStreamV3cUnit& unit);
  uint64_t hashed() const { return hashed_; }
  uint64_t unhashed() const { return unhashed_; }
  const std::string& first_unhashed() const { return first_unhashed_; }  // why, of the first

 private:
  uint8_t hash_type_;
  std::map<uint32_t, std::unique_ptr<AtlasDecoder>> decoders_;
  uint64_t hashed_ = 0, unhashed_ = 0;
  std::string first_unhashed_;
};

}  // namespace v3c::decoder
