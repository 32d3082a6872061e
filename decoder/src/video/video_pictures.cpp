#include "v3c/decoder/video/video_pictures.hpp"

#include <algorithm>
#include <bitset>
#include <numeric>
#include <optional>
#include <span>
#include <string>

#include "v3c/parser/annexb.hpp"
#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c::video {

namespace {

constexpr unsigned kHeaderBytes = nal_header_bytes(VideoCodec::hevc);
constexpr uint64_t kLengthFieldBytes = 4;  // nal_unit_length of a video sub-bitstream

// The start of a slice segment's header (hevc_slice_segment_header without `full`), with the
// SPS and PPS it refers to.
struct SliceSegmentHeaderStart {
  HevcSliceSegmentHeader header;
  const HevcSps* sps = nullptr;
  const HevcPps* pps = nullptr;
};

// That start of the header takes at most 158 bits (two ue(v) of at most 32 leading zeros, 7 extra
// bits, a 16-bit POC LSB). An emulation_prevention_three_byte follows two zero bytes, so at most
// one byte in three is one: the first 32 bytes of a payload hold at least 21 RBSP bytes (168
// bits), whatever its emulation prevention. Only those are unescaped, not the slice data.
constexpr size_t kSliceHeaderBytes = 32;

// `payload_offset`: where the payload starts in the sub-bitstream; `rbsp`: memory to reuse.
Status read_slice_segment_header(const VideoNalUnit& nal, size_t index, uint64_t payload_offset,
                                 const HevcParameterSets& sets, SliceSegmentHeaderStart& s,
                                 Rbsp& rbsp) {
  const std::span<const uint8_t> payload = nal.payload.view();
  extract_rbsp(payload.first(std::min(payload.size(), kSliceHeaderBytes)), payload_offset, rbsp);
  BitReader bits(rbsp.bytes);
  Reader r(bits, rbsp.map);
  auto scope = r.scope(Name("nal_units", index));
  return hevc_slice_segment_header(
      r, s.header, nal.header.nal_unit_type,
      [&](uint32_t id) {
        const HevcSliceParameterSets found = sets.for_slice(id);
        s.pps = found.pps;
        s.sps = found.sps;
        return found;
      },
      false);
}

// SPSs and PPSs are re-sent unchanged in unit after unit and at every IRAP: the last few read
// are kept with their NAL unit (header and payload bytes, and the limits they were read within),
// and one that comes again is taken instead of read again. A PPS reads the same whether or not
// its SPS was received (7.3.2.3.1: only the constraints checked against the SPS, diagnostics
// that go to no sink here, depend on it), so a PPS is kept without its SPS.
class ParameterSetMemo {
 public:
  template <class Set>
  struct Entry {
    VideoNalUnitHeader header;
    std::vector<uint8_t> payload;
    uint64_t max_count = 0;
    uint64_t max_memory = 0;
    uint64_t serial = 0;  // of this entry
    Set set;
  };

  const Entry<HevcSps>* find_sps(const VideoNalUnit& nal, const Limits& limits) const {
    return find(sps_, nal, limits);
  }
  const Entry<HevcPps>* find_pps(const VideoNalUnit& nal, const Limits& limits) const {
    return find(pps_, nal, limits);
  }
  const Entry<HevcSps>& add_sps(const VideoNalUnit& nal, const Limits& limits, const HevcSps& sps) {
    Entry<HevcSps>& e = add(sps_, sps_next_, nal, limits);
    e.set = sps;
    return e;
  }
  const Entry<HevcPps>& add_pps(const VideoNalUnit& nal, const Limits& limits, const HevcPps& pps) {
    Entry<HevcPps>& e = add(pps_, pps_next_, nal, limits);
    e.set = pps;
    return e;
  }

 private:
  static constexpr size_t kEntries = 4;
  template <class Set>
  static const Entry<Set>* find(const std::vector<Entry<Set>>& entries, const VideoNalUnit& nal,
                                const Limits& limits) {
    const std::span<const uint8_t> payload = nal.payload.view();
    for (const Entry<Set>& e : entries)
      if (e.max_count == limits.max_count && e.max_memory == limits.max_memory &&
          e.header == nal.header &&
          std::equal(e.payload.begin(), e.payload.end(), payload.begin(), payload.end()))
        return &e;
    return nullptr;
  }
  template <class Set>
  Entry<Set>& add(std::vector<Entry<Set>>& entries, size_t& next, const VideoNalUnit& nal,
                  const Limits& limits) {
    Entry<Set>& e = entries.size() < kEntries ? entries.emplace_back() : entries[next];
    next = (next + 1) % kEntries;
    e.header = nal.header;
    e.payload.assign(nal.payload.view().begin(), nal.payload.view().end());
    e.max_count = limits.max_count;
    e.max_memory = limits.max_memory;
    e.serial = ++serials_;
    return e;
  }
  std::vector<Entry<HevcSps>> sps_;
  std::vector<Entry<HevcPps>> pps_;
  size_t sps_next_ = 0, pps_next_ = 0;
  uint64_t serials_ = 0;
};

// The parameter sets of one sub-bitstream. The slots keep their sets from one sub-bitstream to
// the next, so that a set re-sent unchanged is not copied again: `received` tells the slots of
// this sub-bitstream, and drop_stale() empties the others before anything reads the slots.
struct ParameterSets {
  HevcParameterSets sets;
  std::array<uint64_t, 16> sps_serials{};  // the memo entry whose set a slot holds; 0: none
  std::array<uint64_t, 64> pps_serials{};
  std::bitset<16> sps_received;
  std::bitset<64> pps_received;
  // The slots that may hold a set: those received since the last drop_stale(), and all of them
  // after a set is read (a read may fill a slot, or leave it half filled when it fails).
  std::bitset<16> sps_held;
  std::bitset<64> pps_held;
  bool stale = false;            // slots not received may hold sets of an earlier sub-bitstream
  std::vector<uint8_t> scratch;  // a NAL unit, header and payload
  Rbsp slice_rbsp;               // the start of a slice segment's payload

  void start() {
    sps_received.reset();
    pps_received.reset();
    stale = true;
  }
  void drop_stale() {
    if (!stale) return;
    const std::bitset<16> sps_drop = sps_held & ~sps_received;
    const std::bitset<64> pps_drop = pps_held & ~pps_received;
    if (sps_drop.any())
      for (size_t i = 0; i < sets.sps.size(); ++i)
        if (sps_drop[i]) {
          sets.sps[i].reset();
          sps_serials[i] = 0;
        }
    if (pps_drop.any())
      for (size_t i = 0; i < sets.pps.size(); ++i)
        if (pps_drop[i]) {
          sets.pps[i].reset();
          pps_serials[i] = 0;
        }
    sps_held = sps_received;
    pps_held = pps_received;
    stale = false;
  }
};

// An SPS or a PPS into `ps`; `header_offset`: where its NAL unit header is in the
// sub-bitstream.
Status read_parameter_set(const VideoNalUnit& nal, uint64_t header_offset, ParameterSets& ps,
                          ParameterSetMemo& memo, const Limits& limits) {
  if (nal.header.nal_unit_type == HEVC_NAL_SPS) {
    if (const auto* known = memo.find_sps(nal, limits)) {
      const uint32_t id = known->set.sps_seq_parameter_set_id;
      if (ps.sps_serials[id] != known->serial || !ps.sets.sps[id]) {
        ps.sets.sps[id] = known->set;
        ps.sps_serials[id] = known->serial;
      }
      ps.sps_received[id] = true;
      ps.sps_held[id] = true;
      return {};
    }
  } else if (const auto* known = memo.find_pps(nal, limits)) {
    const uint32_t id = known->set.pps_pic_parameter_set_id;
    if (ps.pps_serials[id] != known->serial || !ps.sets.pps[id]) {
      ps.sets.pps[id] = known->set;
      ps.pps_serials[id] = known->serial;
    }
    ps.pps_received[id] = true;
    ps.pps_held[id] = true;
    return {};
  }
  ps.drop_stale();
  std::vector<uint8_t>& bytes = ps.scratch;
  bytes.clear();
  TRY(append_nal_unit(nal, VideoCodec::hevc, bytes));
  HevcNalUnitInfo info;
  ps.sps_held.set();
  ps.pps_held.set();
  TRY(read_hevc_nal_unit(bytes, header_offset, ps.sets, info, nullptr, limits));
  if (info.sps) {
    const uint32_t id = info.sps->sps_seq_parameter_set_id;
    ps.sps_serials[id] = memo.add_sps(nal, limits, *info.sps).serial;
    ps.sps_received[id] = true;
  }
  if (info.pps) {
    const uint32_t id = info.pps->pps_pic_parameter_set_id;
    ps.pps_serials[id] = memo.add_pps(nal, limits, *info.pps).serial;
    ps.pps_received[id] = true;
  }
  return {};
}

// A failure inside NAL unit `index`, its message prefixed with the unit and its type, its path
// with the unit when the step that failed did not know it.
Status in_nal_unit(const Status& st, size_t index, uint8_t nal_unit_type) {
  if (st.ok()) return st;
  Error e = st.error();
  const std::string unit = "nal_units[" + std::to_string(index) + "]";
  const char* type = names::hevc_nal_unit_type(nal_unit_type);
  e.message = "video NAL unit " + std::to_string(index) + " (" +
              (type ? type : std::to_string(nal_unit_type)) + "): " + e.message;
  if (e.path.rfind(unit, 0) != 0) e.path = e.path.empty() ? unit : unit + "." + e.path;
  return Status(std::move(e));
}

// What the decoding process keeps from one picture to the next for picture order counts
// (8.3.1) and coded video sequences.
struct PocState {
  bool first_picture = true;           // no picture yet
  bool after_end_of_sequence = false;  // an EOS or EOB NAL unit since the last picture
  bool prev_tid0_pic_present = false;  // prevTid0Pic
  uint32_t prev_tid0_pic_order_cnt_lsb = 0;
  int64_t prev_tid0_pic_order_cnt_msb = 0;
  bool irap_no_rasl_output_flag = false;  // NoRaslOutputFlag of the last IRAP picture
  uint32_t cvs = 0;
};

// PicOrderCntVal (8.3.1), the CVS and PicOutputFlag (8.1.3) of the next picture in decoding
// order, whose first slice segment has header `sh`.
void decode_picture_order(PocState& st, const VideoNalUnitHeader& h,
                          const SliceSegmentHeaderStart& sh, VideoPicture& pic) {
  const uint8_t t = h.nal_unit_type;
  // HandleCraAsBlaFlag is 0: a CRA picture has NoRaslOutputFlag 1 only as the first picture of
  // the bitstream or the first after an end of sequence.
  const bool no_rasl_output_flag =
      is_hevc_irap(t) &&
      (is_hevc_idr(t) || is_hevc_bla(t) || st.first_picture || st.after_end_of_sequence);
  if (is_hevc_irap(t)) {
    if (no_rasl_output_flag && !st.first_picture) ++st.cvs;
    st.irap_no_rasl_output_flag = no_rasl_output_flag;
  }
  const uint32_t lsb = sh.header.slice_pic_order_cnt_lsb;
  int64_t msb = 0;
  if (!(is_hevc_irap(t) && no_rasl_output_flag) && st.prev_tid0_pic_present) {
    const int64_t max_lsb = int64_t{1} << (sh.sps->log2_max_pic_order_cnt_lsb_minus4 + 4);
    const int64_t prev_lsb = st.prev_tid0_pic_order_cnt_lsb;
    const int64_t prev_msb = st.prev_tid0_pic_order_cnt_msb;
    if (lsb < prev_lsb && prev_lsb - lsb >= max_lsb / 2)
      msb = prev_msb + max_lsb;  // (8-1)
    else if (lsb > prev_lsb && lsb - prev_lsb > max_lsb / 2)
      msb = prev_msb - max_lsb;
    else
      msb = prev_msb;
  }
  pic.poc = msb + lsb;
  pic.cvs = st.cvs;
  pic.nal_unit_type = t;
  pic.slice_type = "BPI"[sh.header.slice_type];
  pic.pic_output_flag =
      !(is_hevc_rasl(t) && st.irap_no_rasl_output_flag) && sh.header.pic_output_flag;
  const unsigned temporal_id = h.nuh_temporal_id_plus1 > 0 ? h.nuh_temporal_id_plus1 - 1u : 0u;
  if (temporal_id == 0 && !is_hevc_rasl(t) && !is_hevc_radl(t) &&
      !is_hevc_sub_layer_non_reference(t)) {
    st.prev_tid0_pic_present = true;
    st.prev_tid0_pic_order_cnt_lsb = lsb;
    st.prev_tid0_pic_order_cnt_msb = msb;
  }
  st.first_picture = false;
  st.after_end_of_sequence = false;
}

// Groups the NAL units into pictures as they come (7.4.2.4.4).
class PictureGrouper {
 public:
  PictureGrouper(std::vector<VideoPicture>& out, ParameterSets& sets, ParameterSetMemo& memo,
                 const Limits& limits)
      : out_(out), sets_(sets), memo_(memo), limits_(limits) {}

  // NAL unit `index`, whose nal_unit_length field is at `offset` in the sub-bitstream.
  Status add(const VideoNalUnit& nal, size_t index, uint64_t offset) {
    // Too short for a header (the parser reported it): part of the current access unit.
    if (nal.nal_unit_length < kHeaderBytes) return {};
    const VideoNalUnitHeader& h = nal.header;
    const uint8_t t = h.nal_unit_type;
    // A layer above the base: part of the access unit it is in.
    if (h.nuh_layer_id != 0) return {};
    const uint64_t header_offset = offset + kLengthFieldBytes;
    if (t == HEVC_NAL_SPS || t == HEVC_NAL_PPS)
      TRY(in_nal_unit(read_parameter_set(nal, header_offset, sets_, memo_, limits_), index, t));
    if (is_hevc_slice_segment(t))
      return add_slice_segment(nal, index, header_offset + kHeaderBytes);
    if (opens_hevc_access_unit(t) && !out_.empty() && next_start_ == kNone) next_start_ = index;
    if (t == HEVC_NAL_EOS || t == HEVC_NAL_EOB) poc_.after_end_of_sequence = true;
    return {};
  }

  // After the last NAL unit: the last picture's extent.
  void finish(size_t nal_units) {
    if (!out_.empty()) out_.back().nal_count = nal_units - out_.back().first_nal;
  }

 private:
  Status add_slice_segment(const VideoNalUnit& nal, size_t index, uint64_t payload_offset) {
    const uint8_t t = nal.header.nal_unit_type;
    SliceSegmentHeaderStart sh;
    sets_.drop_stale();
    TRY(in_nal_unit(
        read_slice_segment_header(nal, index, payload_offset, sets_.sets, sh, sets_.slice_rbsp),
        index, t));
    if (!sh.header.first_slice_segment_in_pic_flag) {
      if (out_.empty())
        return in_nal_unit(Status(Error{"the first slice segment of the sub-bitstream has "
                                        "first_slice_segment_in_pic_flag 0: it starts no picture",
                                        "", 8 * payload_offset}),
                           index, t);
      next_start_ = kNone;  // a later VCL NAL unit of the current picture
      return {};
    }
    // The NAL units before the first picture belong to it.
    const size_t first = out_.empty() ? 0 : next_start_ != kNone ? next_start_ : index;
    if (!out_.empty()) out_.back().nal_count = first - out_.back().first_nal;
    VideoPicture& pic = out_.emplace_back();
    pic.decode_index = out_.size() - 1;
    pic.first_nal = first;
    decode_picture_order(poc_, nal.header, sh, pic);
    next_start_ = kNone;
    return {};
  }

  std::vector<VideoPicture>& out_;
  ParameterSets& sets_;
  ParameterSetMemo& memo_;
  const Limits& limits_;
  PocState poc_;
  // The first NAL unit that starts an access unit since the last VCL NAL unit, if any.
  static constexpr size_t kNone = SIZE_MAX;
  size_t next_start_ = kNone;
};

void count_bits(const VideoSubBitstream& video, std::vector<VideoPicture>& pictures) {
  for (VideoPicture& p : pictures) {
    p.bits = 0;
    for (size_t i = p.first_nal; i < p.first_nal + p.nal_count; ++i)
      p.bits += 8 * (kLengthFieldBytes + video.nal_units[i].nal_unit_length);
  }
}

// output_index: the rank by (cvs, poc), ties (which a conforming stream does not have) in
// decoding order.
void rank_output_order(std::vector<VideoPicture>& pictures) {
  auto before = [](const VideoPicture& x, const VideoPicture& y) {
    return x.cvs != y.cvs ? x.cvs < y.cvs : x.poc < y.poc;
  };
  // Pictures decoded in output order (intra, low delay) rank as they come.
  if (std::is_sorted(pictures.begin(), pictures.end(), before)) {
    for (size_t k = 0; k < pictures.size(); ++k) pictures[k].output_index = k;
    return;
  }
  std::vector<size_t> order(pictures.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return before(pictures[a], pictures[b]); });
  for (size_t k = 0; k < order.size(); ++k) pictures[order[k]].output_index = k;
}

}  // namespace

Status video_pictures(const VideoSubBitstream& video, std::vector<VideoPicture>& out,
                      const Limits& limits) {
  out.clear();
  if (video.codec != VideoCodec::hevc)
    return Status(Error{std::string("video pictures of a ") + to_string(video.codec) +
                            " video sub-bitstream: not supported (only HEVC is)",
                        "", 0});
  // The parameter sets take some 37 KB: made once a thread, started again for each sub-bitstream.
  thread_local ParameterSets sets;
  thread_local ParameterSetMemo memo;  // kept from sub-bitstream to sub-bitstream
  sets.start();
  PictureGrouper grouper(out, sets, memo, limits);
  uint64_t offset = 0;
  for (size_t i = 0; i < video.nal_units.size(); ++i) {
    const VideoNalUnit& nal = video.nal_units[i];
    const Status st = grouper.add(nal, i, offset);
    if (!st.ok()) {
      out.clear();
      return st;
    }
    offset += kLengthFieldBytes + nal.nal_unit_length;
  }
  grouper.finish(video.nal_units.size());
  count_bits(video, out);
  rank_output_order(out);
  return {};
}

}  // namespace v3c::video
