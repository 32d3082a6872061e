#include "v3c/decoder/atlas/atlas_hash_stream.hpp"

#include <fmt/format.h>

#include <variant>

#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sei/sei.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"

namespace v3c::decoder {
namespace {

const DecodedAtlasInformationHash* hash_message(const SeiMessage& m) {
  return std::get_if<DecodedAtlasInformationHash>(&m.payload.data);
}

void check_frame(const DecodedAtlasFrame& f, StreamHashChecks& out) {
  for (const SeiMessage& m : f.sei) {
    const DecodedAtlasInformationHash* h = hash_message(m);
    if (!h) continue;
    ++out.messages;
    if (hash_type_reserved(*h)) ++out.reserved;
    for (AtlasHashCheck& c : check_atlas_hash(f, *h))
      out.checks.push_back({f.atlas_id, f.frame_index, std::move(c)});
  }
}

// An SEI NAL unit whose messages are all decoded atlas information hashes.
bool only_hash_messages(const NalUnit& n) {
  const auto* s = std::get_if<SeiRbsp>(&n.structure);
  if (!n.rbsp_parsed || !s || s->messages.empty()) return false;
  for (const SeiMessage& m : s->messages)
    if (!hash_message(m)) return false;
  return true;
}

bool has_hash_message(const NalUnit& n) {
  const auto* s = std::get_if<SeiRbsp>(&n.structure);
  if (!n.rbsp_parsed || !s) return false;
  for (const SeiMessage& m : s->messages)
    if (hash_message(m)) return true;
  return false;
}

}  // namespace

Status check_stream_atlas_hashes(std::span<const uint8_t> file, const Limits& limits,
                                 StreamHashChecks& out) {
  StreamParser parser(file, ParseOptions{.depth = Depth::full, .limits = limits});
  TRY(parser.read_header());
  std::map<uint32_t, std::unique_ptr<AtlasDecoder>> decoders;
  SampleStreamV3cUnit unit;
  Status st;
  while (parser.next(unit, st)) {
    if (unit.unit.header.vuh_unit_type != V3C_AD) continue;
    auto& d = decoders[unit.unit.header.vuh_atlas_id];
    if (!d) d = std::make_unique<AtlasDecoder>(unit.unit.header.vuh_atlas_id);
    for (const NalUnit& n : unit.unit.nal_stream.nal_units) {
      (void)d->decode(n);  // a frame that cannot be decoded has no hashes to check
      while (auto f = d->pop_frame()) check_frame(*f, out);
    }
  }
  for (auto& [id, d] : decoders) {
    d->flush();
    while (auto f = d->pop_frame()) check_frame(*f, out);
  }
  return st;
}

Status AtlasHashInserter::edit(SampleStreamV3cUnit& unit) {
  V3cUnit& u = unit.unit;
  if (u.header.vuh_unit_type != V3C_AD) return {};
  auto& d = decoders_[u.header.vuh_atlas_id];
  if (!d) d = std::make_unique<AtlasDecoder>(u.header.vuh_atlas_id);
  const unsigned precision = u.nal_stream.header.size_bytes();
  std::vector<NalUnit> kept;
  kept.reserve(u.nal_stream.nal_units.size() + 4);
  std::optional<size_t> last_tile;  // in `kept`, of the frame being decoded
  int64_t growth = 0;

  // The SEI NAL unit of a completed frame, after its last tile.
  auto insert = [&](const DecodedAtlasFrame& f) -> Status {
    DecodedAtlasInformationHash hash;
    if (const Status made = make_atlas_hash(f, hash_type_, hash); !made.ok()) {
      if (unhashed_++ == 0) first_unhashed_ = made.error().message;
      return {};
    }
    SeiContext ctx;
    ctx.nal_unit_type = SeiContext::NAL_SUFFIX_NSEI;
    SeiRbsp rbsp;
    rbsp.messages.emplace_back();
    rbsp.messages.back().payloadType = SEI_DECODED_ATLAS_INFORMATION_HASH;
    rbsp.messages.back().payload.data = hash;
    TRY(finalize_sei_rbsp(rbsp, ctx));
    SampleStreamV3cUnit probe;  // measures the NAL unit alone
    probe.unit.header = u.header;
    probe.unit.nal_stream.header = u.nal_stream.header;
    NalUnit& n = probe.unit.nal_stream.nal_units.emplace_back();
    n.header.nal_unit_type = NAL_SUFFIX_NSEI;
    n.header.nal_temporal_id_plus1 =
        last_tile ? kept[*last_tile].header.nal_temporal_id_plus1 : uint8_t{1};
    n.rbsp_parsed = true;
    n.structure = std::move(rbsp);
    TRY(finalize_sizes(probe));
    if (precision < 8 && n.ssnu_nal_unit_size >> (8 * precision) != 0)
      return Status(Error{fmt::format("the hash SEI NAL unit of atlas frame {} ({} bytes) does "
                                      "not fit the unit's {}-byte NAL unit sizes",
                                      f.order, n.ssnu_nal_unit_size, precision),
                          "", 0});
    growth += static_cast<int64_t>(precision + n.ssnu_nal_unit_size);
    const size_t at = last_tile ? *last_tile + 1 : kept.size();
    kept.insert(kept.begin() + static_cast<std::ptrdiff_t>(at), std::move(n));
    ++hashed_;
    return {};
  };

  for (NalUnit& n : u.nal_stream.nal_units) {
    if (has_hash_message(n)) {
      if (!only_hash_messages(n))
        return Status(
            Error{"an SEI NAL unit holds a decoded atlas information hash message "
                  "beside other messages: it cannot be replaced",
                  "", n.file_offset * 8});
      growth -= static_cast<int64_t>(precision + n.ssnu_nal_unit_size);
      continue;
    }
    (void)d->decode(n);  // a tile that fails is named by the frame's make_atlas_hash
    while (auto f = d->pop_frame()) TRY(insert(*f));
    const bool tile = is_coded_frame_nal_unit(n.header.nal_unit_type);
    kept.push_back(std::move(n));
    if (tile) last_tile = kept.size() - 1;
  }
  d->flush();
  while (auto f = d->pop_frame()) TRY(insert(*f));
  u.nal_stream.nal_units = std::move(kept);
  unit.ssvu_v3c_unit_size =
      static_cast<uint64_t>(static_cast<int64_t>(unit.ssvu_v3c_unit_size) + growth);
  return {};
}

}  // namespace v3c::decoder
