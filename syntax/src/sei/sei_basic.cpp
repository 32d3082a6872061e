// The descriptors of sei_basic.hpp and their instantiations.
#include "v3c/syntax/sei/sei_basic.hpp"

namespace v3c {

template <class V, class S>
Status reserved_message(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("reserved_message", "ISO/IEC 23002-7");
  return sei_detail::rest_of_payload(v, "reserved_sei_message_payload_byte",
                                     s.reserved_sei_message_payload_byte, payloadSize, 0);
}

template <class V, class S>
Status filler_payload(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("filler_payload", "ISO/IEC 23002-7");
  TRY(sei_detail::rest_of_payload(v, "ff_byte", s.ff_byte, payloadSize, 0));
  if constexpr (V::reading) {
    for (const uint8_t b : s.ff_byte.view()) {
      if (b == 0xFF) continue;
      v.diagnose(Severity::error, "filler-payload-byte",
                 "ff_byte shall be 0xFF, a byte of the filler payload is " + std::to_string(b));
      break;
    }
  }
  return {};
}

template <class V, class S>
Status user_data_registered_itu_t_t35(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("user_data_registered_itu_t_t35", "ISO/IEC 23002-7");
  TRY(v.u(8, "itu_t_t35_country_code", s.itu_t_t35_country_code));
  uint64_t used = 1;
  if (s.itu_t_t35_country_code == 0xFF) {
    TRY(v.u(8, "itu_t_t35_country_code_extension_byte", s.itu_t_t35_country_code_extension_byte));
    used = 2;
  }
  return sei_detail::rest_of_payload(v, "itu_t_t35_payload_byte", s.itu_t_t35_payload_byte,
                                     payloadSize, used);
}

template <class V, class S>
Status user_data_unregistered(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("user_data_unregistered", "ISO/IEC 23002-7");
  TRY(v.bytes("uuid_iso_iec_11578", s.uuid_iso_iec_11578, 16));
  return sei_detail::rest_of_payload(v, "user_data_payload_byte", s.user_data_payload_byte,
                                     payloadSize, 16);
}

template <class V, class S>
Status recovery_point(V& v, S& s) {
  auto scope = v.scope("recovery_point", "ISO/IEC 23090-5 F.2.2");
  TRY(v.se("recovery_afoc_cnt", s.recovery_afoc_cnt));
  TRY(v.u(1, "exact_match_flag", s.exact_match_flag));
  TRY(v.u(1, "broken_link_flag", s.broken_link_flag));
  return {};
}

template <class V, class S>
Status no_reconstruction(V& v, S& /*s*/) {
  auto scope = v.scope("no_reconstruction", "ISO/IEC 23090-5 F.2.3");
  return {};
}

template <class V, class S>
Status sei_manifest(V& v, S& s) {
  auto scope = v.scope("sei_manifest", "ISO/IEC 23090-5 F.2.4");
  TRY(v.u(16, "manifest_num_sei_msg_types", s.manifest_num_sei_msg_types));
  TRY(v.resize(s.manifest_sei_payload_type, s.manifest_num_sei_msg_types, 24,
               "manifest_num_sei_msg_types"));
  TRY(v.resize(s.manifest_sei_description, s.manifest_num_sei_msg_types, 0,
               "manifest_num_sei_msg_types"));
  for (unsigned i = 0; i < s.manifest_num_sei_msg_types; ++i) {
    TRY(v.u(16, Name("manifest_sei_payload_type", i), s.manifest_sei_payload_type[i],
            names::sei_payload_type));
    TRY(v.u(8, Name("manifest_sei_description", i), s.manifest_sei_description[i]));
  }
  return {};
}

template <class V, class S>
Status sei_prefix_indication(V& v, S& s) {
  auto scope = v.scope("sei_prefix_indication", "ISO/IEC 23090-5 F.2.5");
  TRY(v.u(16, "prefix_sei_payload_type", s.prefix_sei_payload_type, names::sei_payload_type));
  TRY(v.u(8, "num_sei_prefix_indications_minus1", s.num_sei_prefix_indications_minus1));
  TRY(v.resize(s.indications, s.num_sei_prefix_indications_minus1 + 1u, 17,
               "num_sei_prefix_indications_minus1"));
  for (unsigned i = 0; i <= s.num_sei_prefix_indications_minus1; ++i) {
    auto& e = s.indications[i];
    TRY(v.u(16, Name("num_bits_in_prefix_indication_minus1", i),
            e.num_bits_in_prefix_indication_minus1));
    const unsigned bits = e.num_bits_in_prefix_indication_minus1 + 1u;
    TRY(v.resize(e.sei_prefix_data_bit, bits, 1, "num_bits_in_prefix_indication_minus1"));
    for (unsigned j = 0; j < bits; ++j)
      TRY(v.u(1, Name("sei_prefix_data_bit", i, j), e.sei_prefix_data_bit[j]));
    const auto k = static_cast<unsigned>((8 - (v.position() & 7)) & 7);
    if (k) {
      uint8_t ones = static_cast<uint8_t>((1u << k) - 1);
      TRY(v.fixed(k, "byte_alignment_bit_equal_to_one", ones, (1u << k) - 1));
    }
  }
  return {};
}

template <class V, class S>
Status active_sub_bitstreams(V& v, S& s) {
  auto scope = v.scope("active_sub_bitstreams", "ISO/IEC 23090-5 F.2.6");
  TRY(v.u(1, "asb_active_sub_bitstreams_cancel_flag", s.asb_active_sub_bitstreams_cancel_flag));
  if (s.asb_active_sub_bitstreams_cancel_flag) return {};
  TRY(v.u(1, "asb_active_attributes_changes_flag", s.asb_active_attributes_changes_flag));
  TRY(v.u(1, "asb_active_maps_changes_flag", s.asb_active_maps_changes_flag));
  TRY(v.u(1, "asb_auxiliary_sub_bitstreams_active_flag",
          s.asb_auxiliary_sub_bitstreams_active_flag));
  if (s.asb_active_attributes_changes_flag) {
    TRY(v.u(1, "asb_all_attributes_active_flag", s.asb_all_attributes_active_flag));
    if (!s.asb_all_attributes_active_flag) {
      TRY(v.u(7, "asb_active_attribute_count_minus1", s.asb_active_attribute_count_minus1));
      TRY(v.resize(s.asb_active_attribute_idx, s.asb_active_attribute_count_minus1 + 1u, 7,
                   "asb_active_attribute_count_minus1"));
      for (unsigned i = 0; i <= s.asb_active_attribute_count_minus1; ++i)
        TRY(v.u(7, Name("asb_active_attribute_idx", i), s.asb_active_attribute_idx[i]));
    }
  }
  if (s.asb_active_maps_changes_flag) {
    TRY(v.u(1, "asb_all_maps_active_flag", s.asb_all_maps_active_flag));
    if (!s.asb_all_maps_active_flag) {
      TRY(v.u(4, "asb_active_map_count_minus1", s.asb_active_map_count_minus1));
      TRY(v.resize(s.asb_active_map_idx, s.asb_active_map_count_minus1 + 1u, 4,
                   "asb_active_map_count_minus1"));
      for (unsigned i = 0; i <= s.asb_active_map_count_minus1; ++i)
        TRY(v.u(4, Name("asb_active_map_idx", i), s.asb_active_map_idx[i]));
    }
  }
  return {};
}

template <class V, class S>
Status component_codec_mapping(V& v, S& s) {
  auto scope = v.scope("component_codec_mapping", "ISO/IEC 23090-5 F.2.7");
  TRY(v.u(1, "ccm_component_codec_cancel_flag", s.ccm_component_codec_cancel_flag));
  if (s.ccm_component_codec_cancel_flag) return {};
  TRY(v.u(8, "ccm_codec_mappings_count_minus1", s.ccm_codec_mappings_count_minus1));
  const unsigned count = s.ccm_codec_mappings_count_minus1 + 1u;
  TRY(v.resize(s.ccm_codec_id, count, 16, "ccm_codec_mappings_count_minus1"));
  TRY(v.resize(s.ccm_codec_4cc, count, 0, "ccm_codec_mappings_count_minus1"));
  for (unsigned i = 0; i < count; ++i) {
    TRY(v.u(8, Name("ccm_codec_id", i), s.ccm_codec_id[i]));
    TRY(sei_detail::st(v, Name("ccm_codec_4cc", s.ccm_codec_id[i]), s.ccm_codec_4cc[i]));
  }
  return {};
}

template <class V, class S>
Status buffering_period(V& v, S& s) {
  auto scope = v.scope("buffering_period", "ISO/IEC 23090-5 F.2.9");
  TRY(v.u(1, "bp_nal_hrd_params_present_flag", s.bp_nal_hrd_params_present_flag));
  TRY(v.u(1, "bp_acl_hrd_params_present_flag", s.bp_acl_hrd_params_present_flag));
  TRY(v.u(5, "bp_initial_cab_removal_delay_length_minus1",
          s.bp_initial_cab_removal_delay_length_minus1));
  TRY(v.u(5, "bp_au_cab_removal_delay_length_minus1", s.bp_au_cab_removal_delay_length_minus1));
  TRY(v.u(5, "bp_dab_output_delay_length_minus1", s.bp_dab_output_delay_length_minus1));
  TRY(v.u(1, "bp_irap_cab_params_present_flag", s.bp_irap_cab_params_present_flag));
  const unsigned au_bits = s.bp_au_cab_removal_delay_length_minus1 + 1u;
  if (s.bp_irap_cab_params_present_flag) {
    TRY(v.u(au_bits, "bp_cab_delay_offset", s.bp_cab_delay_offset));
    TRY(v.u(s.bp_dab_output_delay_length_minus1 + 1u, "bp_dab_delay_offset",
            s.bp_dab_delay_offset));
  }
  TRY(v.u(1, "bp_concatenation_flag", s.bp_concatenation_flag));
  TRY(v.u(au_bits, "bp_atlas_cab_removal_delay_delta_minus1",
          s.bp_atlas_cab_removal_delay_delta_minus1));
  TRY(v.u(3, "bp_max_sub_layers_minus1", s.bp_max_sub_layers_minus1));
  TRY(v.resize(s.sub_layers, s.bp_max_sub_layers_minus1 + 1u, 3, "bp_max_sub_layers_minus1"));
  const unsigned bits = s.bp_initial_cab_removal_delay_length_minus1 + 1u;
  const bool alt = s.bp_irap_cab_params_present_flag;
  for (unsigned i = 0; i <= s.bp_max_sub_layers_minus1; ++i) {
    auto& l = s.sub_layers[i];
    TRY(v.u(3, Name("bp_cab_cnt_minus1", i), l.bp_cab_cnt_minus1));
    const unsigned cnt = l.bp_cab_cnt_minus1 + 1u;
    if (s.bp_nal_hrd_params_present_flag) {
      TRY(v.resize(l.bp_nal_initial_cab_removal_delay, cnt, 2 * bits, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_nal_initial_cab_removal_offset, cnt, 0, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_nal_initial_alt_cab_removal_delay, alt ? cnt : 0, 0, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_nal_initial_alt_cab_removal_offset, alt ? cnt : 0, 0, "bp_cab_cnt_minus1"));
      for (unsigned j = 0; j < cnt; ++j) {
        TRY(v.u(bits, Name("bp_nal_initial_cab_removal_delay", i, j),
                l.bp_nal_initial_cab_removal_delay[j]));
        TRY(v.u(bits, Name("bp_nal_initial_cab_removal_offset", i, j),
                l.bp_nal_initial_cab_removal_offset[j]));
        if (alt) {
          TRY(v.u(bits, Name("bp_nal_initial_alt_cab_removal_delay", i, j),
                  l.bp_nal_initial_alt_cab_removal_delay[j]));
          TRY(v.u(bits, Name("bp_nal_initial_alt_cab_removal_offset", i, j),
                  l.bp_nal_initial_alt_cab_removal_offset[j]));
        }
      }
    }
    if (s.bp_acl_hrd_params_present_flag) {
      TRY(v.resize(l.bp_acl_initial_cab_removal_delay, cnt, 2 * bits, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_acl_initial_cab_removal_offset, cnt, 0, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_acl_initial_alt_cab_removal_delay, alt ? cnt : 0, 0, "bp_cab_cnt_minus1"));
      TRY(v.resize(l.bp_acl_initial_alt_cab_removal_offset, alt ? cnt : 0, 0, "bp_cab_cnt_minus1"));
      for (unsigned j = 0; j < cnt; ++j) {
        TRY(v.u(bits, Name("bp_acl_initial_cab_removal_delay", i, j),
                l.bp_acl_initial_cab_removal_delay[j]));
        TRY(v.u(bits, Name("bp_acl_initial_cab_removal_offset", i, j),
                l.bp_acl_initial_cab_removal_offset[j]));
        if (alt) {
          TRY(v.u(bits, Name("bp_acl_initial_alt_cab_removal_delay", i, j),
                  l.bp_acl_initial_alt_cab_removal_delay[j]));
          TRY(v.u(bits, Name("bp_acl_initial_alt_cab_removal_offset", i, j),
                  l.bp_acl_initial_alt_cab_removal_offset[j]));
        }
      }
    }
  }
  return {};
}

template <class V, class S>
Status atlas_frame_timing(V& v, S& s, uint64_t payloadSize, const SeiHrdContext* hrd) {
  auto scope = v.scope("atlas_frame_timing", "ISO/IEC 23090-5 F.2.10");
  if (!hrd) {
    v.diagnose(Severity::warning, "sei-context-missing",
               "atlas_frame_timing needs the HRD of the active ASPS and the buffering period in "
               "force; without them its payload is kept as bytes");
    return sei_detail::rest_of_payload(v, "aft_payload_byte", s.aft_payload_byte, payloadSize, 0);
  }
  if (!hrd->CabDabDelaysPresentFlag) return {};
  const unsigned layers = hrd->bp_max_sub_layers_minus1 + 1u;
  const unsigned cab_bits = hrd->bp_au_cab_removal_delay_length_minus1 + 1u;
  const unsigned dab_bits = hrd->bp_dab_output_delay_length_minus1 + 1u;
  TRY(v.resize(s.aft_cab_removal_delay_minus1, layers, cab_bits + dab_bits,
               "bp_max_sub_layers_minus1"));
  TRY(v.resize(s.aft_dab_output_delay, layers, 0, "bp_max_sub_layers_minus1"));
  for (unsigned i = 0; i < layers; ++i) {
    TRY(v.u(cab_bits, Name("aft_cab_removal_delay_minus1", i), s.aft_cab_removal_delay_minus1[i]));
    TRY(v.u(dab_bits, Name("aft_dab_output_delay", i), s.aft_dab_output_delay[i]));
  }
  return {};
}

template <class V, class S>
Status time_code(V& v, S& s) {
  auto scope = v.scope("time_code", "ISO/IEC 23090-5 F.2.13");
  TRY(v.u(32, "tc_num_units_in_tick", s.tc_num_units_in_tick));
  TRY(v.u(32, "tc_time_scale", s.tc_time_scale));
  TRY(v.u(5, "tc_counting_type", s.tc_counting_type));
  TRY(v.u(1, "tc_full_timestamp_flag", s.tc_full_timestamp_flag));
  TRY(v.u(1, "tc_discontinuity_flag", s.tc_discontinuity_flag));
  TRY(v.u(1, "tc_cnt_dropped_flag", s.tc_cnt_dropped_flag));
  TRY(v.u(9, "tc_n_frames", s.tc_n_frames));
  if (s.tc_full_timestamp_flag) {
    TRY(v.u(6, "tc_seconds_value", s.tc_seconds_value));
    TRY(v.u(6, "tc_minutes_value", s.tc_minutes_value));
    TRY(v.u(5, "tc_hours_value", s.tc_hours_value));
  } else {
    TRY(v.u(1, "tc_seconds_flag", s.tc_seconds_flag));
    if (s.tc_seconds_flag) {
      TRY(v.u(6, "tc_seconds_value", s.tc_seconds_value));
      TRY(v.u(1, "tc_minutes_flag", s.tc_minutes_flag));
      if (s.tc_minutes_flag) {
        TRY(v.u(6, "tc_minutes_value", s.tc_minutes_value));
        TRY(v.u(1, "tc_hours_flag", s.tc_hours_flag));
        if (s.tc_hours_flag) TRY(v.u(5, "tc_hours_value", s.tc_hours_value));
      }
    }
  }
  TRY(v.u(5, "tc_time_offset_length", s.tc_time_offset_length));
  if (s.tc_time_offset_length > 0)
    TRY(sei_detail::i_n(v, s.tc_time_offset_length, "tc_time_offset_value",
                        s.tc_time_offset_value));
  return {};
}

template Status active_sub_bitstreams(Measurer&, const ActiveSubBitstreams&);
template Status active_sub_bitstreams(Reader&, ActiveSubBitstreams&);
template Status active_sub_bitstreams(Writer&, const ActiveSubBitstreams&);
template Status atlas_frame_timing(Measurer&, const AtlasFrameTiming&, uint64_t,
                                   const SeiHrdContext*);
template Status atlas_frame_timing(Reader&, AtlasFrameTiming&, uint64_t, const SeiHrdContext*);
template Status atlas_frame_timing(Writer&, const AtlasFrameTiming&, uint64_t,
                                   const SeiHrdContext*);
template Status buffering_period(Measurer&, const BufferingPeriod&);
template Status buffering_period(Reader&, BufferingPeriod&);
template Status buffering_period(Writer&, const BufferingPeriod&);
template Status component_codec_mapping(Measurer&, const ComponentCodecMapping&);
template Status component_codec_mapping(Reader&, ComponentCodecMapping&);
template Status component_codec_mapping(Writer&, const ComponentCodecMapping&);
template Status filler_payload(Measurer&, const FillerPayload&, uint64_t);
template Status filler_payload(Reader&, FillerPayload&, uint64_t);
template Status filler_payload(Writer&, const FillerPayload&, uint64_t);
template Status no_reconstruction(Measurer&, const NoReconstruction&);
template Status no_reconstruction(Reader&, NoReconstruction&);
template Status no_reconstruction(Writer&, const NoReconstruction&);
template Status recovery_point(Measurer&, const RecoveryPoint&);
template Status recovery_point(Reader&, RecoveryPoint&);
template Status recovery_point(Writer&, const RecoveryPoint&);
template Status reserved_message(Measurer&, const ReservedSeiMessage&, uint64_t);
template Status reserved_message(Reader&, ReservedSeiMessage&, uint64_t);
template Status reserved_message(Writer&, const ReservedSeiMessage&, uint64_t);
template Status sei_manifest(Measurer&, const SeiManifest&);
template Status sei_manifest(Reader&, SeiManifest&);
template Status sei_manifest(Writer&, const SeiManifest&);
template Status sei_prefix_indication(Measurer&, const SeiPrefixIndication&);
template Status sei_prefix_indication(Reader&, SeiPrefixIndication&);
template Status sei_prefix_indication(Writer&, const SeiPrefixIndication&);
template Status time_code(Measurer&, const TimeCode&);
template Status time_code(Reader&, TimeCode&);
template Status time_code(Writer&, const TimeCode&);
template Status user_data_registered_itu_t_t35(Measurer&, const UserDataRegisteredItuTT35&,
                                               uint64_t);
template Status user_data_registered_itu_t_t35(Reader&, UserDataRegisteredItuTT35&, uint64_t);
template Status user_data_registered_itu_t_t35(Writer&, const UserDataRegisteredItuTT35&, uint64_t);
template Status user_data_unregistered(Measurer&, const UserDataUnregistered&, uint64_t);
template Status user_data_unregistered(Reader&, UserDataUnregistered&, uint64_t);
template Status user_data_unregistered(Writer&, const UserDataUnregistered&, uint64_t);

}  // namespace v3c
