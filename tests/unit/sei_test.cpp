// SEI RBSPs: every payload type of the atlas SEI table built by hand with edge values, through
// Writer, Reader and Writer again (same bytes, same structure, the Measurer agreeing); the
// framing (0xFF-extended type and size, several messages, extension data); truncated payloads
// and sizes past the end failing at the right bit; payloads kept as bytes with their
// diagnostics; and the SEI NAL units of the external streams, rewritten byte for byte.
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <string>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/sei/sei.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace v3c {
namespace {

SeiContext context(uint8_t nal_unit_type, const SeiHrdContext* hrd = nullptr) {
  SeiContext c;
  c.nal_unit_type = nal_unit_type;
  c.hrd = hrd;
  return c;
}
const SeiContext kPrefix = context(SeiContext::NAL_PREFIX_NSEI);
const SeiContext kSuffix = context(SeiContext::NAL_SUFFIX_ESEI);

Bytes owned(std::vector<uint8_t> b) { return Bytes(std::move(b)); }
Bytes filled(size_t n, uint8_t value) { return Bytes(std::vector<uint8_t>(n, value)); }
Bytes counting(size_t n) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(i * 7 + 1);
  return Bytes(std::move(b));
}

std::vector<uint8_t> write(const SeiRbsp& s, const SeiContext& ctx) {
  BitWriter bw;
  Writer w(&bw);
  const Status st = sei_rbsp(w, s, ctx);
  EXPECT_TRUE(st.ok()) << st.describe();
  Measurer m;
  EXPECT_TRUE(sei_rbsp(m, s, ctx).ok());
  EXPECT_EQ(m.bits(), bw.position());
  return bw.take();
}

using test::keep;

struct ReadBack {
  SeiRbsp rbsp;
  Status status;
  DiagnosticCollector diags;
  uint64_t bits_left = 0;
};

ReadBack read(const std::vector<uint8_t>& bytes, const SeiContext& ctx) {
  ReadBack out;
  BitReader br(bytes);
  PositionMap map;
  Reader r(br, map, &out.diags);
  out.status = sei_rbsp(r, out.rbsp, ctx);
  out.bits_left = br.bits_left();
  return out;
}

std::string listed(const DiagnosticCollector& d) {
  std::string s;
  for (const auto& x : d.kept())
    s += to_string(x.severity) + std::string(" ") + x.code + ": " + x.message + " at " + x.path +
         "\n";
  return s;
}

// Finalizes s, writes it, reads it back with no error diagnostic and writes the copy: the same
// bytes and the same structure.
SeiRbsp round_trip(SeiRbsp s, const SeiContext& ctx) {
  const Status f = finalize_sei_rbsp(s, ctx);
  EXPECT_TRUE(f.ok()) << f.describe();
  const auto& bytes = keep(write(s, ctx));
  const ReadBack r = read(bytes, ctx);
  EXPECT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.bits_left, 0u);
  EXPECT_EQ(r.diags.count(Severity::error), 0u) << listed(r.diags);
  EXPECT_EQ(write(r.rbsp, ctx), bytes);
  EXPECT_TRUE(r.rbsp == s) << "the structure read back differs from the one written";
  return r.rbsp;
}

SeiMessage message(uint64_t payloadType, SeiPayloadData data) {
  SeiMessage m;
  m.payloadType = payloadType;
  m.payload.data = std::move(data);
  return m;
}

template <class T>
T round_trip_one(uint64_t payloadType, const T& payload, const SeiContext& ctx = kPrefix) {
  SeiRbsp s;
  s.messages.push_back(message(payloadType, payload));
  const SeiRbsp back = round_trip(s, ctx);
  EXPECT_EQ(back.messages.size(), 1u);
  const T* x = back.messages.empty() ? nullptr : std::get_if<T>(&back.messages[0].payload.data);
  EXPECT_NE(x, nullptr) << "payloadType " << payloadType << " read into another alternative";
  return x ? *x : T{};
}

class ElementNames final : public Sink {
 public:
  std::vector<std::string> names;
  void element(const Element& e) override { names.push_back(to_string(e.name)); }
};

// ------------------------------------------------------------------------------- framing

TEST(SeiFraming, PayloadTypeAndSizeBytesAreKeptAndRewritten) {
  SeiRbsp s;
  // payloadType 300 (reserved): 0xFF 0x2D. payloadSize 600: 0xFF 0xFF 0x5A.
  s.messages.push_back(message(300, ReservedSeiMessage{counting(600)}));
  // payloadType 255 exactly: 0xFF 0x00; payloadSize 255 exactly: 0xFF 0x00.
  s.messages.push_back(message(255, ReservedSeiMessage{counting(255)}));
  UserDataUnregistered u;
  u.uuid_iso_iec_11578 = counting(16);
  u.user_data_payload_byte = filled(300, 0);  // zero bytes: emulation prevention is not ours
  s.messages.push_back(message(SEI_USER_DATA_UNREGISTERED, u));
  const SeiRbsp back = round_trip(s, kPrefix);
  ASSERT_EQ(back.messages.size(), 3u);
  EXPECT_EQ(back.messages[0].sm_payload_type_byte, (std::vector<uint8_t>{0xFF, 0x2D}));
  EXPECT_EQ(back.messages[0].sm_payload_size_byte, (std::vector<uint8_t>{0xFF, 0xFF, 0x5A}));
  EXPECT_EQ(back.messages[1].sm_payload_type_byte, (std::vector<uint8_t>{0xFF, 0x00}));
  EXPECT_EQ(back.messages[1].sm_payload_size_byte, (std::vector<uint8_t>{0xFF, 0x00}));
  EXPECT_EQ(back.messages[2].payloadSize, 316u);
  EXPECT_TRUE(back.messages[0].more_rbsp_data);
  EXPECT_TRUE(back.messages[1].more_rbsp_data);
  EXPECT_FALSE(back.messages[2].more_rbsp_data);
}

TEST(SeiFraming, ElementsOfAMessageInSpecOrder) {
  RecoveryPoint rp;
  rp.recovery_afoc_cnt = -1;
  rp.exact_match_flag = true;
  SeiRbsp s;
  s.messages.push_back(message(SEI_RECOVERY_POINT, rp));
  ASSERT_TRUE(finalize_sei_rbsp(s, kPrefix).ok());
  const auto& bytes = keep(write(s, kPrefix));
  // 05 01 | se(-1) = 011, 1, 0, the payload bit equal to one, two zero bits: 0111 0100 | 80.
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0x05, 0x01, 0x74, 0x80}));
  BitReader br(bytes);
  PositionMap map;
  ElementNames sink;
  Reader r(br, map, &sink);
  SeiRbsp back;
  ASSERT_TRUE(sei_rbsp(r, back, kPrefix).ok());
  const std::vector<std::string> expected = {"sm_payload_type_byte",
                                             "payloadType",
                                             "sm_payload_size_byte",
                                             "payloadSize",
                                             "recovery_afoc_cnt",
                                             "exact_match_flag",
                                             "broken_link_flag",
                                             "sp_payload_bit_equal_to_one",
                                             "sp_payload_bit_equal_to_zero",
                                             "rbsp_stop_one_bit",
                                             "rbsp_alignment_zero_bit"};
  EXPECT_EQ(sink.names, expected);
}

TEST(SeiFraming, ReservedPayloadExtensionDataIsKept) {
  RecoveryPoint rp;
  rp.recovery_afoc_cnt = 0;
  SeiMessage m = message(SEI_RECOVERY_POINT, rp);
  m.payload.sp_reserved_payload_extension_length = 70;  // two pieces: 64 bits then 6
  m.payload.sp_reserved_payload_extension_data = {0x8000000000000001u, 0x2Au};
  SeiRbsp s;
  s.messages.push_back(m);
  const SeiRbsp back = round_trip(s, kPrefix);
  ASSERT_EQ(back.messages.size(), 1u);
  EXPECT_EQ(back.messages[0].payload.sp_reserved_payload_extension_length, 70u);
  EXPECT_EQ(back.messages[0].payload.sp_reserved_payload_extension_data,
            (std::vector<uint64_t>{0x8000000000000001u, 0x2Au}));
  EXPECT_EQ(back.messages[0].payloadSize, 10u);  // 3 + 70 + 1 bits, padded
}

TEST(SeiFraming, TrailingPayloadBitsAfterAByteAlignedPayload) {
  // A no_reconstruction payload of one byte 0x80: more_data_in_payload() with no extension.
  SeiMessage m = message(SEI_NO_RECONSTRUCTION, NoReconstruction{});
  m.payload.more_data_in_payload = true;
  SeiRbsp s;
  s.messages.push_back(m);
  const SeiRbsp back = round_trip(s, kPrefix);
  EXPECT_EQ(back.messages[0].payloadSize, 1u);
  EXPECT_TRUE(back.messages[0].payload.more_data_in_payload);
  EXPECT_EQ(back.messages[0].payload.sp_reserved_payload_extension_length, 0u);
}

TEST(SeiFraming, EmptyPayloadOfSizeZero) {
  const SeiRbsp back = [] {
    SeiRbsp s;
    s.messages.push_back(message(SEI_NO_RECONSTRUCTION, NoReconstruction{}));
    return round_trip(s, kPrefix);
  }();
  EXPECT_EQ(back.messages[0].payloadSize, 0u);
  EXPECT_FALSE(back.messages[0].payload.more_data_in_payload);
}

// ------------------------------------------------------------------- general messages

TEST(SeiPayloads, BufferingPeriodWithEveryBranchAndWidestFields) {
  BufferingPeriod bp;
  bp.bp_nal_hrd_params_present_flag = true;
  bp.bp_acl_hrd_params_present_flag = true;
  bp.bp_initial_cab_removal_delay_length_minus1 = 31;
  bp.bp_au_cab_removal_delay_length_minus1 = 31;
  bp.bp_dab_output_delay_length_minus1 = 0;
  bp.bp_irap_cab_params_present_flag = true;
  bp.bp_cab_delay_offset = 0xFFFFFFFFu;
  bp.bp_dab_delay_offset = 1;
  bp.bp_concatenation_flag = true;
  bp.bp_atlas_cab_removal_delay_delta_minus1 = 0x80000000u;
  bp.bp_max_sub_layers_minus1 = 7;
  bp.sub_layers.resize(8);
  for (unsigned i = 0; i < 8; ++i) {
    auto& l = bp.sub_layers[i];
    l.bp_cab_cnt_minus1 = static_cast<uint8_t>(i);
    const size_t n = i + 1;
    for (auto* v :
         {&l.bp_nal_initial_cab_removal_delay, &l.bp_nal_initial_cab_removal_offset,
          &l.bp_nal_initial_alt_cab_removal_delay, &l.bp_nal_initial_alt_cab_removal_offset,
          &l.bp_acl_initial_cab_removal_delay, &l.bp_acl_initial_cab_removal_offset,
          &l.bp_acl_initial_alt_cab_removal_delay, &l.bp_acl_initial_alt_cab_removal_offset})
      v->assign(n, 0xFFFFFFFFu - i);
  }
  EXPECT_EQ(round_trip_one(SEI_BUFFERING_PERIOD, bp), bp);

  BufferingPeriod plain;  // neither NAL nor ACL parameters, one sub-layer
  plain.sub_layers.resize(1);
  EXPECT_EQ(round_trip_one(SEI_BUFFERING_PERIOD, plain), plain);
}

TEST(SeiPayloads, AtlasFrameTimingWithHrdContext) {
  SeiHrdContext hrd;
  hrd.CabDabDelaysPresentFlag = true;
  hrd.bp_max_sub_layers_minus1 = 7;
  hrd.bp_au_cab_removal_delay_length_minus1 = 31;
  hrd.bp_dab_output_delay_length_minus1 = 4;
  AtlasFrameTiming aft;
  for (unsigned i = 0; i < 8; ++i) {
    aft.aft_cab_removal_delay_minus1.push_back(0xFFFFFFFFu - i);
    aft.aft_dab_output_delay.push_back(31 - i);
  }
  EXPECT_EQ(round_trip_one(SEI_ATLAS_FRAME_TIMING, aft, context(SeiContext::NAL_PREFIX_ESEI, &hrd)),
            aft);

  SeiHrdContext no_delays;  // CabDabDelaysPresentFlag 0: an empty payload
  EXPECT_EQ(round_trip_one(SEI_ATLAS_FRAME_TIMING, AtlasFrameTiming{},
                           context(SeiContext::NAL_PREFIX_NSEI, &no_delays)),
            AtlasFrameTiming{});
}

TEST(SeiPayloads, AtlasFrameTimingTakesTheLengthsOfABufferingPeriodBeforeIt) {
  SeiHrdContext hrd;  // lengths of an earlier buffering period: 1 sub-layer of 1 + 1 bits
  hrd.CabDabDelaysPresentFlag = true;
  BufferingPeriod bp;
  bp.bp_au_cab_removal_delay_length_minus1 = 9;
  bp.bp_dab_output_delay_length_minus1 = 2;
  bp.bp_max_sub_layers_minus1 = 1;
  bp.sub_layers.resize(2);
  AtlasFrameTiming aft;
  aft.aft_cab_removal_delay_minus1 = {1023, 0};
  aft.aft_dab_output_delay = {7, 5};
  SeiRbsp s;
  s.messages.push_back(message(SEI_BUFFERING_PERIOD, bp));
  s.messages.push_back(message(SEI_ATLAS_FRAME_TIMING, aft));
  const SeiRbsp back = round_trip(s, context(SeiContext::NAL_PREFIX_NSEI, &hrd));
  ASSERT_EQ(back.messages.size(), 2u);
  EXPECT_EQ(back.messages[1].payloadSize, 4u);  // 2 x (10 + 3) bits, then one bit, padded
  EXPECT_EQ(std::get<AtlasFrameTiming>(back.messages[1].payload.data), aft);
}

TEST(SeiPayloads, AtlasFrameTimingWithoutHrdContextIsKeptAsBytes) {
  SeiHrdContext hrd;
  hrd.CabDabDelaysPresentFlag = true;
  AtlasFrameTiming aft;
  aft.aft_cab_removal_delay_minus1 = {1};
  aft.aft_dab_output_delay = {0};
  SeiRbsp s;
  s.messages.push_back(message(SEI_ATLAS_FRAME_TIMING, aft));
  ASSERT_TRUE(finalize_sei_rbsp(s, context(SeiContext::NAL_PREFIX_NSEI, &hrd)).ok());
  const auto& bytes = keep(write(s, context(SeiContext::NAL_PREFIX_NSEI, &hrd)));
  const ReadBack r = read(bytes, kPrefix);  // no HRD information
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  ASSERT_EQ(r.diags.count(Severity::warning), 1u) << listed(r.diags);
  EXPECT_EQ(r.diags.kept()[0].code, "sei-context-missing");
  const auto& kept = std::get<AtlasFrameTiming>(r.rbsp.messages[0].payload.data);
  EXPECT_EQ(kept.aft_payload_byte.size(), 1u);
  EXPECT_TRUE(kept.aft_cab_removal_delay_minus1.empty());
  EXPECT_EQ(write(r.rbsp, kPrefix), bytes);
}

TEST(SeiPayloads, FillerUserDataAndTheirSizes) {
  EXPECT_EQ(round_trip_one(SEI_FILLER_PAYLOAD, FillerPayload{filled(600, 0xFF)}),
            FillerPayload{filled(600, 0xFF)});
  EXPECT_EQ(round_trip_one(SEI_FILLER_PAYLOAD, FillerPayload{filled(7, 0xFF)}, kSuffix),
            FillerPayload{filled(7, 0xFF)});

  UserDataRegisteredItuTT35 t35;
  t35.itu_t_t35_country_code = 0xFF;
  t35.itu_t_t35_country_code_extension_byte = 0xFE;
  t35.itu_t_t35_payload_byte = counting(40);
  EXPECT_EQ(round_trip_one(SEI_USER_DATA_REGISTERED_ITU_T_T35, t35), t35);
  UserDataRegisteredItuTT35 us;
  us.itu_t_t35_country_code = 0xB5;  // no extension byte, no payload byte
  EXPECT_EQ(round_trip_one(SEI_USER_DATA_REGISTERED_ITU_T_T35, us, kSuffix), us);

  UserDataUnregistered u;
  u.uuid_iso_iec_11578 = filled(16, 0xFF);
  EXPECT_EQ(round_trip_one(SEI_USER_DATA_UNREGISTERED, u, kSuffix), u);
}

TEST(SeiPayloads, FillerBytesOtherThanFFAreAnError) {
  SeiRbsp s;
  s.messages.push_back(message(SEI_FILLER_PAYLOAD, FillerPayload{owned({0xFF, 0x12, 0xFF})}));
  ASSERT_TRUE(finalize_sei_rbsp(s, kPrefix).ok());
  const ReadBack r = read(keep(write(s, kPrefix)), kPrefix);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.diags.count(Severity::error), 1u);
  EXPECT_EQ(r.diags.kept()[0].code, "filler-payload-byte");
}

TEST(SeiPayloads, RecoveryPointAndTimeCodeExtremes) {
  for (const int32_t afoc : {std::numeric_limits<int32_t>::max(), -2147483647, 0}) {
    RecoveryPoint rp;
    rp.recovery_afoc_cnt = afoc;
    rp.exact_match_flag = afoc > 0;
    rp.broken_link_flag = afoc < 0;
    EXPECT_EQ(round_trip_one(SEI_RECOVERY_POINT, rp), rp);
  }
  TimeCode full;
  full.tc_num_units_in_tick = 0xFFFFFFFFu;
  full.tc_time_scale = 0xFFFFFFFFu;
  full.tc_counting_type = 31;
  full.tc_full_timestamp_flag = true;
  full.tc_discontinuity_flag = true;
  full.tc_cnt_dropped_flag = true;
  full.tc_n_frames = 511;
  full.tc_seconds_value = 63;
  full.tc_minutes_value = 63;
  full.tc_hours_value = 31;
  full.tc_time_offset_length = 31;
  full.tc_time_offset_value = -(1 << 30);
  EXPECT_EQ(round_trip_one(SEI_TIME_CODE, full), full);
  TimeCode partial;  // seconds and minutes, no hours, an offset of one bit
  partial.tc_seconds_flag = true;
  partial.tc_seconds_value = 1;
  partial.tc_minutes_flag = true;
  partial.tc_minutes_value = 2;
  partial.tc_time_offset_length = 1;
  partial.tc_time_offset_value = -1;
  EXPECT_EQ(round_trip_one(SEI_TIME_CODE, partial), partial);
  TimeCode none;
  EXPECT_EQ(round_trip_one(SEI_TIME_CODE, none), none);
}

TEST(SeiPayloads, ManifestPrefixIndicationAndActiveSubBitstreams) {
  SeiManifest m;
  m.manifest_num_sei_msg_types = 3;
  m.manifest_sei_payload_type = {0, 19, 0xFFFF};
  m.manifest_sei_description = {0, 1, 0xFF};
  EXPECT_EQ(round_trip_one(SEI_MANIFEST, m), m);

  SeiPrefixIndication p;
  p.prefix_sei_payload_type = 0xFFFF;
  p.num_sei_prefix_indications_minus1 = 2;
  p.indications.resize(3);
  p.indications[0].num_bits_in_prefix_indication_minus1 = 12;  // 13 bits: 3 alignment bits
  p.indications[0].sei_prefix_data_bit.assign(13, 1);
  p.indications[1].num_bits_in_prefix_indication_minus1 = 0;
  p.indications[1].sei_prefix_data_bit = {0};
  p.indications[2].num_bits_in_prefix_indication_minus1 = 7;  // aligned: no alignment bit
  p.indications[2].sei_prefix_data_bit = {1, 0, 1, 0, 0, 1, 1, 0};
  EXPECT_EQ(round_trip_one(SEI_PREFIX_INDICATION, p), p);

  ActiveSubBitstreams a;
  a.asb_active_attributes_changes_flag = true;
  a.asb_active_maps_changes_flag = true;
  a.asb_auxiliary_sub_bitstreams_active_flag = true;
  a.asb_active_attribute_count_minus1 = 127;
  for (unsigned i = 0; i < 128; ++i)
    a.asb_active_attribute_idx.push_back(static_cast<uint8_t>(127 - i));
  a.asb_active_map_count_minus1 = 15;
  for (unsigned i = 0; i < 16; ++i) a.asb_active_map_idx.push_back(static_cast<uint8_t>(i));
  EXPECT_EQ(round_trip_one(SEI_ACTIVE_SUB_BITSTREAMS, a), a);
  ActiveSubBitstreams all;
  all.asb_active_attributes_changes_flag = true;
  all.asb_all_attributes_active_flag = true;
  all.asb_active_maps_changes_flag = true;
  all.asb_all_maps_active_flag = true;
  EXPECT_EQ(round_trip_one(SEI_ACTIVE_SUB_BITSTREAMS, all), all);
  ActiveSubBitstreams cancel;
  cancel.asb_active_sub_bitstreams_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_ACTIVE_SUB_BITSTREAMS, cancel), cancel);
}

TEST(SeiPayloads, ComponentCodecMappingStrings) {
  ComponentCodecMapping c;
  c.ccm_codec_mappings_count_minus1 = 2;
  c.ccm_codec_id = {0, 255, 7};
  c.ccm_codec_4cc = {"hvc1", "", "a string longer than four characters"};
  EXPECT_EQ(round_trip_one(SEI_COMPONENT_CODEC_MAPPING, c), c);
  ComponentCodecMapping cancel;
  cancel.ccm_component_codec_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_COMPONENT_CODEC_MAPPING, cancel), cancel);
}

TEST(SeiPayloads, StringWithoutItsNullByteFails) {
  ComponentCodecMapping c;
  c.ccm_codec_id = {1};
  c.ccm_codec_4cc = {"avc1"};
  SeiRbsp s;
  s.messages.push_back(message(SEI_COMPONENT_CODEC_MAPPING, c));
  ASSERT_TRUE(finalize_sei_rbsp(s, kPrefix).ok());
  std::vector<uint8_t> bytes = write(s, kPrefix);
  // 0B 08 | 1 + 8 + 8 bits, then "avc1\0" (40 bits), one bit, padding: 8 bytes. Keep six:
  // the string has no null byte before the end of the payload.
  ASSERT_EQ(bytes[1], 8u);
  bytes[1] = 6;
  bytes.erase(bytes.begin() + 2 + 6, bytes.begin() + 2 + 8);
  const ReadBack r = read(keep(bytes), kPrefix);
  ASSERT_FALSE(r.status.ok());
  EXPECT_NE(r.status.error().message.find("ccm_codec_4cc"), std::string::npos)
      << r.status.describe();
}

// -------------------------------------------------------------- volumetric annotation

SceneObjectInformation rich_scene_objects() {
  SceneObjectInformation s;
  s.soi_persistence_flag = true;
  s.soi_reset_flag = true;
  s.soi_num_object_updates = 3;
  s.soi_object_label_present_flag = true;
  s.soi_priority_present_flag = true;
  s.soi_object_hidden_present_flag = true;
  s.soi_object_dependency_present_flag = true;
  s.soi_visibility_cones_present_flag = true;
  s.soi_3d_bounding_box_present_flag = true;
  s.soi_collision_shape_present_flag = true;
  s.soi_point_style_present_flag = true;
  s.soi_material_id_present_flag = true;
  s.soi_extension_present_flag = true;
  s.soi_3d_bounding_box_scale_log2 = 31;
  s.soi_3d_bounding_box_precision_minus8 = 31;
  s.soi_log2_max_object_idx_updated_minus1 = 31;  // 32-bit object indices
  s.soi_log2_max_object_dependency_idx = 31;
  s.updates.resize(3);
  auto& a = s.updates[0];
  a.soi_object_idx = 0xFFFFFFFFu;
  a.soi_object_label_update_flag = true;
  a.soi_object_label_idx = 0xFFFFFFFEu;
  a.soi_priority_update_flag = true;
  a.soi_priority_value = 15;
  a.soi_object_hidden_flag = true;
  a.soi_object_dependency_update_flag = true;
  a.soi_object_num_dependencies = 15;
  for (uint32_t j = 0; j < 15; ++j) a.soi_object_dependency_idx.push_back(0x7FFFFFFFu - j);
  a.soi_visibility_cones_update_flag = true;
  a.soi_direction_x = std::numeric_limits<int16_t>::min();
  a.soi_direction_y = std::numeric_limits<int16_t>::max();
  a.soi_direction_z = -1;
  a.soi_angle = 0xFFFF;
  a.soi_3d_bounding_box_update_flag = true;
  a.soi_3d_bounding_box_x = 0xFFFFFFFEu;
  a.soi_3d_bounding_box_y = 1;
  a.soi_3d_bounding_box_z = 2;
  a.soi_3d_bounding_box_size_x = 3;
  a.soi_3d_bounding_box_size_y = 4;
  a.soi_3d_bounding_box_size_z = 0xFFFFFFFEu;
  a.soi_collision_shape_update_flag = true;
  a.soi_collision_shape_id = 0xFFFF;
  a.soi_point_style_update_flag = true;
  a.soi_point_shape_id = 0xFF;
  a.soi_point_size = 0xFFFF;
  a.soi_material_id_update_flag = true;
  a.soi_material_id = 0xFFFF;
  s.updates[1].soi_object_idx = 5;
  s.updates[1].soi_object_cancel_flag = true;
  s.updates[2].soi_object_idx = 0;  // every update flag 0
  return s;
}

TEST(SeiPayloads, SceneObjectInformation) {
  const auto rich = rich_scene_objects();
  EXPECT_EQ(round_trip_one(SEI_SCENE_OBJECT_INFORMATION, rich), rich);
  SceneObjectInformation simple;  // simple objects: the present flags are inferred to be 0
  simple.soi_num_object_updates = 2;
  simple.soi_simple_objects_flag = true;
  simple.soi_log2_max_object_idx_updated_minus1 = 0;
  simple.updates.resize(2);
  simple.updates[0].soi_object_idx = 1;
  simple.updates[1].soi_object_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_SCENE_OBJECT_INFORMATION, simple), simple);
  SceneObjectInformation none;
  EXPECT_EQ(round_trip_one(SEI_SCENE_OBJECT_INFORMATION, none), none);
}

TEST(SeiPayloads, ObjectLabelInformation) {
  ObjectLabelInformation o;
  o.oli_label_language_present_flag = true;
  o.oli_label_language = "en-GB";
  o.oli_num_label_updates = 3;
  o.updates.resize(3);
  o.updates[0].oli_label_idx = 0xFFFFFFFEu;
  o.updates[0].oli_label = "a label";
  o.updates[1].oli_label_idx = 1;
  o.updates[1].oli_label_cancel_flag = true;
  o.updates[2].oli_label_idx = 2;
  o.updates[2].oli_label = "";
  o.oli_persistence_flag = true;
  EXPECT_EQ(round_trip_one(SEI_OBJECT_LABEL_INFORMATION, o), o);
  ObjectLabelInformation plain;  // no language, no update
  EXPECT_EQ(round_trip_one(SEI_OBJECT_LABEL_INFORMATION, plain), plain);
  ObjectLabelInformation cancel;
  cancel.oli_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_OBJECT_LABEL_INFORMATION, cancel), cancel);
}

TEST(SeiPayloads, PatchAndVolumetricRectangleInformation) {
  PatchInformation p;
  p.pi_persistence_flag = true;
  p.pi_reset_flag = true;
  p.pi_num_tile_updates = 2;
  p.pi_log2_max_object_idx_tracked_minus1 = 31;
  p.pi_log2_max_patch_idx_updated_minus1 = 15;
  p.tiles.resize(2);
  p.tiles[0].pi_tile_id = 0xFFFFFFFEu;
  p.tiles[0].pi_num_patch_updates = 2;
  p.tiles[0].patches.resize(2);
  p.tiles[0].patches[0].pi_patch_idx = 0xFFFF;
  p.tiles[0].patches[0].pi_patch_number_of_objects_minus1 = 2;
  p.tiles[0].patches[0].pi_patch_object_idx = {0xFFFFFFFFu, 0, 7};
  p.tiles[0].patches[1].pi_patch_idx = 3;
  p.tiles[0].patches[1].pi_patch_cancel_flag = true;
  p.tiles[1].pi_tile_id = 0;
  p.tiles[1].pi_tile_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_PATCH_INFORMATION, p), p);
  EXPECT_EQ(round_trip_one(SEI_PATCH_INFORMATION, PatchInformation{}), PatchInformation{});

  VolumetricRectangleInformation r;
  r.vri_persistence_flag = true;
  r.vri_num_rectangles_updates = 3;
  r.vri_log2_max_object_idx_tracked_minus1 = 31;
  r.vri_log2_max_rectangle_idx_updated_minus1 = 15;
  r.updates.resize(3);
  r.updates[0].vri_rectangle_idx = 0xFFFF;
  r.updates[0].vri_bounding_box_update_flag = true;
  r.updates[0].vri_bounding_box_top = 0xFFFFFFFEu;
  r.updates[0].vri_bounding_box_left = 1;
  r.updates[0].vri_bounding_box_width = 2;
  r.updates[0].vri_bounding_box_height = 3;
  r.updates[0].vri_rectangle_number_of_objects_minus1 = 1;
  r.updates[0].vri_rectangle_object_idx = {0xFFFFFFFFu, 1};
  r.updates[1].vri_rectangle_idx = 1;
  r.updates[1].vri_rectangle_cancel_flag = true;
  r.updates[2].vri_rectangle_idx = 2;
  r.updates[2].vri_rectangle_object_idx = {0};
  EXPECT_EQ(round_trip_one(SEI_VOLUMETRIC_RECTANGLE_INFORMATION, r), r);
}

TEST(SeiPayloads, AtlasObjectInformation) {
  AtlasObjectInformation a;
  a.aoa_persistence_flag = true;
  a.aoa_reset_flag = true;
  a.aoa_num_atlases_minus1 = 2;
  a.aoa_num_updates = 2;
  a.aoa_log2_max_object_idx_tracked_minus1 = 31;
  a.aoa_atlas_id = {63, 0, 5};
  a.updates.resize(2);
  a.updates[0].aoa_object_idx = 0xFFFFFFFFu;
  a.updates[0].aoa_object_in_atlas_present_flag = {1, 0, 1};
  a.updates[1].aoa_object_idx = 0;
  a.updates[1].aoa_object_in_atlas_present_flag = {0, 0, 0};
  EXPECT_EQ(round_trip_one(SEI_ATLAS_OBJECT_INFORMATION, a), a);
  AtlasObjectInformation none;
  none.aoa_num_atlases_minus1 = 63;  // no update: nothing follows the count
  EXPECT_EQ(round_trip_one(SEI_ATLAS_OBJECT_INFORMATION, none), none);
}

// ------------------------------------------------------------------------- viewports

TEST(SeiPayloads, ViewportCameraParametersOfEveryCameraType) {
  for (uint8_t type = 0; type < 8; ++type) {
    ViewportCameraParameters c;
    c.vcp_camera_id = 1023;
    c.vcp_persistent_flag = true;
    c.vcp_camera_type = type;
    if (type == 0) {
      c.vcp_erp_horizontal_fov = 0xFFFFFFFFu;
      c.vcp_erp_vertical_fov = 1;
    } else if (type == 1) {
      c.vcp_perspective_aspect_ratio = sei_detail::float_bits(16.f / 9.f);
      c.vcp_perspective_horizontal_fov = 60u << 16;
    } else if (type == 2) {
      c.vcp_ortho_aspect_ratio = sei_detail::float_bits(1.f);
      c.vcp_ortho_horizontal_size = 0x7FC00001u;  // a NaN with a payload: kept as bits
    }
    c.vcp_clipping_near_plane = sei_detail::float_bits(0.01f);
    c.vcp_clipping_far_plane = sei_detail::float_bits(std::numeric_limits<float>::infinity());
    const auto back = round_trip_one(SEI_VIEWPORT_CAMERA_PARAMETERS, c);
    EXPECT_EQ(back, c) << "camera type " << int{type};
  }
  ViewportCameraParameters id0;  // camera id 0: nothing follows the cancel flag
  EXPECT_EQ(round_trip_one(SEI_VIEWPORT_CAMERA_PARAMETERS, id0), id0);
  ViewportCameraParameters cancel;
  cancel.vcp_camera_id = 3;
  cancel.vcp_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_VIEWPORT_CAMERA_PARAMETERS, cancel), cancel);
}

TEST(SeiPayloads, ViewportPosition) {
  ViewportPosition p;
  p.vp_viewport_id = 0xFFFFFFFEu;
  p.vp_camera_parameters_present_flag = true;
  p.vp_vcp_camera_id = 1023;
  p.vp_persistent_flag = true;
  p.vp_position = {sei_detail::float_bits(-1.5f), 0, 0xFFFFFFFFu};
  p.vp_rotation_qx = std::numeric_limits<int16_t>::min();
  p.vp_rotation_qy = std::numeric_limits<int16_t>::max();
  p.vp_rotation_qz = -16384;
  p.vp_left_view_flag = true;
  const auto back = round_trip_one(SEI_VIEWPORT_POSITION, p);
  EXPECT_EQ(back, p);
  EXPECT_EQ(sei_detail::as_float(back.vp_position[0]), -1.5f);
  ViewportPosition centre;
  centre.vp_center_view_flag = true;
  EXPECT_EQ(round_trip_one(SEI_VIEWPORT_POSITION, centre), centre);
  ViewportPosition cancel;
  cancel.vp_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_VIEWPORT_POSITION, cancel), cancel);
}

// ----------------------------------------------------------- decoded atlas information hash

DecodedAtlasInformationHash every_hash(uint8_t type) {
  DecodedAtlasInformationHash h;
  h.daih_persistence_flag = true;
  h.daih_hash_type = type;
  h.daih_decoded_high_level_hash_present_flag = true;
  h.daih_decoded_atlas_hash_present_flag = true;
  h.daih_decoded_atlas_b2p_hash_present_flag = true;
  h.daih_decoded_atlas_tiles_hash_present_flag = true;
  h.daih_decoded_atlas_tiles_b2p_hash_present_flag = true;
  for (uint8_t i = 0; i < 16; ++i) {
    h.high_level.daih_high_level_md5[i] = static_cast<uint8_t>(0xF0 + i);
    h.atlas.daih_atlas_md5[i] = static_cast<uint8_t>(i * 17);
    h.atlas_b2p.daih_atlas_b2p_md5[i] = static_cast<uint8_t>(255 - i);
  }
  h.high_level.daih_high_level_crc = 0xFFFF;
  h.atlas.daih_atlas_crc = 1;
  h.atlas_b2p.daih_atlas_b2p_crc = 0x8000;
  h.high_level.daih_high_level_checksum = 0xFFFFFFFFu;
  h.atlas.daih_atlas_checksum = 2;
  h.atlas_b2p.daih_atlas_b2p_checksum = 0x80000000u;
  h.daih_num_tiles_minus1 = 2;
  h.daih_tile_id_len_minus1 = 4;  // 5-bit tile ids: 15 bits, then the byte alignment
  h.daih_tile_id = {31, 0, 7};
  h.tiles.resize(3);
  h.tiles_b2p.resize(3);
  for (unsigned t = 0; t < 3; ++t) {
    h.tiles[t].daih_atlas_tile_md5.fill(static_cast<uint8_t>(t + 1));
    h.tiles[t].daih_atlas_tile_crc = static_cast<uint16_t>(0xFFFF - t);
    h.tiles[t].daih_atlas_tile_checksum = 0xFFFFFFFFu - t;
    h.tiles_b2p[t].daih_atlas_tile_b2p_md5.fill(static_cast<uint8_t>(0x80 + t));
    h.tiles_b2p[t].daih_atlas_tile_b2p_crc = static_cast<uint16_t>(t);
    h.tiles_b2p[t].daih_atlas_tile_b2p_checksum = t;
  }
  // Only the value of the hash type is coded; keep the others at 0 so that read == written.
  if (type != 0) {
    for (auto* a : {&h.high_level.daih_high_level_md5, &h.atlas.daih_atlas_md5,
                    &h.atlas_b2p.daih_atlas_b2p_md5})
      a->fill(0);
    for (auto& t : h.tiles) t.daih_atlas_tile_md5.fill(0);
    for (auto& t : h.tiles_b2p) t.daih_atlas_tile_b2p_md5.fill(0);
  }
  if (type != 1) {
    h.high_level.daih_high_level_crc = h.atlas.daih_atlas_crc = h.atlas_b2p.daih_atlas_b2p_crc = 0;
    for (auto& t : h.tiles) t.daih_atlas_tile_crc = 0;
    for (auto& t : h.tiles_b2p) t.daih_atlas_tile_b2p_crc = 0;
  }
  if (type != 2) {
    h.high_level.daih_high_level_checksum = h.atlas.daih_atlas_checksum = 0;
    h.atlas_b2p.daih_atlas_b2p_checksum = 0;
    for (auto& t : h.tiles) t.daih_atlas_tile_checksum = 0;
    for (auto& t : h.tiles_b2p) t.daih_atlas_tile_b2p_checksum = 0;
  }
  return h;
}

TEST(SeiPayloads, DecodedAtlasInformationHashOfEveryHashType) {
  for (uint8_t type = 0; type < 3; ++type) {
    const auto h = every_hash(type);
    EXPECT_EQ(round_trip_one(SEI_DECODED_ATLAS_INFORMATION_HASH, h, kSuffix), h)
        << "hash type " << int{type};
  }
  DecodedAtlasInformationHash b2p_tiles_only;
  b2p_tiles_only.daih_decoded_atlas_tiles_b2p_hash_present_flag = true;
  b2p_tiles_only.daih_tile_id_len_minus1 = 63;  // 64-bit tile ids
  b2p_tiles_only.daih_tile_id = {~uint64_t{0}};
  b2p_tiles_only.tiles_b2p.resize(1);
  b2p_tiles_only.tiles_b2p[0].daih_atlas_tile_b2p_md5.fill(0xAB);
  EXPECT_EQ(round_trip_one(SEI_DECODED_ATLAS_INFORMATION_HASH, b2p_tiles_only,
                           context(SeiContext::NAL_SUFFIX_NSEI)),
            b2p_tiles_only);
  DecodedAtlasInformationHash cancel;
  cancel.daih_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_DECODED_ATLAS_INFORMATION_HASH, cancel, kSuffix), cancel);
}

// ------------------------------------------------------------------------ V-PCC (Annex H)

TEST(SeiPayloads, AttributeTransformationParams) {
  AttributeTransformationParams a;
  a.atp_num_attribute_updates = 2;
  a.updates.resize(2);
  a.updates[0].atp_attribute_idx = 255;
  a.updates[0].atp_dimension_minus1 = 2;
  a.updates[0].dimensions.resize(3);
  a.updates[0].dimensions[0] = {true, true, 0xFFFFFFFFu, std::numeric_limits<int32_t>::min()};
  a.updates[0].dimensions[1] = {false, true, 0, std::numeric_limits<int32_t>::max()};
  a.updates[0].dimensions[2] = {true, false, 1u << 16, 0};
  a.updates[1].atp_attribute_idx = 0;
  a.updates[1].dimensions.resize(1);
  a.atp_persistence_flag = true;
  EXPECT_EQ(round_trip_one(SEI_ATTRIBUTE_TRANSFORMATION_PARAMS, a), a);
  AttributeTransformationParams cancel;
  cancel.atp_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_ATTRIBUTE_TRANSFORMATION_PARAMS, cancel), cancel);
}

TEST(SeiPayloads, OccupancyGeometryAndAttributeSmoothing) {
  OccupancySynthesis o;
  o.os_persistence_flag = true;
  o.os_reset_flag = true;
  o.os_instances_updated = 3;
  o.instances.resize(3);
  o.instances[0] = {255, false, 1, 3, 3, 7};
  o.instances[1] = {1, true, 0, 0, 0, 0};
  o.instances[2] = {2, false, 0xFFFFFFFEu, 0, 0, 0};  // another method: nothing follows
  EXPECT_EQ(round_trip_one(SEI_OCCUPANCY_SYNTHESIS, o), o);

  GeometrySmoothing g;
  g.gs_persistence_flag = true;
  g.gs_instances_updated = 2;
  g.instances.resize(2);
  g.instances[0] = {0, false, 1, true, 127, 255};
  g.instances[1] = {255, true, 0, false, 0, 0};
  EXPECT_EQ(round_trip_one(SEI_GEOMETRY_SMOOTHING, g), g);

  AttributeSmoothing a;
  a.as_reset_flag = true;
  a.as_num_attributes_updated = 2;
  a.updates.resize(2);
  a.updates[0].as_attribute_idx = 127;
  a.updates[0].as_instances_updated = 2;
  a.updates[0].instances.resize(2);
  a.updates[0].instances[0] = {255, false, 2, true, 31, 255, 254, 253};
  a.updates[0].instances[1] = {0, true, 0, false, 0, 0, 0, 0};
  a.updates[1].as_attribute_idx = 0;
  a.updates[1].as_attribute_smoothing_cancel_flag = true;
  EXPECT_EQ(round_trip_one(SEI_ATTRIBUTE_SMOOTHING, a), a);
}

TEST(SeiPayloads, VpccRegisteredSubTypesAreKeptAsBytes) {
  VpccRegisteredSei v;
  v.vpcc_payload_type_byte = {0xFF, 0x2D};
  v.vpccPayloadType = 300;
  v.reserved_sei_message_payload_byte = counting(5);
  EXPECT_EQ(round_trip_one(SEI_VPCC_REGISTERED, v), v);
  EXPECT_EQ(round_trip_one(SEI_VPCC_REGISTERED, v, kSuffix), v);
}

// ---------------------------------------------------------------------- V-DMC registered

VdmcRegisteredSei vdmc(uint64_t type, VdmcSeiPayload payload) {
  VdmcRegisteredSei v;
  v.vdmc_payload_type_byte = sei_detail::ff_code(type);
  v.vdmcPayloadType = type;
  v.payload = std::move(payload);
  return v;
}

TEST(SeiVdmc, ZipperingDistancesPerSubmeshAndPerPair) {
  Zippering z;
  z.zp_persistence_flag = true;
  z.zp_instances_updated = 4;
  z.instances.resize(4);
  auto& per_submesh = z.instances[0];
  per_submesh.zp_instance_index = 255;
  per_submesh.zp_method_type = 1;
  per_submesh.zp_max_match_distance = 0xFFFFFFFEu;  // 32-bit distances
  per_submesh.zp_send_distance_per_submesh = true;
  per_submesh.zp_number_of_submeshes_minus1 = 2;
  per_submesh.submeshes.resize(3);
  per_submesh.submeshes[0].zp_max_match_distance_per_submesh = 0xFFFFFFFFu;
  per_submesh.submeshes[0].zp_send_distance_per_border_point = true;
  per_submesh.submeshes[0].zp_number_of_border_points = 3;
  per_submesh.submeshes[0].zp_distance_per_border_point = {0xFFFFFFFFu, 0, 5};
  per_submesh.submeshes[1].zp_max_match_distance_per_submesh = 4;  // no distance per point
  per_submesh.submeshes[2].zp_max_match_distance_per_submesh = 0;
  auto& pairs = z.instances[1];
  pairs.zp_instance_index = 1;
  pairs.zp_method_type = 1;
  pairs.zp_max_match_distance = 6;
  pairs.zp_send_distance_per_submesh_pair = true;
  pairs.zp_number_of_submeshes_minus1 = 3;
  pairs.submeshes.resize(4);
  pairs.submeshes[0].zp_max_match_distance_per_submesh_pair = {6, 5, 4};
  pairs.submeshes[1].zp_max_match_distance_per_submesh_pair = {3, 2};
  pairs.submeshes[2].zp_max_match_distance_per_submesh_pair = {1};
  auto& linear = z.instances[2];
  linear.zp_instance_index = 2;
  linear.zp_method_type = 1;
  linear.zp_max_match_distance = 1;
  linear.zp_send_distance_per_submesh_pair = true;
  linear.zp_linear_segmentation_flag = true;
  linear.zp_number_of_submeshes_minus1 = 2;
  linear.submeshes.resize(3);
  linear.submeshes[0].zp_max_match_distance_per_submesh_pair = {1};
  linear.submeshes[1].zp_max_match_distance_per_submesh_pair = {0};
  z.instances[3].zp_instance_index = 3;
  z.instances[3].zp_instance_cancel_flag = true;
  const auto v = vdmc(VDMC_SEI_ZIPPERING, z);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v, kSuffix), v);
}

// Three submeshes; point 0 of submesh 0 matches point 1 of submesh 2, which is then not
// signalled again; the others are unmatched (submesh index 3) or match an earlier submesh.
ZipperingInstance matches(bool delta) {
  ZipperingInstance n;
  n.zp_instance_index = 7;
  n.zp_method_type = 2;
  n.zp_method_for_unmatched_lods = 0xFFFFFFFEu;
  n.zp_number_of_submeshes_minus1 = 2;
  n.zp_delta_flag = delta;
  n.submeshes.resize(3);
  const std::vector<uint32_t> points = {2, 1, 3};
  for (size_t p = 0; p < 3; ++p) {
    n.submeshes[p].zp_number_of_border_points = points[p];
    n.submeshes[p].border_points.resize(points[p]);
  }
  auto set = [&](size_t p, size_t b, uint32_t submesh, uint32_t border) {
    n.submeshes[p].border_points[b].zp_border_point_match_submesh_index = submesh;
    n.submeshes[p].border_points[b].zp_border_point_match_border_index = border;
  };
  set(0, 0, 2, 1);  // marks submesh 2, point 1
  set(0, 1, 3, 0);  // unmatched
  set(1, 0, 0, 1);  // an earlier submesh: marks nothing
  set(2, 0, 3, 0);
  set(2, 2, 1, 0);
  if (delta) {
    // Deltas from the previous signalled point of the same submesh (starting at 0, 0).
    auto d = [&](size_t p, size_t b, int32_t ds, int32_t db) {
      n.submeshes[p].border_points[b].zp_border_point_match_submesh_index_delta = ds;
      n.submeshes[p].border_points[b].zp_border_point_match_border_index_delta = db;
    };
    d(0, 0, 2, 1);
    d(0, 1, 1, 0);  // submesh 3 = unmatched: no border index delta
    d(1, 0, 0, 1);
    d(2, 0, 3, 0);
    d(2, 2, -2, 0);
  }
  return n;
}

TEST(SeiVdmc, ZipperingMatchesSkipPointsMatchedFromAnEarlierSubmesh) {
  for (const bool delta : {false, true}) {
    Zippering z;
    z.zp_instances_updated = 1;
    z.instances = {matches(delta)};
    const auto v = vdmc(VDMC_SEI_ZIPPERING, z);
    const auto back = round_trip_one(SEI_VDMC_REGISTERED, v);
    EXPECT_EQ(back, v) << (delta ? "delta" : "index") << " coding";
  }
}

TEST(SeiVdmc, ZipperingMatchOfNoSubmeshFailsAtItsIndex) {
  BitWriter p;    // the payload of a V-DMC registered SEI message
  p.write(0, 8);  // vdmc_payload_type_byte: zippering
  p.write(0, 2);  // zp_persistence_flag, zp_reset_flag
  p.write(1, 8);  // zp_instances_updated
  p.write(0, 8);  // zp_instance_index
  p.write(0, 1);  // zp_instance_cancel_flag
  p.write_ue(2);  // zp_method_type
  p.write_ue(0);  // zp_method_for_unmatched_lods
  p.write(1, 6);  // zp_number_of_submeshes_minus1: 2 submeshes, 2-bit indices
  p.write(0, 1);  // zp_delta_flag
  p.write_ue(1);  // zp_number_of_border_points[0][0]
  p.write_ue(0);  // zp_number_of_border_points[0][1]
  const uint64_t at = p.position();
  p.write(3, 2);  // submesh index 3: neither a submesh nor "unmatched" (2)
  p.write(1, 1);
  std::vector<uint8_t> bytes = {0xC0, 0};
  const auto payload = p.take();
  bytes[1] = static_cast<uint8_t>(payload.size());
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  bytes.push_back(0x80);
  const ReadBack r = read(keep(bytes), kPrefix);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.error().bit, 16 + at) << r.status.describe();
  EXPECT_NE(r.status.error().message.find("names no submesh"), std::string::npos);

  // The writer checks the same: a match into a submesh without border points.
  Zippering z;
  z.zp_instances_updated = 1;
  z.instances.resize(1);
  auto& n = z.instances[0];
  n.zp_method_type = 2;
  n.zp_number_of_submeshes_minus1 = 1;
  n.submeshes.resize(2);
  n.submeshes[0].zp_number_of_border_points = 1;
  n.submeshes[0].border_points.resize(1);
  n.submeshes[0].border_points[0].zp_border_point_match_submesh_index = 1;
  SeiRbsp s;
  s.messages.push_back(message(SEI_VDMC_REGISTERED, vdmc(VDMC_SEI_ZIPPERING, z)));
  const Status f = finalize_sei_rbsp(s, kPrefix);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("without border points"), std::string::npos);
}

TEST(SeiVdmc, ZipperingCracks) {
  Zippering z;
  z.zp_reset_flag = true;
  z.zp_instances_updated = 1;
  z.instances.resize(1);
  auto& n = z.instances[0];
  n.zp_method_type = 3;
  n.zp_number_of_submeshes_minus1 = 63;
  n.submeshes.resize(64);
  n.submeshes[0].zp_crack_count_per_submesh = 2;
  n.submeshes[0].zp_boundary_index = {{0xFFFFFFFEu, 0, 1}, {2, 3, 4}};
  n.submeshes[63].zp_crack_count_per_submesh = 1;
  n.submeshes[63].zp_boundary_index = {{5, 6, 7}};
  const auto v = vdmc(VDMC_SEI_ZIPPERING, z);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
}

TEST(SeiVdmc, SubmeshSoiRelationshipAndDistortionIndication) {
  SubmeshSoiRelationshipIndication r;
  r.persistence_association_flag = true;
  r.number_of_active_scene_objects = 3;  // 2-bit object indices
  r.submesh_id_length_minus1 = 63;       // 64-bit submesh ids
  r.objects.resize(3);
  r.objects[0].soi_object_idx = 3;
  r.objects[0].number_of_submesh_included = 2;
  r.objects[0].submesh_id = {~uint64_t{0}, 0};
  r.objects[0].completely_included = {1, 0};
  r.objects[2].soi_object_idx = 1;
  auto v = vdmc(VDMC_SEI_SUBMESH_SOI_RELATIONSHIP_INDICATION, r);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
  SubmeshSoiRelationshipIndication one;  // one object: 0-bit object index
  one.number_of_active_scene_objects = 1;
  one.objects.resize(1);
  v = vdmc(VDMC_SEI_SUBMESH_SOI_RELATIONSHIP_INDICATION, one);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);

  SubmeshDistortionIndication d;
  d.number_of_submesh_indicated_minus1 = 1;
  d.submesh_id_length_minus1 = 5;
  d.submeshes.resize(2);
  d.submeshes[0].submesh_id = 63;
  d.submeshes[0].number_of_vertices_of_original_submesh = 0xFFFFFFFEu;
  d.submeshes[0].subdivision_iteration_count = 7;
  d.submeshes[0].number_of_distortion_indicated_minus1 = 1;
  d.submeshes[0].metrics.resize(2);
  d.submeshes[0].metrics[0] = {255, {1, 2, 3, 4, 5, 6, 0xFFFFFFFEu}};
  d.submeshes[0].metrics[1] = {0, {0, 0, 0, 0, 0, 0, 0}};
  d.submeshes[1].metrics.resize(1);  // no subdivision: no distortion value
  v = vdmc(VDMC_SEI_SUBMESH_DISTORTION_INDICATION, d);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
}

TEST(SeiVdmc, LodAndAttributeExtractionInformation) {
  for (uint8_t type = 0; type < 4; ++type) {
    LodExtractionInformation l;
    l.lei_extractable_unit_type_idx = type;
    l.lei_number_of_submesh_minus1 = 1;
    l.submeshes.resize(2);
    l.submeshes[0].lei_submesh_id = 0xFFFFFFFEu;
    l.submeshes[0].lei_subdivision_iteration_count = 7;
    l.submeshes[1].lei_subdivision_iteration_count = 0;
    for (auto& s : l.submeshes) {
      const size_t lods = s.lei_subdivision_iteration_count + 1u;
      if (type == 0) s.lei_mcts_idx.assign(lods, 9);
      if (type == 1) s.lei_subpicture_idx.assign(lods, 0xFFFFFFFEu);
    }
    const auto v = vdmc(VDMC_SEI_LOD_EXTRACTION_INFORMATION, l);
    EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v) << "unit type " << int{type};
  }
  for (uint8_t type = 0; type < 3; ++type) {
    AttributeExtractionInformation a;
    a.aei_extractable_unit_type_idx = type;
    a.aei_number_of_submesh_minus1 = 1;
    a.aei_attribute_count = 3;
    a.submeshes.resize(2);
    for (auto& s : a.submeshes) {
      s.aei_submesh_id = 4;
      s.aei_extraction_info_present_flag = {1, 0, 1};
      if (type == 0) s.aei_mcts_idx = {1, 0, 0xFFFFFFFEu};
      if (type == 1) s.aei_subpicture_idx = {2, 0, 3};
    }
    const auto v = vdmc(VDMC_SEI_ATTRIBUTE_EXTRACTION_INFORMATION, a);
    EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v) << "unit type " << int{type};
  }
  AttributeExtractionInformation cancel;
  cancel.aei_cancel_flag = true;
  const auto v = vdmc(VDMC_SEI_ATTRIBUTE_EXTRACTION_INFORMATION, cancel);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
}

TEST(SeiVdmc, TileSubmeshMapping) {
  TileSubmeshMapping t;
  t.tsm_persistence_mapping_flag = true;
  t.tsm_number_tiles_minus1 = 3;
  t.tsm_tile_id_length_minus1 = 63;
  t.tsm_codec_tile_signal_flag = true;
  t.tsm_geo_codec_tile_alignment_flag = false;
  t.tsm_attr_codec_tile_alignment_flag = true;
  t.tiles.resize(4);
  // A geometry tile with its own codec tiles, then attribute tiles in order: the second and
  // third carry the reset flag (the first attribute tile does not).
  t.tiles[0].tsm_tile_id = ~uint64_t{0};
  t.tiles[0].tsm_num_submeshes_minus1 = 63;
  t.tiles[0].tsm_submesh_id_length_minus1 = 5;
  for (uint64_t j = 0; j < 64; ++j) t.tiles[0].tsm_submesh_id.push_back(63 - j);
  t.tiles[0].tsm_num_codec_tiles_in_tile_minus1 = 1;
  t.tiles[0].tsm_codec_tile_idx = {0xFFFFFFFEu, 0};
  for (size_t i = 1; i < 4; ++i) {
    t.tiles[i].tsm_tile_id = i;
    t.tiles[i].tsm_tile_type_flag = true;
    t.tiles[i].tsm_submesh_id = {0};
  }
  t.tiles[2].tsm_codec_tile_idx_reset_flag = true;
  auto v = vdmc(VDMC_SEI_TILE_SUBMESH_MAPPING, t);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
  TileSubmeshMapping plain;  // no codec tile signalling
  plain.tiles.resize(1);
  plain.tiles[0].tsm_submesh_id = {1};
  v = vdmc(VDMC_SEI_TILE_SUBMESH_MAPPING, plain);
  EXPECT_EQ(round_trip_one(SEI_VDMC_REGISTERED, v), v);
}

TEST(SeiVdmc, ReservedSubTypeIsKeptAsBytesWithItsDiagnostic) {
  for (const uint64_t type : {uint64_t{6}, uint64_t{255}, uint64_t{1000}}) {
    const auto v = vdmc(type, ReservedSeiMessage{counting(9)});
    SeiRbsp s;
    s.messages.push_back(message(SEI_VDMC_REGISTERED, v));
    const SeiRbsp back = round_trip(s, kPrefix);
    const auto& x = std::get<VdmcRegisteredSei>(back.messages[0].payload.data);
    EXPECT_EQ(x.vdmcPayloadType, type);
    EXPECT_EQ(x.vdmc_payload_type_byte.size(), 1 + type / 255);
    const ReadBack r = read(keep(write(back, kPrefix)), kPrefix);
    ASSERT_EQ(r.diags.count(Severity::info), 1u) << listed(r.diags);
    EXPECT_EQ(r.diags.kept()[0].code, "sei-payload-not-parsed");
  }
}

// --------------------------------------------------------- payloads kept as bytes

TEST(SeiBytes, UnknownAndMivPayloadsAreKeptAsBytesWithAnInfoDiagnostic) {
  for (const uint64_t type :
       {uint64_t{20}, uint64_t{77}, uint64_t{130}, uint64_t{135}, uint64_t{193}, uint64_t{1000}}) {
    SeiRbsp s;
    s.messages.push_back(message(type, ReservedSeiMessage{counting(33)}));
    const SeiRbsp back = round_trip(s, kPrefix);
    const auto& x = std::get<ReservedSeiMessage>(back.messages[0].payload.data);
    EXPECT_EQ(x.reserved_sei_message_payload_byte, counting(33));
    const ReadBack r = read(keep(write(back, kPrefix)), kPrefix);
    ASSERT_EQ(r.diags.total(), 1u) << listed(r.diags);
    EXPECT_EQ(r.diags.kept()[0].severity, Severity::info);
    EXPECT_EQ(r.diags.kept()[0].code, "sei-payload-not-parsed");
    EXPECT_NE(r.diags.kept()[0].message.find(std::to_string(type)), std::string::npos);
  }
}

TEST(SeiBytes, APayloadOfTheOtherNalKindIsKeptAsBytesWithAWarning) {
  const struct {
    uint64_t type;
    SeiContext ctx;
  } cases[] = {{SEI_DECODED_ATLAS_INFORMATION_HASH, kPrefix},
               {SEI_RECOVERY_POINT, kSuffix},
               {SEI_BUFFERING_PERIOD, context(SeiContext::NAL_SUFFIX_NSEI)}};
  for (const auto& c : cases) {
    SeiRbsp s;
    s.messages.push_back(message(c.type, ReservedSeiMessage{counting(4)}));
    const SeiRbsp back = round_trip(s, c.ctx);
    const ReadBack r = read(keep(write(back, c.ctx)), c.ctx);
    ASSERT_EQ(r.diags.count(Severity::warning), 1u) << listed(r.diags);
    EXPECT_EQ(r.diags.kept()[0].code, "sei-payload-wrong-nal-type");
  }
}

// ------------------------------------------------------------------- truncated input

std::vector<uint8_t> written_message(uint64_t type, SeiPayloadData d) {
  SeiRbsp s;
  s.messages.push_back(message(type, std::move(d)));
  EXPECT_TRUE(finalize_sei_rbsp(s, kPrefix).ok());
  return write(s, kPrefix);
}

TEST(SeiErrors, TruncatedPayloadFailsAtItsFirstMissingElement) {
  TimeCode tc;
  tc.tc_full_timestamp_flag = true;
  std::vector<uint8_t> bytes = written_message(SEI_TIME_CODE, tc);
  ASSERT_EQ(bytes[0], SEI_TIME_CODE);
  // Five bytes of payload: tc_num_units_in_tick fits, tc_time_scale (from payload bit 32) does
  // not. The payload starts at bit 16, after its type and size bytes.
  bytes[1] = 5;
  const ReadBack r = read(keep(bytes), kPrefix);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.error().bit, 16u + 32u) << r.status.describe();
  EXPECT_NE(r.status.error().message.find("tc_time_scale"), std::string::npos)
      << r.status.describe();
  EXPECT_NE(r.status.error().path.find("time_code"), std::string::npos);

  std::vector<uint8_t> empty = written_message(SEI_RECOVERY_POINT, RecoveryPoint{});
  empty[1] = 0;  // a recovery point of zero bytes
  const ReadBack e = read(keep(empty), kPrefix);
  ASSERT_FALSE(e.status.ok());
  EXPECT_EQ(e.status.error().bit, 16u);
  EXPECT_NE(e.status.error().message.find("recovery_afoc_cnt"), std::string::npos)
      << e.status.describe();
}

TEST(SeiErrors, PayloadSizePastTheEndOfTheRbspNamesTypeAndSize) {
  std::vector<uint8_t> bytes = written_message(SEI_RECOVERY_POINT, RecoveryPoint{});
  bytes[1] = 200;
  const ReadBack r = read(keep(bytes), kPrefix);
  ASSERT_FALSE(r.status.ok());
  const std::string m = r.status.error().message;
  EXPECT_EQ(r.status.error().bit, 16u) << r.status.describe();
  EXPECT_NE(m.find("payloadType 5"), std::string::npos) << m;
  EXPECT_NE(m.find("recovery_point"), std::string::npos) << m;
  EXPECT_NE(m.find("200 bytes"), std::string::npos) << m;

  // The same with a two-byte size field (0xFF 0x2D: 300 bytes) after a 0xFF-extended type.
  std::vector<uint8_t> big = written_message(300, ReservedSeiMessage{counting(2)});
  ASSERT_EQ(big[0], 0xFF);
  big[2] = 0xFF;
  big.insert(big.begin() + 3, 0x2D);
  const ReadBack b = read(keep(big), kPrefix);
  ASSERT_FALSE(b.status.ok());
  EXPECT_EQ(b.status.error().bit, 32u) << b.status.describe();
  EXPECT_NE(b.status.error().message.find("300 bytes"), std::string::npos) << b.status.describe();
}

TEST(SeiErrors, TruncatedSizeFieldAndTrailingDataInAPayload) {
  const std::vector<uint8_t> cut = {0x05, 0xFF};  // the size goes on past the end
  const ReadBack r = read(keep(cut), kPrefix);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.error().bit, 16u);
  EXPECT_NE(r.status.error().message.find("sm_payload_size_byte"), std::string::npos);

  // A recovery point of two bytes whose second byte is zero: the payload bit equal to one is
  // in the first, and a whole byte is left over: an error diagnostic, parsing goes on.
  const std::vector<uint8_t> extra = {0x05, 0x02, 0xF0, 0x00, 0x80};
  const ReadBack t = read(keep(extra), kPrefix);
  ASSERT_TRUE(t.status.ok()) << t.status.describe();
  ASSERT_EQ(t.diags.count(Severity::error), 1u) << listed(t.diags);
  EXPECT_EQ(t.diags.kept()[0].code, "trailing-data");
}

TEST(SeiErrors, WriterRejectsInconsistentStructures) {
  SeiRbsp s;
  s.messages.push_back(message(SEI_RECOVERY_POINT, RecoveryPoint{}));
  ASSERT_TRUE(finalize_sei_rbsp(s, kPrefix).ok());
  SeiRbsp wrong_type = s;
  wrong_type.messages[0].payload.data = TimeCode{};
  BitWriter bw;
  Writer w(&bw);
  EXPECT_FALSE(sei_rbsp(w, wrong_type, kPrefix).ok());
  SeiRbsp wrong_size = s;
  wrong_size.messages[0].sm_payload_size_byte = {7};
  wrong_size.messages[0].payloadSize = 7;
  BitWriter bw2;
  Writer w2(&bw2);
  EXPECT_FALSE(sei_rbsp(w2, wrong_size, kPrefix).ok());
  SeiRbsp wrong_more = s;
  wrong_more.messages[0].more_rbsp_data = true;
  BitWriter bw3;
  Writer w3(&bw3);
  EXPECT_FALSE(sei_rbsp(w3, wrong_more, kPrefix).ok());
}

// Random payloads of every listed type: no crash, and whatever parses with no error diagnostic
// rewrites to the same bytes.
TEST(SeiErrors, RandomPayloadsParseOrFailCleanly) {
  const std::vector<uint64_t> types = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12,  13,
                                       14, 15, 16, 17, 18, 19, 64, 65, 66, 67, 68, 77, 130, 192};
  SeiHrdContext hrd;
  hrd.CabDabDelaysPresentFlag = true;
  hrd.bp_max_sub_layers_minus1 = 2;
  hrd.bp_au_cab_removal_delay_length_minus1 = 5;
  uint64_t state = 0x9E3779B97F4A7C15u;
  auto next = [&state]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  size_t parsed = 0;
  size_t exact = 0;
  for (int round = 0; round < 20000; ++round) {
    const uint64_t type = types[next() % types.size()];
    const size_t size = next() % 48;
    std::vector<uint8_t> bytes = sei_detail::ff_code(type);
    bytes.push_back(static_cast<uint8_t>(size));
    if (type == SEI_VDMC_REGISTERED) bytes.push_back(static_cast<uint8_t>(next() % 7));
    while (bytes.size() < size + 2 + (type > 254 ? 1 : 0))
      bytes.push_back(static_cast<uint8_t>(next()));
    bytes.push_back(0x80);
    const SeiContext ctx =
        context(next() % 2 ? SeiContext::NAL_PREFIX_NSEI : SeiContext::NAL_SUFFIX_NSEI,
                next() % 2 ? &hrd : nullptr);
    const ReadBack r = read(keep(bytes), ctx);
    if (!r.status.ok()) continue;
    ++parsed;
    if (r.diags.count(Severity::error) > 0 || r.bits_left > 0) continue;
    ++exact;
    BitWriter bw;
    Writer w(&bw);
    const Status st = sei_rbsp(w, r.rbsp, ctx);
    ASSERT_TRUE(st.ok()) << "payloadType " << type << ": " << st.describe();
    ASSERT_EQ(bw.take(), bytes) << "payloadType " << type;
  }
  EXPECT_GT(parsed, 1000u);
  EXPECT_GT(exact, 500u);
}

// --------------------------------------------------------------------- real streams

// Every SEI NAL unit of the atlas sub-bitstreams of the external streams: parsed with no error
// and rewritten byte for byte. The V-DMC test streams carry none (their traces show no SEI).
TEST(SeiStreams, EverySeiNalUnitParsesAndRewrites) {
  V3C_REQUIRE_STREAMS();
  std::map<std::string, std::map<uint64_t, size_t>> found;    // stream -> payloadType -> count
  std::map<std::pair<unsigned, unsigned>, size_t> nal_types;  // (V3C unit type, NAL type)
  size_t nal_units = 0;
  for (const auto& path : test::all_v3c_streams()) {
    const auto data = test::read_file(path);
    StreamParser parser(data, ParseOptions{Depth::nal});
    ASSERT_TRUE(parser.read_header().ok()) << path;
    SampleStreamV3cUnit unit;
    Status st;
    while (parser.next(unit, st)) {
      ASSERT_TRUE(st.ok()) << st.describe();
      const unsigned unit_type = unit.unit.header.vuh_unit_type;
      for (const auto& nal : unit.unit.nal_stream.nal_units)
        ++nal_types[{unit_type, nal.header.nal_unit_type}];
      if (unit_type != V3C_AD && unit_type != V3C_CAD) continue;
      for (const auto& nal : unit.unit.nal_stream.nal_units) {
        const unsigned type = nal.header.nal_unit_type;
        if (type < SeiContext::NAL_PREFIX_NSEI || type > SeiContext::NAL_SUFFIX_ESEI) continue;
        ++nal_units;
        const SeiContext ctx = context(static_cast<uint8_t>(type));
        const Rbsp rbsp = extract_rbsp(nal.payload.view(), 0);
        BitReader br(rbsp.bytes);
        DiagnosticCollector diags;
        Reader r(br, rbsp.map, &diags);
        SeiRbsp sei;
        const Status s = sei_rbsp(r, sei, ctx);
        ASSERT_TRUE(s.ok()) << path << ": " << s.describe();
        EXPECT_EQ(diags.count(Severity::error), 0u) << listed(diags);
        EXPECT_EQ(write(sei, ctx), rbsp.bytes) << path;
        for (const auto& m : sei.messages) ++found[path.filename().string()][m.payloadType];
      }
    }
  }
  for (const auto& [stream, types] : found)
    for (const auto& [type, count] : types) {
      const char* name = names::sei_payload_type(type);
      std::cout << "[ SEI      ] " << stream << ": payloadType " << type << " ("
                << (name ? name : "reserved") << ") x" << count << "\n";
    }
  for (const auto& [types, count] : nal_types) {
    const char* unit = names::v3c_unit_type(types.first);
    const char* name = nal_unit_type_names(types.first)(types.second);
    std::cout << "[ SEI      ] " << (unit ? unit : "?") << " NAL units of type " << types.second
              << " (" << (name ? name : "?") << "): " << count << "\n";
  }
  std::cout << "[ SEI      ] " << nal_units << " SEI NAL units in "
            << test::all_v3c_streams().size() << " streams\n";
  RecordProperty("sei_nal_units", static_cast<int>(nal_units));
}

}  // namespace
}  // namespace v3c
