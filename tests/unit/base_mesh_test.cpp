// The base-mesh sub-bitstream (ISO/IEC 23090-29 Annex H): hand-built structures with every
// optional part through Writer, Reader and Writer again in a V3C_BMD unit, and bad input.
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/parameter_set_store.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {
namespace {

BaseMeshSequenceParameterSet full_sps() {
  BaseMeshSequenceParameterSet s;
  s.bmsps_sequence_parameter_set_id = 15;
  s.bmsps_max_sub_layers_minus1 = 2;
  s.bmsps_temporal_id_nesting_flag = true;
  auto& p = s.ptl;
  p.bmptl_tier_flag = true;
  p.bmptl_profile_idc = 127;
  p.bmptl_level_idc = 255;
  p.sub_layers.resize(3);
  p.sub_layers[0].bmptl_sub_layer_profile_present_flag = true;
  p.sub_layers[0].bmptl_sub_layer_tier_flag = true;
  p.sub_layers[0].bmptl_sub_layer_profile_idc = 99;
  p.sub_layers[1].bmptl_sub_layer_level_present_flag = true;
  p.sub_layers[1].bmptl_sub_layer_level_idc = 200;
  p.bmptl_num_sub_profiles = 2;
  p.bmptl_extended_sub_profile_flag = true;
  p.bmptl_sub_profile_idc = {~uint64_t{0}, 1};
  p.bmptl_toolset_constraints_present_flag = true;
  p.bmptc.bmptc_one_mesh_frame_only_flag = true;
  p.bmptc.bmptc_no_temporal_scalability_flag = true;
  p.bmptc.bmptc_num_reserved_constraint_bytes = 2;
  p.bmptc.bmptc_reserved_constraint_byte = {0, 255};
  s.bmsps_intra_mesh_codec_id = 200;  // no codec of that id: the payload stays bytes
  s.bmsps_inter_mesh_codec_id = 255;
  s.bmsps_geometry_3d_bit_depth_minus1 = 31;
  s.bmsps_geometry_msb_align_flag = true;
  s.bmsps_mesh_attribute_count = 2;
  s.attributes.resize(2);
  s.attributes[0] = {127, 5, 63, 31, true};
  s.attributes[1] = {0, 15, 0, 0, false};
  s.bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 = 12;
  s.bmsps_sub_layer_ordering_info_present_flag = true;
  s.sub_layer_ordering = {{0, 0, 0}, {5, 5, 1}, {1u << 20, 3, 1u << 30}};
  s.bmsps_long_term_ref_mesh_frames_flag = true;
  s.bmsps_num_ref_mesh_frame_lists_in_bmsps = 2;
  s.ref_lists.resize(2);
  s.ref_lists[0].num_ref_entries = 3;
  s.ref_lists[0].st_ref_mesh_frame_flag = {1, 0, 1};
  s.ref_lists[0].abs_delta_mfoc_st = {0, 0, 9};
  s.ref_lists[0].strmf_entry_sign_flag = {1, 0, 0};
  s.ref_lists[0].mfoc_lsb_lt = {0, 65535, 0};
  s.ref_lists[1].num_ref_entries = 0;
  s.bmsps_inter_mesh_max_num_neighbours_minus1 = 7;
  s.bmsps_codec_specific_parameters_present_flag = true;
  s.bmsps_mesh_codec_prefix_length_minus1 = 2;
  s.bmsps_mesh_codec_prefix_data = {0, 0, 1};  // needs emulation prevention
  s.bmsps_motion_codec_specific_parameters_present_flag = true;
  s.bmsps_motion_codec_prefix_length_minus1 = 0;
  s.bmsps_motion_codec_prefix_data = {0xAB};
  s.bmsps_vui_parameters_present_flag = true;
  auto& vui = s.vui;
  vui.bmvui_timing_info_present_flag = true;
  vui.bmvui_num_units_in_tick = 1001;
  vui.bmvui_time_scale = 0xFFFFFFFF;
  vui.bmvui_mfoc_proportional_to_timing_flag = true;
  vui.bmvui_num_ticks_mfoc_diff_one_minus1 = 4;
  vui.bmvui_hrd_parameters_present_flag = true;
  auto& h = vui.hrd;
  h.bm_nal_parameters_present_flag = true;
  h.bm_cl_parameters_present_flag = true;
  h.submesh_hrd_parameters_present_flag = true;
  h.bm_tick_divisor_minus2 = 255;
  h.du_cbmb_removal_delay_increment_length_minus1 = 31;
  h.submesh_cbmb_params_in_bm_timing_sei_flag = true;
  h.dbmb_output_du_delay_length_minus1 = 17;
  h.bm_bit_rate_scale = 15;
  h.cbmb_size_scale = 3;
  h.cbmb_size_du_scale = 9;
  h.initial_cbmb_removal_delay_length_minus1 = 23;
  h.au_cbmb_removal_delay_length_minus1 = 1;
  h.dbmb_output_delay_length_minus1 = 30;
  h.sub_layers.resize(3);
  h.sub_layers[0].bm_fixed_rate_general_flag = true;  // within_cbms inferred 1
  h.sub_layers[0].bm_fixed_rate_within_cbms_flag = true;
  h.sub_layers[0].bm_elemental_duration_in_tc_minus1 = 2047;
  h.sub_layers[0].cbmb_cnt_minus1 = 1;
  h.sub_layers[1].bm_low_delay_flag = true;  // cbmb_cnt_minus1 inferred 0
  h.sub_layers[2].cbmb_cnt_minus1 = 31;
  for (auto& sl : h.sub_layers) {
    const size_t n = sl.cbmb_cnt_minus1 + 1u;
    for (auto* x : {&sl.nal, &sl.cl}) {
      x->bm_bit_rate_value_minus1.assign(n, 7);
      x->cbmb_size_value_minus1.assign(n, 0);
      x->cbmb_size_du_value_minus1.assign(n, 1u << 31);
      x->bm_bit_rate_du_value_minus1.assign(n, 3);
      x->bm_cbr_flag.assign(n, 1);
    }
  }
  s.bmsps_extension_present_flag = true;
  s.bmsps_extension_count = 2;
  s.bmsps_extensions_length_minus1 = 7;
  s.extensions.resize(2);
  s.extensions[0].bmsps_extension_type = 255;
  s.extensions[0].bmsps_extension_length = 3;
  s.extensions[0].bmsps_extension_data_byte = Bytes(std::vector<uint8_t>{0, 0, 0});
  s.extensions[1].bmsps_extension_length = 0;
  return s;
}

BaseMeshFrameParameterSet full_fps() {
  BaseMeshFrameParameterSet f;
  f.bfps_mesh_sequence_parameter_set_id = 15;
  f.bfps_mesh_frame_parameter_set_id = 63;
  auto& si = f.submeshes;
  si.bmsi_num_submeshes_minus1 = 2;
  si.bmsi_signalled_submesh_id_flag = true;
  si.bmsi_signalled_submesh_id_delta_length = 3;  // 3 + Ceil(Log2(3)) = 5 bits
  si.bmsi_submesh_id = {31, 0, 17};
  f.bfps_output_flag_present_flag = true;
  f.bfps_num_ref_idx_default_active_minus1 = 1;
  f.bfps_additional_lt_mfoc_lsb_len = 32;
  f.bfps_extension_present_flag = true;
  f.bfps_extension_8bits = 0x80;
  f.bfps_extension_data_flag = {1, 0, 0, 1};
  return f;
}

// A frame parameter set with the defaults: one submesh, no signalled id.
BaseMeshFrameParameterSet plain_fps(uint32_t id, uint32_t sps_id) {
  BaseMeshFrameParameterSet f;
  f.bfps_mesh_frame_parameter_set_id = id;
  f.bfps_mesh_sequence_parameter_set_id = sps_id;
  f.submeshes.bmsi_submesh_id = {0};
  return f;
}

BaseMeshSubmeshLayer intra_layer() {
  BaseMeshSubmeshLayer l;
  auto& h = l.header;
  h.smh_no_output_of_prior_submesh_frames_flag = true;
  h.smh_submesh_frame_parameter_set_id = 63;
  h.smh_id = 31;
  h.smh_type = I_BASEMESH;
  h.smh_mesh_output_flag = false;
  h.smh_basemesh_frm_order_cnt_lsb = 65535;
  h.smh_ref_basemesh_frame_list_msps_flag = true;
  h.smh_ref_mesh_frame_list_idx = 0;  // list 0 has one long-term entry
  h.smh_additional_mfoc_lsb_present_flag = {1};
  h.smh_additional_mfoc_lsb_val = {0xFFFFFFFF};
  const std::vector<uint8_t> payload = {0x00, 0x00, 0x01, 0xFF, 0x00};
  l.intra.payload_bytes = payload.size();
  l.intra.payload.data = Bytes(payload);
  return l;
}

BaseMeshSubmeshLayer inter_layer() {
  BaseMeshSubmeshLayer l;
  auto& h = l.header;
  h.smh_submesh_frame_parameter_set_id = 63;
  h.smh_id = 0;
  h.smh_type = P_BASEMESH;
  h.smh_basemesh_frm_order_cnt_lsb = 1;
  h.smh_ref_basemesh_frame_list_msps_flag = false;
  h.ref_list.num_ref_entries = 2;
  h.ref_list.st_ref_mesh_frame_flag = {1, 0};
  h.ref_list.abs_delta_mfoc_st = {1, 0};
  h.ref_list.strmf_entry_sign_flag = {0, 0};
  h.ref_list.mfoc_lsb_lt = {0, 4096};
  h.smh_additional_mfoc_lsb_present_flag = {0};
  h.smh_additional_mfoc_lsb_val = {0};
  h.smh_num_ref_idx_active_override_flag = true;
  h.smh_num_ref_idx_active_minus1 = 1;  // NumRefIdxActive 2: the data unit has a reference index
  l.inter.bmsdu_reference_frame_index = 1;
  l.inter.bmsdu_motion_payload = Bytes(std::vector<uint8_t>{0x12, 0x00, 0x00, 0x00});
  return l;
}

BaseMeshSubmeshLayer skip_layer() {
  BaseMeshSubmeshLayer l;
  l.header.smh_submesh_frame_parameter_set_id = 63;
  l.header.smh_id = 17;
  l.header.smh_type = SKIP_BASEMESH;
  l.header.smh_mesh_output_flag = true;
  l.header.smh_basemesh_frm_order_cnt_lsb = 2;
  l.header.smh_ref_basemesh_frame_list_msps_flag = true;
  l.header.smh_ref_mesh_frame_list_idx = 1;  // the empty list
  return l;
}

BaseMeshSeiRbsp prefix_sei() {
  BaseMeshSeiRbsp s;
  BaseMeshSeiMessage atp;
  atp.payloadType = BMSEI_ATTRIBUTE_TRANSFORMATION_PARAMS;
  BaseMeshAttributeTransformationParams p;
  p.bmatp_num_attribute_updates = 1;
  p.updates.resize(1);
  p.updates[0].bmatp_attribute_idx = 255;
  p.updates[0].bmatp_dimension_minus1 = 1;
  p.updates[0].dimensions.resize(2);
  p.updates[0].dimensions[0] = {true, true, 0xFFFFFFFF, -2147483647 - 1};
  p.updates[0].dimensions[1] = {false, true, 0, 5};
  p.bmatp_persistence_flag = true;
  atp.payload.data = p;
  s.messages.push_back(atp);
  BaseMeshSeiMessage ud;
  ud.payloadType = BMSEI_USER_DATA_UNREGISTERED;
  UserDataUnregistered u;
  u.uuid_iso_iec_11578 = Bytes(std::vector<uint8_t>(16, 0x42));
  u.user_data_payload_byte = Bytes(std::vector<uint8_t>(300, 0x01));  // a 0xFF-extended size
  ud.payload.data = u;
  s.messages.push_back(ud);
  BaseMeshSeiMessage tc;  // time code: no syntax in the test model, kept as bytes
  tc.payloadType = BMSEI_TIME_CODE;
  tc.payload.data = ReservedSeiMessage{Bytes(std::vector<uint8_t>{1, 2, 3})};
  s.messages.push_back(tc);
  EXPECT_TRUE(finalize_base_mesh_sei_rbsp(s, MESH_NAL_PREFIX_ESEI).ok());
  return s;
}

using test::parsed_nal;

// Records the attributes visitors emit, in order, as "key=value".
class AttributeRecorder final : public Sink {
 public:
  void attribute(std::string_view k, uint64_t v) override {
    all.push_back(std::string(k) + "=" + std::to_string(v));
  }
  void attribute(std::string_view k, std::string_view v) override {
    all.push_back(std::string(k) + "=" + std::string(v));
  }
  void diagnostic(const Diagnostic& d) override { diags.push_back(d); }
  std::vector<std::string> all;
  std::vector<Diagnostic> diags;
};

// Writes the unit (sizes measured), reads it back, writes the copy: same bytes. Findings inside
// the mesh-codec payload belong to its own tests, and the time code is kept as bytes by design.
SampleStreamV3cUnit round_trip_unit(V3cUnit u, AttributeRecorder* rec = nullptr) {
  return test::round_trip_unit(std::move(u),
                               {.read_sink = rec, .expected = [](const Diagnostic& d) {
                                  return d.path.find("base_mesh_submesh_data_unit_intra") !=
                                             std::string::npos ||
                                         d.code == "sei-payload-not-parsed";
                                }});
}

V3cUnit bmd_unit() {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_BMD;
  u.header.vuh_atlas_id = 63;
  u.header.vuh_v3c_parameter_set_id = 15;
  u.nal_stream.header.ssnh_unit_size_precision_bytes_minus1 = 1;
  return u;
}

template <class T>
const T& rbsp_of(const SampleStreamV3cUnit& s, size_t k) {
  return std::get<T>(s.unit.nal_stream.nal_units.at(k).structure);
}

TEST(BaseMeshRoundTrip, EveryStructureWithEdgeValues) {
  V3cUnit u = bmd_unit();
  auto& nals = u.nal_stream.nal_units;
  nals.push_back(parsed_nal(MESH_NAL_AUD, AccessUnitDelimiter{7}));
  nals.push_back(parsed_nal(MESH_NAL_SPS, full_sps()));
  nals.push_back(parsed_nal(MESH_NAL_FPS, full_fps()));
  nals.push_back(parsed_nal(MESH_NAL_PREFIX_ESEI, prefix_sei()));
  nals.push_back(parsed_nal(21, intra_layer()));  // CRA
  nals.push_back(parsed_nal(1, inter_layer()));   // TRAIL_R
  nals.push_back(parsed_nal(11, skip_layer()));   // SKIP_R
  BaseMeshSeiRbsp suffix;
  BaseMeshSeiMessage fill;
  fill.payloadType = BMSEI_FILLER_PAYLOAD;
  fill.payload.data = FillerPayload{Bytes(std::vector<uint8_t>(4, 0xFF))};
  suffix.messages.push_back(fill);
  ASSERT_TRUE(finalize_base_mesh_sei_rbsp(suffix, MESH_NAL_SUFFIX_NSEI).ok());
  nals.push_back(parsed_nal(MESH_NAL_SUFFIX_NSEI, suffix));
  nals.push_back(parsed_nal(MESH_NAL_FD, FillerData{3}));
  nals.push_back(parsed_nal(MESH_NAL_EOS, EmptyRbsp{}));
  nals.push_back(parsed_nal(MESH_NAL_EOB, EmptyRbsp{}));

  AttributeRecorder rec;
  const auto back = round_trip_unit(u, &rec);
  ASSERT_EQ(back.unit.nal_stream.nal_units.size(), 11u);
  for (const auto& n : back.unit.nal_stream.nal_units) EXPECT_TRUE(n.rbsp_parsed);
  EXPECT_EQ(rbsp_of<AccessUnitDelimiter>(back, 0).aframe_type, 7);
  const auto& s = rbsp_of<BaseMeshSequenceParameterSet>(back, 1);
  EXPECT_EQ(s.ptl.bmptl_sub_profile_idc[0], ~uint64_t{0});
  EXPECT_EQ(s.ptl.sub_layers[1].bmptl_sub_layer_level_idc, 200);
  EXPECT_EQ(s.ptl.bmptc.bmptc_reserved_constraint_byte[1], 255);
  EXPECT_EQ(s.attributes[0].bmsps_mesh_attribute_type_id, 5);
  EXPECT_EQ(s.sub_layer_ordering[2].bmsps_max_latency_increase_plus1, 1u << 30);
  EXPECT_EQ(s.ref_lists[0].mfoc_lsb_lt[1], 65535u);
  EXPECT_EQ(s.bmsps_mesh_codec_prefix_data, (std::vector<uint8_t>{0, 0, 1}));
  EXPECT_EQ(s.vui.bmvui_time_scale, 0xFFFFFFFFu);
  EXPECT_EQ(s.vui.hrd.sub_layers[0].bm_elemental_duration_in_tc_minus1, 2047u);
  EXPECT_TRUE(s.vui.hrd.sub_layers[0].bm_fixed_rate_within_cbms_flag);
  EXPECT_EQ(s.vui.hrd.sub_layers[2].cl.cbmb_size_du_value_minus1[31], 1u << 31);
  EXPECT_EQ(s.extensions[0].bmsps_extension_data_byte.size(), 3u);
  const auto& f = rbsp_of<BaseMeshFrameParameterSet>(back, 2);
  EXPECT_EQ(f.submeshes.bmsi_submesh_id, (std::vector<uint32_t>{31, 0, 17}));
  EXPECT_EQ(f.bfps_extension_data_flag, (std::vector<uint8_t>{1, 0, 0, 1}));
  const auto& sei = rbsp_of<BaseMeshSeiRbsp>(back, 3);
  ASSERT_EQ(sei.messages.size(), 3u);
  const auto& atp = std::get<BaseMeshAttributeTransformationParams>(sei.messages[0].payload.data);
  EXPECT_EQ(atp.updates[0].dimensions[0].bmatp_attribute_offset, -2147483647 - 1);
  EXPECT_EQ(sei.messages[1].payloadSize, 316u);
  EXPECT_TRUE(std::holds_alternative<ReservedSeiMessage>(sei.messages[2].payload.data));
  const auto& i = rbsp_of<BaseMeshSubmeshLayer>(back, 4);
  EXPECT_EQ(i.header.smh_additional_mfoc_lsb_val[0], 0xFFFFFFFFu);
  EXPECT_EQ(i.intra.payload_bytes, 5u);
  EXPECT_EQ(i.intra.payload.data.size(), 5u);
  const auto& p = rbsp_of<BaseMeshSubmeshLayer>(back, 5);
  EXPECT_EQ(p.header.ref_list.mfoc_lsb_lt[1], 4096u);
  EXPECT_EQ(p.inter.bmsdu_reference_frame_index, 1u);
  EXPECT_EQ(p.inter.bmsdu_motion_payload.size(), 4u);
  EXPECT_EQ(rbsp_of<BaseMeshSubmeshLayer>(back, 6).header.smh_id, 17u);
  EXPECT_EQ(rbsp_of<FillerData>(back, 8).ff_bytes, 3u);

  // The per-frame summary: frame index in decoding order, submesh id, type and codec.
  std::vector<std::string> summary;
  for (const auto& a : rec.all)
    if (a.rfind("base_mesh_frame_index", 0) == 0 || a.rfind("submesh_", 0) == 0 ||
        a.rfind("mesh_codec", 0) == 0 || a.rfind("inter_mesh_codec_id", 0) == 0)
      summary.push_back(a);
  // The codec of an I submesh is its static-mesh codec, that of a P submesh its motion codec.
  const std::vector<std::string> expected = {
      "base_mesh_frame_index=0", "submesh_id=31", "submesh_type=I",   "mesh_codec=200",
      "base_mesh_frame_index=1", "submesh_id=0",  "submesh_type=P",   "inter_mesh_codec_id=255",
      "base_mesh_frame_index=2", "submesh_id=17", "submesh_type=SKIP"};
  EXPECT_EQ(summary, expected);
}

TEST(BaseMeshRoundTrip, ReSentParameterSetsReplaceTheEarlierOnes) {
  V3cUnit u = bmd_unit();
  auto& nals = u.nal_stream.nal_units;
  BaseMeshSequenceParameterSet a;
  a.ptl.sub_layers.resize(1);
  a.sub_layer_ordering.resize(1);
  a.bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 = 0;  // 4-bit order counts
  nals.push_back(parsed_nal(MESH_NAL_SPS, a));
  nals.push_back(parsed_nal(MESH_NAL_FPS, plain_fps(0, 0)));
  BaseMeshSequenceParameterSet b = a;
  b.bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 = 6;  // 10-bit order counts
  nals.push_back(parsed_nal(MESH_NAL_SPS, b));
  BaseMeshSubmeshLayer l;
  l.header.smh_type = SKIP_BASEMESH;
  l.header.smh_basemesh_frm_order_cnt_lsb = 1023;  // fits the re-sent set only
  nals.push_back(parsed_nal(10, l));
  const auto back = round_trip_unit(u);
  EXPECT_EQ(rbsp_of<BaseMeshSubmeshLayer>(back, 3).header.smh_basemesh_frm_order_cnt_lsb, 1023u);
}

// Reads one RBSP with the given parameter sets; the status, the diagnostics in `rec`.
Status read_rbsp(const std::vector<uint8_t>& rbsp, unsigned type, BaseMeshParameterSets& sets,
                 AttributeRecorder& rec) {
  BitReader br(rbsp);
  PositionMap map;
  Reader r(br, map, &rec);
  BaseMeshRbsp out;
  return base_mesh_rbsp(r, out, type, sets);
}

// The sets a BMSPS (id 0, 4-bit order counts, no lists, an unknown mesh codec) and a plain BMFPS
// (id 0) leave.
BaseMeshParameterSets simple_sets() {
  BaseMeshParameterSets sets;
  BaseMeshRbsp sps = BaseMeshSequenceParameterSet{};
  std::get<BaseMeshSequenceParameterSet>(sps).ptl.sub_layers.resize(1);
  std::get<BaseMeshSequenceParameterSet>(sps).sub_layer_ordering.resize(1);
  std::get<BaseMeshSequenceParameterSet>(sps).bmsps_intra_mesh_codec_id = 200;  // stays bytes
  BaseMeshRbsp fps = plain_fps(0, 0);
  BitWriter bw;
  Writer w(&bw);
  EXPECT_TRUE(base_mesh_rbsp(w, sps, MESH_NAL_SPS, sets).ok());
  receive_parameter_set(sets, sps);
  EXPECT_TRUE(base_mesh_rbsp(w, fps, MESH_NAL_FPS, sets).ok());
  receive_parameter_set(sets, fps);
  return sets;
}

TEST(BaseMeshBadInput, TruncatedSubmeshHeader) {
  BaseMeshParameterSets sets = simple_sets();
  AttributeRecorder rec;
  // smh_submesh_frame_parameter_set_id = 0 ('1'), then smh_type's leading zeros run out.
  const Status st = read_rbsp({0x80}, 1, sets, rec);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("smh_type"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().path.find("base_mesh_submesh_header"), std::string::npos);
  EXPECT_EQ(st.error().bit, 1u);
}

TEST(BaseMeshBadInput, MissingFrameParameterSet) {
  BaseMeshParameterSets sets = simple_sets();
  AttributeRecorder rec;
  // smh_submesh_frame_parameter_set_id = 5: ue '00110'.
  const Status st = read_rbsp({0x30, 0x80}, 1, sets, rec);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("names no base-mesh frame parameter set"), std::string::npos)
      << st.error().message;
  ASSERT_EQ(rec.diags.size(), 1u);
  EXPECT_EQ(rec.diags[0].code, "missing-parameter-set");
  EXPECT_EQ(rec.diags[0].severity, Severity::error);
}

TEST(BaseMeshBadInput, MissingSequenceParameterSet) {
  BaseMeshParameterSets sets;
  BaseMeshRbsp fps = plain_fps(2, 9);
  BitWriter bw;
  Writer w(&bw);
  EXPECT_TRUE(base_mesh_rbsp(w, fps, MESH_NAL_FPS, sets).ok());
  receive_parameter_set(sets, fps);
  AttributeRecorder rec;
  // IDR_N_LP: smh_no_output_of_prior_submesh_frames_flag '0', then
  // smh_submesh_frame_parameter_set_id = 2: ue '011'.
  const Status st = read_rbsp({0x30, 0x80}, 20, sets, rec);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("sequence parameter set 9"), std::string::npos)
      << st.error().message;
}

TEST(BaseMeshRead, IntraPayloadRunsToTheTrailingBits) {
  BaseMeshParameterSets sets = simple_sets();
  AttributeRecorder rec;
  // fps id 0 '1', smh_type 1 '010', order count '0000', num_ref_entries 0 '1', alignment
  // '1000000'; then two payload bytes and the trailing bits.
  const std::vector<uint8_t> rbsp = {0xA0, 0xC0, 0xAB, 0x00, 0x80};
  BitReader br(rbsp);
  PositionMap map;
  Reader r(br, map, &rec);
  BaseMeshRbsp out;
  const Status st = base_mesh_rbsp(r, out, 1, sets);
  ASSERT_TRUE(st.ok()) << st.describe();
  const auto& l = std::get<BaseMeshSubmeshLayer>(out);
  EXPECT_EQ(l.intra.payload_bytes, 2u);
  EXPECT_EQ(l.header.smh_type, I_BASEMESH);
  EXPECT_EQ(br.bits_left(), 0u);
}

TEST(BaseMeshBadInput, IntraPayloadOffAByteBoundary) {
  BaseMeshParameterSets sets = simple_sets();
  AttributeRecorder rec;
  // The same header; the stop bit is the fifth bit of the last byte.
  const Status st = read_rbsp({0xA0, 0xC0, 0xAB, 0xC8}, 1, sets, rec);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("does not end on a byte boundary"), std::string::npos)
      << st.error().message;
}

TEST(BaseMeshRead, SeiPayloadsOutsideTheirListAreBytesWithADiagnostic) {
  BaseMeshParameterSets sets;
  AttributeRecorder rec;
  // A suffix SEI NAL unit: payloadType 11 (a prefix message), then payloadType 50 (reserved),
  // each of one byte.
  const std::vector<uint8_t> rbsp = {0x0B, 0x01, 0x80, 0x32, 0x01, 0x7F, 0x80};
  BitReader br(rbsp);
  PositionMap map;
  Reader r(br, map, &rec);
  BaseMeshRbsp out;
  const Status st = base_mesh_rbsp(r, out, MESH_NAL_SUFFIX_NSEI, sets);
  ASSERT_TRUE(st.ok()) << st.describe();
  const auto& sei = std::get<BaseMeshSeiRbsp>(out);
  ASSERT_EQ(sei.messages.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<ReservedSeiMessage>(sei.messages[0].payload.data));
  EXPECT_TRUE(std::holds_alternative<ReservedSeiMessage>(sei.messages[1].payload.data));
  ASSERT_EQ(rec.diags.size(), 2u);
  EXPECT_EQ(rec.diags[0].code, "sei-payload-wrong-nal-type");
  EXPECT_EQ(rec.diags[0].severity, Severity::warning);
  EXPECT_EQ(rec.diags[1].code, "sei-payload-not-parsed");
}

TEST(BaseMeshBadInput, SeiPayloadSizePastTheEnd) {
  BaseMeshParameterSets sets;
  AttributeRecorder rec;
  // payloadType 4 (user data unregistered), payloadSize 40, then only three bytes.
  const Status st = read_rbsp({0x04, 0x28, 0x01, 0x02, 0x80}, MESH_NAL_PREFIX_NSEI, sets, rec);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("sei_payload"), std::string::npos) << st.error().message;
  EXPECT_EQ(st.error().bit, 16u);
}

TEST(BaseMeshBadInput, AMissingSetFailsTheUnitCleanly) {
  V3cUnit u = bmd_unit();
  BaseMeshSubmeshLayer l;
  l.header.smh_submesh_frame_parameter_set_id = 3;
  u.nal_stream.nal_units.push_back(parsed_nal(20, l));
  SampleStreamV3cUnit s;
  s.unit = u;
  ParameterSetStore sets;
  EXPECT_FALSE(finalize_sizes(s, &sets).ok());
}

}  // namespace
}  // namespace v3c
