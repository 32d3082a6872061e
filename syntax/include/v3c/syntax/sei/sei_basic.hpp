// The general SEI messages of the atlas sub-bitstream: user data, filler and reserved payloads
// (ISO/IEC 23002-7, referenced by ISO/IEC 23090-5), and recovery point, no reconstruction, SEI
// manifest, SEI prefix indication, active sub-bitstreams, component codec mapping, buffering
// period, atlas frame timing and time code (ISO/IEC 23090-5 F.2.2 to F.2.13).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct ReservedSeiMessage {
  Bytes reserved_sei_message_payload_byte;
  bool operator==(const ReservedSeiMessage&) const = default;
};

struct FillerPayload {
  Bytes ff_byte;  // payloadSize bytes, each 0xFF
  bool operator==(const FillerPayload&) const = default;
};

struct UserDataRegisteredItuTT35 {
  uint8_t itu_t_t35_country_code = 0;
  uint8_t itu_t_t35_country_code_extension_byte = 0;
  Bytes itu_t_t35_payload_byte;
  bool operator==(const UserDataRegisteredItuTT35&) const = default;
};

struct UserDataUnregistered {
  Bytes uuid_iso_iec_11578;  // 16 bytes
  Bytes user_data_payload_byte;
  bool operator==(const UserDataUnregistered&) const = default;
};

struct RecoveryPoint {
  int32_t recovery_afoc_cnt = 0;
  bool exact_match_flag = false;
  bool broken_link_flag = false;
  bool operator==(const RecoveryPoint&) const = default;
};

struct NoReconstruction {
  bool operator==(const NoReconstruction&) const = default;
};

struct SeiManifest {
  uint16_t manifest_num_sei_msg_types = 0;
  std::vector<uint16_t> manifest_sei_payload_type;
  std::vector<uint8_t> manifest_sei_description;
  bool operator==(const SeiManifest&) const = default;
};

struct SeiPrefixIndicationEntry {
  uint16_t num_bits_in_prefix_indication_minus1 = 0;
  std::vector<uint8_t> sei_prefix_data_bit;  // num_bits_in_prefix_indication_minus1 + 1 bits
  bool operator==(const SeiPrefixIndicationEntry&) const = default;
};

struct SeiPrefixIndication {
  uint16_t prefix_sei_payload_type = 0;
  uint8_t num_sei_prefix_indications_minus1 = 0;
  std::vector<SeiPrefixIndicationEntry> indications;  // by i
  bool operator==(const SeiPrefixIndication&) const = default;
};

struct ActiveSubBitstreams {
  bool asb_active_sub_bitstreams_cancel_flag = false;
  bool asb_active_attributes_changes_flag = false;
  bool asb_active_maps_changes_flag = false;
  bool asb_auxiliary_sub_bitstreams_active_flag = false;
  bool asb_all_attributes_active_flag = false;
  uint8_t asb_active_attribute_count_minus1 = 0;
  std::vector<uint8_t> asb_active_attribute_idx;
  bool asb_all_maps_active_flag = false;
  uint8_t asb_active_map_count_minus1 = 0;
  std::vector<uint8_t> asb_active_map_idx;
  bool operator==(const ActiveSubBitstreams&) const = default;
};

struct ComponentCodecMapping {
  bool ccm_component_codec_cancel_flag = false;
  uint8_t ccm_codec_mappings_count_minus1 = 0;
  std::vector<uint8_t> ccm_codec_id;       // by i
  std::vector<std::string> ccm_codec_4cc;  // by i (the spec indexes it by ccm_codec_id[i])
  bool operator==(const ComponentCodecMapping&) const = default;
};

struct BufferingPeriodSubLayer {
  uint8_t bp_cab_cnt_minus1 = 0;
  std::vector<uint32_t> bp_nal_initial_cab_removal_delay;  // by j
  std::vector<uint32_t> bp_nal_initial_cab_removal_offset;
  std::vector<uint32_t> bp_nal_initial_alt_cab_removal_delay;
  std::vector<uint32_t> bp_nal_initial_alt_cab_removal_offset;
  std::vector<uint32_t> bp_acl_initial_cab_removal_delay;
  std::vector<uint32_t> bp_acl_initial_cab_removal_offset;
  std::vector<uint32_t> bp_acl_initial_alt_cab_removal_delay;
  std::vector<uint32_t> bp_acl_initial_alt_cab_removal_offset;
  bool operator==(const BufferingPeriodSubLayer&) const = default;
};

struct BufferingPeriod {
  bool bp_nal_hrd_params_present_flag = false;
  bool bp_acl_hrd_params_present_flag = false;
  uint8_t bp_initial_cab_removal_delay_length_minus1 = 0;
  uint8_t bp_au_cab_removal_delay_length_minus1 = 0;
  uint8_t bp_dab_output_delay_length_minus1 = 0;
  bool bp_irap_cab_params_present_flag = false;
  uint32_t bp_cab_delay_offset = 0;
  uint32_t bp_dab_delay_offset = 0;
  bool bp_concatenation_flag = false;
  uint32_t bp_atlas_cab_removal_delay_delta_minus1 = 0;
  uint8_t bp_max_sub_layers_minus1 = 0;
  std::vector<BufferingPeriodSubLayer> sub_layers;  // by i
  bool operator==(const BufferingPeriod&) const = default;
};

struct AtlasFrameTiming {
  std::vector<uint32_t> aft_cab_removal_delay_minus1;  // by sub-layer i
  std::vector<uint32_t> aft_dab_output_delay;
  Bytes aft_payload_byte;  // the payload, when no HRD information was given to parse it
  bool operator==(const AtlasFrameTiming&) const = default;
};

struct TimeCode {
  uint32_t tc_num_units_in_tick = 0;
  uint32_t tc_time_scale = 0;
  uint8_t tc_counting_type = 0;
  bool tc_full_timestamp_flag = false;
  bool tc_discontinuity_flag = false;
  bool tc_cnt_dropped_flag = false;
  uint16_t tc_n_frames = 0;
  bool tc_seconds_flag = false;
  uint8_t tc_seconds_value = 0;
  bool tc_minutes_flag = false;
  uint8_t tc_minutes_value = 0;
  bool tc_hours_flag = false;
  uint8_t tc_hours_value = 0;
  uint8_t tc_time_offset_length = 0;
  int32_t tc_time_offset_value = 0;
  bool operator==(const TimeCode&) const = default;
};

// The lengths a buffering period gives to the atlas frame timing messages that follow it.
inline SeiHrdContext with_buffering_period(SeiHrdContext h, const BufferingPeriod& bp) {
  h.bp_max_sub_layers_minus1 = bp.bp_max_sub_layers_minus1;
  h.bp_au_cab_removal_delay_length_minus1 = bp.bp_au_cab_removal_delay_length_minus1;
  h.bp_dab_output_delay_length_minus1 = bp.bp_dab_output_delay_length_minus1;
  return h;
}

template <class V, class S>
Status reserved_message(V& v, S& s, uint64_t payloadSize);

template <class V, class S>
Status filler_payload(V& v, S& s, uint64_t payloadSize);

template <class V, class S>
Status user_data_registered_itu_t_t35(V& v, S& s, uint64_t payloadSize);

template <class V, class S>
Status user_data_unregistered(V& v, S& s, uint64_t payloadSize);

template <class V, class S>
Status recovery_point(V& v, S& s);

template <class V, class S>
Status no_reconstruction(V& v, S& /*s*/);

template <class V, class S>
Status sei_manifest(V& v, S& s);

template <class V, class S>
Status sei_prefix_indication(V& v, S& s);

template <class V, class S>
Status active_sub_bitstreams(V& v, S& s);

template <class V, class S>
Status component_codec_mapping(V& v, S& s);

template <class V, class S>
Status buffering_period(V& v, S& s);

// Without HRD information (hrd == nullptr) the lengths of the delays are unknown: the payload is
// kept as bytes, with a diagnostic.
template <class V, class S>
Status atlas_frame_timing(V& v, S& s, uint64_t payloadSize, const SeiHrdContext* hrd);

template <class V, class S>
Status time_code(V& v, S& s);

}  // namespace v3c
