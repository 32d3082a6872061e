// The AC-displacement sub-bitstream (ISO/IEC 23090-29 Annex J): hand-built parameter sets and
// displacement layers through Writer, Reader and Writer again (the same bits, edge values
// included, the Measurer agreeing), parameter-set activation by id, and bad input.
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/displacement/displacement_nal_unit.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/parameter_set_store.hpp"

namespace v3c {
namespace {

// Keeps attributes (as text) and the first bit of every element, by name.
class EventSink final : public Sink {
 public:
  void element(const Element& e) override { bits[to_string(e.name)] = e.bit; }
  void diagnostic(const Diagnostic& d) override { diagnostics.push_back(d); }
  void attribute(std::string_view k, uint64_t v) override {
    attributes.emplace_back(std::string(k), std::to_string(v));
  }
  void attribute(std::string_view k, std::string_view v) override {
    attributes.emplace_back(std::string(k), std::string(v));
  }
  std::map<std::string, uint64_t> bits;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::pair<std::string, std::string>> attributes;
};

using Unit = std::pair<unsigned, DisplacementRbsp>;

std::vector<uint8_t> write(const Unit& u, DisplacementParameterSets& sets, Sink* sink = nullptr) {
  DisplacementParameterSets measured = sets;
  BitWriter bw;
  Writer w(&bw, 0, sink);
  const Status st = displacement_rbsp(w, u.second, u.first, sets);
  EXPECT_TRUE(st.ok()) << st.describe();
  receive_parameter_set(sets, u.second);
  Measurer m;
  EXPECT_TRUE(displacement_rbsp(m, u.second, u.first, measured).ok());
  EXPECT_EQ(m.bits(), bw.position());
  return bw.take();
}

using test::keep;

Status read(const std::vector<uint8_t>& bytes, unsigned type, DisplacementRbsp& out,
            DisplacementParameterSets& sets, Sink* sink = nullptr) {
  BitReader br(bytes);
  PositionMap map;
  Reader r(br, map, sink);
  Status st = displacement_rbsp(r, out, type, sets);
  if (st.ok()) {
    EXPECT_EQ(br.bits_left(), 0u);
    receive_parameter_set(sets, out);
  }
  return st;
}

Status write_status(const Unit& u, DisplacementParameterSets& sets) {
  BitWriter bw;
  Writer w(&bw);
  return displacement_rbsp(w, u.second, u.first, sets);
}

// Writes the units in order, reads each back with no error diagnostic, writes the copies: the
// same bytes. Returns what was read.
std::vector<DisplacementRbsp> round_trip(const std::vector<Unit>& units,
                                         EventSink* read_events = nullptr) {
  DisplacementParameterSets written, read_sets, rewritten;
  std::vector<DisplacementRbsp> back;
  for (const auto& u : units) {
    const auto& bytes = keep(write(u, written));
    EventSink events;
    DisplacementRbsp r;
    const Status st = read(bytes, u.first, r, read_sets, read_events ? read_events : &events);
    EXPECT_TRUE(st.ok()) << st.describe();
    for (const auto& d : (read_events ? read_events : &events)->diagnostics)
      EXPECT_NE(d.severity, Severity::error) << d.code << ": " << d.message;
    EXPECT_EQ(write({u.first, r}, rewritten), bytes) << "NAL unit type " << u.first;
    back.push_back(std::move(r));
  }
  return back;
}

DisplRefListStruct ref_list(std::vector<std::pair<bool, uint32_t>> entries) {
  DisplRefListStruct r;
  r.num_ref_entries = static_cast<uint32_t>(entries.size());
  for (const auto& [short_term, value] : entries) {
    r.st_ref_displ_frame_flag.push_back(short_term ? 1 : 0);
    r.abs_delta_dfoc_st.push_back(short_term ? value : 0);
    r.strdf_entry_sign_flag.push_back(short_term ? (value ? 0 : 1) : 0);
    r.dfoc_lsb_lt.push_back(short_term ? 0 : value);
  }
  return r;
}

DisplHrdSubLayerParameters hrd_sub_layer(uint32_t count) {
  DisplHrdSubLayerParameters s;
  for (uint32_t j = 0; j < count; ++j) {
    s.dhrd_bit_rate_value_minus1.push_back(j == 0 ? 0xFFFFFFFEu : j);
    s.dhrd_cdisplb_size_value_minus1.push_back(7 * j);
    s.dhrd_cbr_flag.push_back(j & 1 ? 1 : 0);
  }
  return s;
}

// A DSPS with every optional part: sub-profiles of 64 bits, toolset constraints with reserved
// bytes, two sub-layers, long-term reference lists, per-LoD quantization, VUI with HRD (NAL and
// CL parameters, each fixed-rate variant), and two extensions.
DisplSequenceParameterSet full_dsps() {
  DisplSequenceParameterSet s;
  s.dsps_sequence_parameter_set_id = 15;
  s.dsps_max_sub_layers_minus1 = 2;
  auto& p = s.profile_tier_level;
  p.dptl_tier_flag = true;
  p.dptl_profile_toolset_idc = 255;
  p.dptl_level_idc = 66;
  p.dptl_num_sub_profiles = 2;
  p.dptl_extended_sub_profile_flag = true;
  p.dptl_sub_profile_idc = {0xFFFFFFFFFFFFFFFFull, 1};
  p.dptl_toolset_constraints_present_flag = true;
  p.constraints.dptc_one_displacement_frame_only_flag = true;
  p.constraints.dptc_intra_frames_only_flag = true;
  p.constraints.dptc_num_reserved_constraint_bytes = 3;
  p.constraints.dptc_reserved_constraint_byte = {0, 0xFF, 0x5A};
  s.dsps_single_dimension_flag = false;
  s.dsps_log2_max_displ_frame_order_cnt_lsb_minus4 = 12;
  s.sub_layers = {{0, 0, 0}, {3, 2, 1}, {0xFFFFFFFEu, 7, 9}};
  s.dsps_long_term_ref_displ_frames_flag = true;
  s.dsps_num_ref_displ_frame_lists_in_dsps = 3;
  s.ref_lists = {ref_list({{true, 1}, {false, 0xFFFF}, {true, 0}}), ref_list({}),
                 ref_list({{true, 5}})};
  s.dsps_geometry_3d_bit_depth_minus1 = 31;
  s.dsps_subdivision_present_flag = true;
  s.dsps_subdivision_iteration_count = 7;
  s.dsps_displacement_reference_qp_minus49 = -49;
  s.dsps_inverse_quantization_offset_present_flag = true;
  auto& q = s.quantization;
  q.dqp_lod_quantization_flag = true;
  q.dqp_bit_depth_offset = -17;
  for (unsigned i = 0; i < 8; ++i) {
    q.dqp_lod_delta_quantization_parameter_value.push_back({i, 0, 100});
    q.dqp_lod_delta_quantization_parameter_sign.push_back({uint8_t(i ? 1 : 0), 0, 1});
  }
  s.dsps_vui_parameters_present_flag = true;
  auto& vui = s.vui;
  vui.dvui_timing_info_present_flag = true;
  vui.dvui_num_units_in_tick = 0xFFFFFFFFu;
  vui.dvui_time_scale = 1;
  vui.dvui_dfoc_proportional_to_timing_flag = true;
  vui.dvui_num_ticks_dfoc_diff_one_minus1 = 41;
  vui.dvui_hrd_parameters_present_flag = true;
  auto& h = vui.hrd;
  h.dhrd_nal_parameters_present_flag = true;
  h.dhrd_cl_parameters_present_flag = true;
  h.dhrd_bit_rate_scale = 15;
  h.dhrd_cdisplb_size_scale = 1;
  h.dhrd_initial_cdisplb_removal_delay_length_minus1 = 31;
  h.dhrd_au_cdisplb_removal_delay_length_minus1 = 0;
  h.dhrd_ddisplb_output_delay_length_minus1 = 17;
  h.sub_layers.resize(3);
  h.sub_layers[0].dhrd_fixed_rate_general_flag = true;  // within inferred 1, low delay 0
  h.sub_layers[0].dhrd_fixed_rate_within_cdisplbs_flag = true;
  h.sub_layers[0].dhrd_elemental_duration_in_tc_minus1 = 2047;
  h.sub_layers[0].dhrd_cdispld_cnt_minus1 = 2;
  h.sub_layers[1].dhrd_low_delay_flag = true;  // cnt inferred 0
  h.sub_layers[2].dhrd_cdispld_cnt_minus1 = 1;
  for (auto& l : h.sub_layers) {
    l.nal = hrd_sub_layer(l.dhrd_cdispld_cnt_minus1 + 1);
    l.cl = hrd_sub_layer(l.dhrd_cdispld_cnt_minus1 + 1);
  }
  s.dsps_extension_present_flag = true;
  s.dsps_extension_count = 2;
  s.dsps_extensions_length_minus1 = 6;
  DspsExtension e1;
  e1.dsps_extension_type = 255;
  e1.dsps_extension_length = 2;
  e1.dsps_extension_data_byte = Bytes(std::vector<uint8_t>{0xAB, 0xCD});
  DspsExtension e2;
  e2.dsps_extension_type = 0;
  s.extensions = {e1, e2};
  return s;
}

// The smallest DSPS: one dimension, no lists, no subdivision, per-component quantization.
DisplSequenceParameterSet plain_dsps(uint8_t id) {
  DisplSequenceParameterSet s;
  s.dsps_sequence_parameter_set_id = id;
  s.dsps_single_dimension_flag = true;
  s.dsps_log2_max_displ_frame_order_cnt_lsb_minus4 = 0;
  s.sub_layers.resize(1);
  s.dsps_inverse_quantization_offset_present_flag = false;
  s.quantization.dqp_quantization_parameters = {127};
  s.quantization.dqp_log2_lod_inverse_scale = {3};
  return s;
}

DisplFrameParameterSet full_dfps(uint32_t id, uint32_t dsps_id) {
  DisplFrameParameterSet f;
  f.dfps_displ_sequence_parameter_set_id = dsps_id;
  f.dfps_displ_frame_parameter_set_id = id;
  f.information.di_use_single_displ_flag = false;
  f.information.di_num_displs_minus2 = 3;  // 5 displacements: 3 bits + delta length
  f.information.di_signalled_displ_id_flag = true;
  f.information.di_signalled_displ_id_delta_length = 2;
  f.information.di_displ_id = {0, 31, 7, 8, 16};
  f.dfps_output_flag_present_flag = true;
  f.dfps_num_ref_idx_default_active_minus1 = 14;
  f.dfps_additional_lt_dfoc_lsb_len = 32;
  f.dfps_override_flag = true;
  f.dfps_subdivision_enable_flag = true;
  f.dfps_subdivision_iteration_count = 2;
  f.dfps_quantization_parameters_enable_flag = true;
  f.quantization.dqp_quantization_parameters = {0, 64, 127};
  f.quantization.dqp_log2_lod_inverse_scale = {0, 1, 3};
  f.dfps_extension_present_flag = true;
  f.dfps_extension_8bits = 0x80;
  f.dfps_extension_data_flag = {1, 0, 0, 1};
  return f;
}

DisplFrameParameterSet plain_dfps(uint32_t id, uint32_t dsps_id) {
  DisplFrameParameterSet f;
  f.dfps_displ_sequence_parameter_set_id = dsps_id;
  f.dfps_displ_frame_parameter_set_id = id;
  f.information.di_use_single_displ_flag = true;
  return f;
}

DisplacementLayer layer(uint32_t type, uint32_t dfps_id, uint32_t dfoc, unsigned lods,
                        std::vector<uint8_t> payload) {
  DisplacementLayer l;
  auto& h = l.header;
  h.dh_type = type;
  h.dh_displ_frame_parameter_set_id = dfps_id;
  h.dh_displ_frm_order_cnt_lsb = dfoc;
  h.dh_subdivision_iteration_count = static_cast<uint8_t>(lods - 1);
  for (unsigned i = 0; i < lods; ++i) {
    h.dh_vertex_count_lod.push_back(i == 0 ? 0xFFFFFFFEu : 215 * (i + 1));
    h.dh_lod_split_flag.push_back(i & 1 ? 1 : 0);
    h.dh_num_subblock_lod_minus1.push_back(i & 1 ? (i == 1 ? 255 : 19) : 0);
  }
  if (type != kNoDataDispl) {
    l.data.payload_size = static_cast<uint32_t>(payload.size());
    l.data.coded_data = Bytes(std::move(payload));
  }
  return l;
}

TEST(Displacement, FullSequenceParameterSetRoundTrips) {
  const auto back = round_trip({{MESH_NAL_SPS, full_dsps()}});
  const auto* s = std::get_if<DisplSequenceParameterSet>(&back[0]);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->profile_tier_level.dptl_sub_profile_idc[0], 0xFFFFFFFFFFFFFFFFull);
  EXPECT_EQ(s->ref_lists[0].dfoc_lsb_lt[1], 0xFFFFu);
  EXPECT_EQ(s->vui.hrd.sub_layers[0].dhrd_fixed_rate_within_cdisplbs_flag, true);
  EXPECT_EQ(s->vui.hrd.sub_layers[2].cl.dhrd_bit_rate_value_minus1[0], 0xFFFFFFFEu);
  EXPECT_EQ(s->extensions[0].dsps_extension_data_byte.size(), 2u);
  EXPECT_EQ(s->dsps_displacement_reference_qp_minus49, -49);
}

TEST(Displacement, FrameParameterSetAndLayersWithEveryConditionRoundTrip) {
  // DSPS 15 (full): long-term lists, IQ offsets present, 3 components, 8 LoDs by default.
  // DFPS 63 on it: 5 displacements with signalled 5-bit ids, output flag, 32-bit additional
  // dfoc lsbs, subdivision count 2 and its own quantization.
  std::vector<Unit> units = {{MESH_NAL_SPS, full_dsps()}, {MESH_NAL_FPS, full_dfps(63, 15)}};

  // IDR intra layer: its own reference list with long-term entries, parameter and quantization
  // override to 4 LoDs (per-LoD quantization), LoD splits, every IQ offset.
  DisplacementLayer intra = layer(kIDispl, 63, 0xFFFF, 4, {1, 2, 3, 0, 0, 3});
  auto& ih = intra.header;
  ih.dh_no_output_of_prior_displ_frames_flag = true;
  ih.dh_displ_id = 31;
  ih.dh_displ_output_flag = true;
  ih.dh_ref_displ_frame_list_dsps_flag = false;
  ih.ref_list = ref_list({{false, 3}, {true, 2}, {false, 0}});
  ih.dh_additional_dfoc_lsb_present_flag = {1, 0};
  ih.dh_additional_dfoc_lsb_val = {0xFFFFFFFFu, 0};
  ih.dh_parameters_override_flag = true;
  ih.dh_subdivision_override_flag = true;
  ih.dh_quantization_override_flag = true;
  ih.quantization.dqp_lod_quantization_flag = true;
  for (unsigned i = 0; i < 4; ++i) {
    ih.quantization.dqp_lod_delta_quantization_parameter_value.push_back({0, 1, 2});
    ih.quantization.dqp_lod_delta_quantization_parameter_sign.push_back({0, 1, 0});
  }
  ih.dh_iq_offset_flag = true;
  ih.iq_offsets.assign(4, std::vector<std::array<DisplIqOffset, 3>>(3));
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 3; ++j)
      for (unsigned k = 0; k < 3; ++k)
        ih.iq_offsets[i][j][k] = {k == 2, -static_cast<int32_t>(i * 100 + j),
                                  static_cast<int32_t>(k * 1000)};
  units.push_back({19, intra});

  // Inter layer on DSPS list 2 (of 3: a 2-bit index), no override (the DFPS's 3 LoDs), the
  // active reference count overridden, per-LoD inter flags.
  DisplacementLayer inter = layer(kPDispl, 63, 0xFFFF, 3, {9});
  auto& ph = inter.header;
  ph.dh_ref_displ_frame_list_dsps_flag = true;
  ph.dh_ref_displ_frame_list_idx = 0;  // list 0 has 3 entries, one long-term
  ph.dh_additional_dfoc_lsb_present_flag = {0};
  ph.dh_additional_dfoc_lsb_val = {0};
  ph.dh_iq_offset_flag = false;
  ph.dh_num_ref_idx_active_override_flag = true;
  ph.dh_num_ref_idx_active_minus1 = 2;
  ph.dh_layer_inter_disable_flag = false;
  ph.dh_lod_inter_flag = {1, 0, 1};
  units.push_back({1, inter});

  // Inter layer with inter prediction disabled, on list 2 (one entry: no active override).
  DisplacementLayer inter2 = layer(kPDispl, 63, 0, 3, {});
  inter2.header.dh_ref_displ_frame_list_dsps_flag = true;
  inter2.header.dh_ref_displ_frame_list_idx = 2;
  inter2.header.dh_layer_inter_disable_flag = true;
  units.push_back({0, inter2});

  // A layer with no data unit.
  DisplacementLayer none = layer(kNoDataDispl, 63, 0, 3, {});
  none.header.dh_ref_displ_frame_list_dsps_flag = true;
  none.header.dh_ref_displ_frame_list_idx = 1;  // no entries
  units.push_back({10, none});

  EventSink events;
  const auto back = round_trip(units, &events);
  const auto* f = std::get_if<DisplFrameParameterSet>(&back[1]);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->dfps_extension_data_flag, (std::vector<uint8_t>{1, 0, 0, 1}));
  const auto* l = std::get_if<DisplacementLayer>(&back[2]);
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->header.dh_vertex_count_lod[0], 0xFFFFFFFEu);
  EXPECT_EQ(l->header.dh_num_subblock_lod_minus1[1], 255u);
  EXPECT_EQ(l->header.dh_additional_dfoc_lsb_val[0], 0xFFFFFFFFu);
  EXPECT_EQ(l->header.iq_offsets[3][2][1].dh_iq_offset_first_precision, -302);
  EXPECT_EQ(l->data.coded_data.size(), 6u);
  const auto* p = std::get_if<DisplacementLayer>(&back[4]);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->header.dh_subdivision_iteration_count, 2u);  // inferred from the DFPS
  EXPECT_TRUE(p->header.dh_lod_inter_flag.empty());

  // Frame indices in decoding order (a new dfoc starts a frame) and data unit types.
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"displacement_frame_index", "0"}, {"data_unit_type", "intra"},
      {"displacement_frame_index", "0"}, {"data_unit_type", "inter"},
      {"displacement_frame_index", "1"}, {"data_unit_type", "inter"},
      {"displacement_frame_index", "1"}, {"data_unit_type", "no_data"}};
  EXPECT_EQ(events.attributes, expected);
}

TEST(Displacement, EndOfSequenceAndFillerRoundTrip) {
  FillerData fd;
  fd.ff_bytes = 3;
  round_trip({{33, EmptyRbsp{}}, {34, EmptyRbsp{}}, {35, fd}});
}

TEST(Displacement, ReSentParameterSetReplacesTheEarlierOne) {
  DisplacementParameterSets sets;
  DisplacementRbsp r;
  const auto& a = keep(write({MESH_NAL_SPS, plain_dsps(4)}, sets));
  auto changed = plain_dsps(4);
  changed.dsps_single_dimension_flag = false;
  changed.quantization.dqp_quantization_parameters = {1, 2, 3};
  changed.quantization.dqp_log2_lod_inverse_scale = {0, 0, 0};
  const auto& b = keep(write({MESH_NAL_SPS, changed}, sets));
  DisplacementParameterSets read_sets;
  ASSERT_TRUE(read(a, MESH_NAL_SPS, r, read_sets).ok());
  EXPECT_EQ(read_sets.find_dsps(4)->components(), 1u);
  ASSERT_TRUE(read(b, MESH_NAL_SPS, r, read_sets).ok());
  EXPECT_EQ(read_sets.find_dsps(4)->components(), 3u);
  EXPECT_EQ(read_sets.find_dsps(3), nullptr);
}

TEST(Displacement, MissingParameterSetIsADiagnosticAndAFailure) {
  DisplacementParameterSets sets;
  write({MESH_NAL_SPS, plain_dsps(0)}, sets);
  // A DFPS naming DSPS 1, never sent.
  {
    DisplacementParameterSets ws = sets;
    ASSERT_FALSE(write_status({MESH_NAL_FPS, plain_dfps(0, 1)}, ws).ok());
    ws.dsps[1] = plain_dsps(1);
    const auto& bytes = keep(write({MESH_NAL_FPS, plain_dfps(0, 1)}, ws));
    EventSink events;
    DisplacementRbsp r;
    DisplacementParameterSets rs = sets;
    const Status st = read(bytes, MESH_NAL_FPS, r, rs, &events);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("dfps_displ_sequence_parameter_set_id 1"), std::string::npos)
        << st.describe();
    ASSERT_EQ(events.diagnostics.size(), 1u);
    EXPECT_EQ(events.diagnostics[0].code, "missing-parameter-set");
    EXPECT_EQ(rs.find_dfps(0), nullptr);
  }
  // A layer naming DFPS 7, never sent.
  {
    DisplacementParameterSets ws = sets;
    write({MESH_NAL_FPS, plain_dfps(7, 0)}, ws);
    const auto& bytes = keep(write({19, layer(kIDispl, 7, 0, 1, {5})}, ws));
    DisplacementParameterSets rs = sets;
    write({MESH_NAL_FPS, plain_dfps(6, 0)}, rs);
    EventSink events;
    DisplacementRbsp r;
    const Status st = read(bytes, 19, r, rs, &events);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("dh_displ_frame_parameter_set_id 7"), std::string::npos);
    EXPECT_NE(st.error().path.find("displacement_header"), std::string::npos) << st.describe();
    ASSERT_EQ(events.diagnostics.size(), 1u);
    EXPECT_EQ(events.diagnostics[0].code, "missing-parameter-set");
    EXPECT_EQ(events.bits.count("dh_type"), 0u);  // nothing read past the id
  }
}

TEST(Displacement, TruncatedHeaderFailsInTheHeader) {
  DisplacementParameterSets sets;
  write({MESH_NAL_SPS, full_dsps()}, sets);
  write({MESH_NAL_FPS, full_dfps(63, 15)}, sets);
  const DisplacementParameterSets before = sets;
  DisplacementLayer l = layer(kPDispl, 63, 1, 3, {1, 2});
  l.header.dh_lod_inter_flag = {1, 1, 1};
  const auto bytes = write({0, l}, sets);
  for (size_t keep_bytes : {size_t{0}, size_t{1}, size_t{4}, size_t{9}}) {
    ASSERT_LT(keep_bytes, bytes.size());
    const auto& cut = keep(std::vector<uint8_t>(bytes.begin(), bytes.begin() + long(keep_bytes)));
    DisplacementParameterSets rs = before;
    DisplacementRbsp r;
    const Status st = read(cut, 0, r, rs);
    ASSERT_FALSE(st.ok()) << keep_bytes << " bytes";
    EXPECT_NE(st.error().path.find("displacement_header"), std::string::npos) << st.describe();
    EXPECT_LE(st.error().bit, 8 * keep_bytes);
  }
}

TEST(Displacement, PayloadSizePastTheEndFailsAtThePayload) {
  DisplacementParameterSets sets;
  write({MESH_NAL_SPS, plain_dsps(0)}, sets);
  write({MESH_NAL_FPS, plain_dfps(0, 0)}, sets);
  const DisplacementParameterSets before = sets;
  EventSink events;
  const auto bytes =
      write({19, layer(kIDispl, 0, 0, 1, std::vector<uint8_t>(40, 0x55))}, sets, &events);
  const uint64_t payload_bit = events.bits.at("dduintra_coded_data");
  // Drop the last 10 bytes: the 40-byte payload runs past the end.
  const auto& cut = keep(std::vector<uint8_t>(bytes.begin(), bytes.end() - 10));
  DisplacementParameterSets rs = before;
  DisplacementRbsp r;
  const Status st = read(cut, 19, r, rs);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().bit, payload_bit) << st.describe();
  EXPECT_NE(st.error().message.find("runs past the end"), std::string::npos) << st.describe();
  EXPECT_NE(st.error().path.find("displacement_data_unit_intra"), std::string::npos);
}

TEST(Displacement, ReservedTypeAndBadIdsFail) {
  DisplacementParameterSets sets;
  write({MESH_NAL_SPS, plain_dsps(0)}, sets);
  write({MESH_NAL_FPS, plain_dfps(0, 0)}, sets);
  // dh_type 3 is reserved.
  EXPECT_FALSE(write_status({19, layer(3, 0, 0, 1, {})}, sets).ok());
  // The content does not match the NAL unit type.
  EXPECT_FALSE(write_status({MESH_NAL_FPS, plain_dsps(0)}, sets).ok());
}

// The V3C_ADD unit of a real stream: parsed with no error, its layers as the reference decoder's
// trace (<name>_hls_dec_bitstream.txt) shows them, and every RBSP written back bit for bit. (The
// test model writes these NAL units without emulation prevention, so the comparison is at the
// RBSP level; see the report on nal_unit_rbsp.)
struct AddUnit {
  std::vector<DisplacementLayer> layers;
  std::vector<unsigned> nal_unit_types;
};

AddUnit check_add_unit(const std::string& name) {
  AddUnit found;
  const auto data = test::read_file(test::streams_dir() / "vdmc" / name / (name + ".vdmc"));
  EXPECT_FALSE(data.empty());
  DiagnosticCollector diags;
  StreamParser parser(data, ParseOptions{Depth::full}, &diags);
  EXPECT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  DisplacementParameterSets sets;
  while (parser.next(unit, st)) {
    EXPECT_TRUE(st.ok()) << st.describe();
    if (unit.unit.header.vuh_unit_type != V3C_ADD) continue;
    EXPECT_TRUE(unit.payload_status.ok()) << unit.payload_status.describe();
    for (const auto& n : unit.unit.nal_stream.nal_units) {
      EXPECT_TRUE(n.rbsp_parsed);
      const unsigned type = n.header.nal_unit_type;
      found.nal_unit_types.push_back(type);
      if (const auto* l = std::get_if<DisplacementLayer>(&n.structure)) found.layers.push_back(*l);
      BitWriter bw;
      Writer w(&bw);
      w.set_trailing_bits(n.trailing_bits);
      const Status ws = displacement_rbsp(w, n.structure, type, sets);
      EXPECT_TRUE(ws.ok()) << ws.describe();
      receive_parameter_set(sets, n.structure);
      EXPECT_TRUE(bw.take() == n.rbsp)
          << name << ": NAL unit type " << type << " rewrites differently";
    }
  }
  for (const auto& d : diags.kept())
    if (d.severity == Severity::error)
      ADD_FAILURE() << d.code << " at " << d.path << ": " << d.message;
  return found;
}

TEST(DisplacementStreams, S2IntraLayersAsTracedAndRewritten) {
  V3C_REQUIRE_STREAMS();
  const AddUnit u = check_add_unit("s2_ai_acd");
  // The trace: DSPS, DFPS, then 4 IDR_N_LP layers with payloads of 931, 937, 927, 907 bytes.
  EXPECT_EQ(u.nal_unit_types, (std::vector<unsigned>{30, 31, 20, 20, 20, 20}));
  ASSERT_EQ(u.layers.size(), 4u);
  std::vector<uint32_t> sizes;
  for (const auto& l : u.layers) {
    EXPECT_EQ(l.header.dh_type, kIDispl);
    EXPECT_EQ(l.header.dh_vertex_count_lod.size(), 4u);
    sizes.push_back(l.data.payload_size);
  }
  EXPECT_EQ(sizes, (std::vector<uint32_t>{931, 937, 927, 907}));
}

TEST(DisplacementStreams, S5IntraAndInterLayersAsTracedAndRewritten) {
  V3C_REQUIRE_STREAMS();
  const AddUnit u = check_add_unit("s5_ld_inter_acd");
  EXPECT_EQ(u.nal_unit_types, (std::vector<unsigned>{30, 31, 20, 0, 0, 20, 0, 0}));
  ASSERT_EQ(u.layers.size(), 6u);
  const auto& intra = u.layers[0].header;
  EXPECT_EQ(intra.dh_type, kIDispl);
  EXPECT_EQ(intra.dh_vertex_count_lod, (std::vector<uint32_t>{215, 645, 2580, 10320}));
  EXPECT_EQ(intra.dh_num_subblock_lod_minus1, (std::vector<uint8_t>{0, 0, 19, 79}));
  EXPECT_EQ(intra.iq_offsets[3][0][2].dh_iq_offset_second_precision, -18);
  EXPECT_EQ(u.layers[0].data.payload_size, 694u);
  const auto& inter = u.layers[1].header;
  EXPECT_EQ(inter.dh_type, kPDispl);
  EXPECT_EQ(inter.dh_displ_frm_order_cnt_lsb, 1u);
  EXPECT_EQ(inter.dh_lod_inter_flag, (std::vector<uint8_t>{1, 1, 1, 0}));
  EXPECT_EQ(u.layers[1].data.payload_size, 829u);
  EXPECT_TRUE(u.layers[2].header.dh_layer_inter_disable_flag);
}

}  // namespace
}  // namespace v3c
