#include "v3c/syntax/v3c/names.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <utility>

namespace v3c::names {
namespace {

template <std::size_t N>
const char* lookup(const std::array<const char*, N>& table, uint64_t v) {
  return v < N ? table[v] : nullptr;
}

template <std::size_t N>
const char* lookup_pairs(const std::array<std::pair<uint64_t, const char*>, N>& table, uint64_t v) {
  for (const auto& [k, name] : table)
    if (k == v) return name;
  return nullptr;
}

constexpr std::array<const char*, 9> kV3cUnitTypes = {"V3C_VPS", "V3C_AD",  "V3C_OVD",
                                                      "V3C_GVD", "V3C_AVD", "V3C_PVD",
                                                      "V3C_CAD", "V3C_BMD", "V3C_ADD"};

constexpr std::array<const char*, 64> kAtlasNal = {"NAL_TRAIL_N",
                                                   "NAL_TRAIL_R",
                                                   "NAL_TSA_N",
                                                   "NAL_TSA_R",
                                                   "NAL_STSA_N",
                                                   "NAL_STSA_R",
                                                   "NAL_RADL_N",
                                                   "NAL_RADL_R",
                                                   "NAL_RASL_N",
                                                   "NAL_RASL_R",
                                                   "NAL_SKIP_N",
                                                   "NAL_SKIP_R",
                                                   "NAL_RSV_ACL_N12",
                                                   "NAL_RSV_ACL_R13",
                                                   "NAL_RSV_ACL_N14",
                                                   "NAL_RSV_ACL_R15",
                                                   "NAL_BLA_W_LP",
                                                   "NAL_BLA_W_RADL",
                                                   "NAL_BLA_N_LP",
                                                   "NAL_GBLA_W_LP",
                                                   "NAL_GBLA_W_RADL",
                                                   "NAL_GBLA_N_LP",
                                                   "NAL_IDR_W_RADL",
                                                   "NAL_IDR_N_LP",
                                                   "NAL_GIDR_W_RADL",
                                                   "NAL_GIDR_N_LP",
                                                   "NAL_CRA",
                                                   "NAL_GCRA",
                                                   "NAL_RSV_IRAP_ACL_28",
                                                   "NAL_RSV_IRAP_ACL_29",
                                                   "NAL_RSV_ACL_30",
                                                   "NAL_RSV_ACL_31",
                                                   "NAL_RSV_ACL_32",
                                                   "NAL_RSV_ACL_33",
                                                   "NAL_RSV_ACL_34",
                                                   "NAL_RSV_ACL_35",
                                                   "NAL_ASPS",
                                                   "NAL_AFPS",
                                                   "NAL_AUD",
                                                   "NAL_V3C_AUD",
                                                   "NAL_EOS",
                                                   "NAL_EOB",
                                                   "NAL_FD",
                                                   "NAL_PREFIX_NSEI",
                                                   "NAL_SUFFIX_NSEI",
                                                   "NAL_PREFIX_ESEI",
                                                   "NAL_SUFFIX_ESEI",
                                                   "NAL_AAPS",
                                                   "NAL_RSV_NACL_48",
                                                   "NAL_RSV_NACL_49",
                                                   "NAL_RSV_NACL_50",
                                                   "NAL_RSV_NACL_51",
                                                   "NAL_RSV_NACL_52",
                                                   "NAL_UNSPEC_53",
                                                   "NAL_UNSPEC_54",
                                                   "NAL_UNSPEC_55",
                                                   "NAL_UNSPEC_56",
                                                   "NAL_UNSPEC_57",
                                                   "NAL_UNSPEC_58",
                                                   "NAL_UNSPEC_59",
                                                   "NAL_UNSPEC_60",
                                                   "NAL_UNSPEC_61",
                                                   "NAL_UNSPEC_62",
                                                   "NAL_UNSPEC_63"};

// Base-mesh and AC-displacement NAL unit types share the layout; only 30, 31 differ.
constexpr std::array<const char*, 64> kMeshNalCommon = {
    "NAL_TRAIL_N",     "NAL_TRAIL_R",     "NAL_TSA_N",       "NAL_TSA_R",       "NAL_STSA_N",
    "NAL_STSA_R",      "NAL_RADL_N",      "NAL_RADL_R",      "NAL_RASL_N",      "NAL_RASL_R",
    "NAL_SKIP_N",      "NAL_SKIP_R",      "NAL_RSV_ACL_N12", "NAL_RSV_ACL_R13", "NAL_RSV_ACL_N14",
    "NAL_RSV_ACL_R15", "NAL_BLA_W_LP",    "NAL_BLA_W_RADL",  "NAL_BLA_N_LP",    "NAL_IDR_W_RADL",
    "NAL_IDR_N_LP",    "NAL_CRA",         "NAL_RSV_IRAP_22", "NAL_RSV_IRAP_23", "NAL_RSV_24",
    "NAL_RSV_25",      "NAL_RSV_26",      "NAL_RSV_27",      "NAL_RSV_28",      "NAL_RSV_29",
    nullptr,           nullptr,           "NAL_AUD",         "NAL_EOS",         "NAL_EOB",
    "NAL_FD",          "NAL_PREFIX_NSEI", "NAL_SUFFIX_NSEI", "NAL_PREFIX_ESEI", "NAL_SUFFIX_ESEI",
    "NAL_RSV_NVCL_40", "NAL_RSV_NVCL_41", "NAL_RSV_NVCL_42", "NAL_RSV_NVCL_43", "NAL_RSV_NVCL_44",
    "NAL_UNSPEC_45",   "NAL_UNSPEC_46",   "NAL_UNSPEC_47",   "NAL_UNSPEC_48",   "NAL_UNSPEC_49",
    "NAL_UNSPEC_50",   "NAL_UNSPEC_51",   "NAL_UNSPEC_52",   "NAL_UNSPEC_53",   "NAL_UNSPEC_54",
    "NAL_UNSPEC_55",   "NAL_UNSPEC_56",   "NAL_UNSPEC_57",   "NAL_UNSPEC_58",   "NAL_UNSPEC_59",
    "NAL_UNSPEC_60",   "NAL_UNSPEC_61",   "NAL_UNSPEC_62",   "NAL_UNSPEC_63"};

// ITU-T H.265 Table 7-1.
constexpr std::array<const char*, 64> kHevcNal = {
    "TRAIL_N",        "TRAIL_R",     "TSA_N",          "TSA_R",          "STSA_N",
    "STSA_R",         "RADL_N",      "RADL_R",         "RASL_N",         "RASL_R",
    "RSV_VCL_N10",    "RSV_VCL_R11", "RSV_VCL_N12",    "RSV_VCL_R13",    "RSV_VCL_N14",
    "RSV_VCL_R15",    "BLA_W_LP",    "BLA_W_RADL",     "BLA_N_LP",       "IDR_W_RADL",
    "IDR_N_LP",       "CRA_NUT",     "RSV_IRAP_VCL22", "RSV_IRAP_VCL23", "RSV_VCL24",
    "RSV_VCL25",      "RSV_VCL26",   "RSV_VCL27",      "RSV_VCL28",      "RSV_VCL29",
    "RSV_VCL30",      "RSV_VCL31",   "VPS_NUT",        "SPS_NUT",        "PPS_NUT",
    "AUD_NUT",        "EOS_NUT",     "EOB_NUT",        "FD_NUT",         "PREFIX_SEI_NUT",
    "SUFFIX_SEI_NUT", "RSV_NVCL41",  "RSV_NVCL42",     "RSV_NVCL43",     "RSV_NVCL44",
    "RSV_NVCL45",     "RSV_NVCL46",  "RSV_NVCL47",     "UNSPEC48",       "UNSPEC49",
    "UNSPEC50",       "UNSPEC51",    "UNSPEC52",       "UNSPEC53",       "UNSPEC54",
    "UNSPEC55",       "UNSPEC56",    "UNSPEC57",       "UNSPEC58",       "UNSPEC59",
    "UNSPEC60",       "UNSPEC61",    "UNSPEC62",       "UNSPEC63"};

// ITU-T H.264 Table 7-1.
constexpr std::array<const char*, 32> kAvcNal = {"UNSPEC0",    "SLICE_NON_IDR",
                                                 "SLICE_DPA",  "SLICE_DPB",
                                                 "SLICE_DPC",  "SLICE_IDR",
                                                 "SEI",        "SPS",
                                                 "PPS",        "AUD",
                                                 "END_OF_SEQ", "END_OF_STREAM",
                                                 "FILLER",     "SPS_EXT",
                                                 "PREFIX_NAL", "SUBSET_SPS",
                                                 "DPS",        "RSV17",
                                                 "RSV18",      "AUX_SLICE",
                                                 "SLICE_EXT",  "SLICE_EXT_DEPTH",
                                                 "RSV22",      "RSV23",
                                                 "UNSPEC24",   "UNSPEC25",
                                                 "UNSPEC26",   "UNSPEC27",
                                                 "UNSPEC28",   "UNSPEC29",
                                                 "UNSPEC30",   "UNSPEC31"};

// ITU-T H.266 Table 5.
constexpr std::array<const char*, 32> kVvcNal = {
    "TRAIL_NUT",      "STSA_NUT",   "RADL_NUT",    "RASL_NUT",    "RSV_VCL_4", "RSV_VCL_5",
    "RSV_VCL_6",      "IDR_W_RADL", "IDR_N_LP",    "CRA_NUT",     "GDR_NUT",   "RSV_IRAP_11",
    "OPI_NUT",        "DCI_NUT",    "VPS_NUT",     "SPS_NUT",     "PPS_NUT",   "PREFIX_APS_NUT",
    "SUFFIX_APS_NUT", "PH_NUT",     "AUD_NUT",     "EOS_NUT",     "EOB_NUT",   "PREFIX_SEI_NUT",
    "SUFFIX_SEI_NUT", "FD_NUT",     "RSV_NVCL_26", "RSV_NVCL_27", "UNSPEC_28", "UNSPEC_29",
    "UNSPEC_30",      "UNSPEC_31"};

constexpr std::array<std::pair<uint64_t, const char*>, 7> kCodecGroups = {{
    {0, "AVC Progressive High"},
    {1, "HEVC Main10"},
    {2, "HEVC 4:4:4"},
    {3, "VVC Main10"},
    {4, "HEVC Main"},
    {15, "MP4RA (V-DMC)"},
    {127, "MP4RA"},
}};

constexpr std::array<std::pair<uint64_t, const char*>, 6> kToolsets = {{
    {0, "V-PCC Basic"},
    {1, "V-PCC Extended"},
    {64, "MIV Main"},
    {65, "MIV Extended"},
    {128, "V-DMC toolset 0"},
    {129, "V-DMC toolset 1"},
}};

constexpr std::array<std::pair<uint64_t, const char*>, 5> kReconstructions = {{
    {0, "Rec0"},
    {1, "Rec1"},
    {2, "Rec2"},
    {3, "Rec3"},
    {255, "Rec Unconstrained"},
}};

constexpr std::array<const char*, 5> kVpsExtensionTypes = {
    "VPS_EXT_UNSPECIFIED", "VPS_EXT_PACKED", "VPS_EXT_MIV", "VPS_EXT_MIV2", "VPS_EXT_VDMC"};

constexpr std::array<const char*, 5> kAttributeTypes = {
    "ATTR_TEXTURE", "ATTR_MATERIAL_ID", "ATTR_TRANSPARENCY", "ATTR_REFLECTANCE", "ATTR_NORMAL"};

constexpr std::array<const char*, 16> kMeshAttributeTypes = {
    "COLOR",       "MATERIALID", "TRANSPARENCY", "REFLECTANCE", "NORMAL", "TEXCOORD",
    "FACEGROUPID", nullptr,      nullptr,        nullptr,       nullptr,  nullptr,
    nullptr,       nullptr,      nullptr,        "UNSPECIFIED"};

}  // namespace

const char* v3c_unit_type(uint64_t v) { return lookup(kV3cUnitTypes, v); }
const char* atlas_nal_unit_type(uint64_t v) { return lookup(kAtlasNal, v); }
const char* common_atlas_nal_unit_type(uint64_t v) {
  return v >= 48 && v <= 52 ? nullptr : lookup(kAtlasNal, v);
}
const char* basemesh_nal_unit_type(uint64_t v) {
  if (v == 30) return "NAL_BMSPS";
  if (v == 31) return "NAL_BMFPS";
  return lookup(kMeshNalCommon, v);
}
const char* displacement_nal_unit_type(uint64_t v) {
  if (v == 30) return "NAL_DSPS";
  if (v == 31) return "NAL_DFPS";
  return lookup(kMeshNalCommon, v);
}
const char* hevc_nal_unit_type(uint64_t v) { return lookup(kHevcNal, v); }
const char* avc_nal_unit_type(uint64_t v) { return lookup(kAvcNal, v); }
const char* vvc_nal_unit_type(uint64_t v) { return lookup(kVvcNal, v); }
namespace {

constexpr std::array<std::pair<uint64_t, const char*>, 3> kNonVideoCodecGroups = {{
    {0, "base mesh Main"},
    {1, "base mesh Main, AC displacement Main"},
    {7, "non-video MP4RA"},
}};

bool is_video_codec_group(uint64_t v) { return v <= 4 || v == 15; }

}  // namespace

const char* codec_group(uint64_t v) {
  if (const char* plain = lookup_pairs(kCodecGroups, v)) return plain;
  // The two codes of V-DMC (names.hpp), named once.
  static const std::array<std::string, 128> composite = [] {
    std::array<std::string, 128> out;
    for (uint64_t idc = 16; idc < 128; ++idc) {
      const char* video = lookup_pairs(kCodecGroups, vdmc_video_codec_group(idc));
      const char* non_video = lookup_pairs(kNonVideoCodecGroups, vdmc_non_video_codec_group(idc));
      if (video && non_video && is_video_codec_group(vdmc_video_codec_group(idc)))
        out[idc] = std::string(video) + "; " + non_video;
    }
    return out;
  }();
  return v < composite.size() && !composite[v].empty() ? composite[v].c_str() : nullptr;
}

bool is_specified_codec_group(uint64_t idc, bool vdmc) {
  if (!vdmc) return idc <= 4 || idc == 127;
  return is_video_codec_group(vdmc_video_codec_group(idc)) &&
         lookup_pairs(kNonVideoCodecGroups, vdmc_non_video_codec_group(idc)) != nullptr;
}
const char* toolset(uint64_t v) { return lookup_pairs(kToolsets, v); }
const char* reconstruction(uint64_t v) { return lookup_pairs(kReconstructions, v); }
const char* vps_extension_type(uint64_t v) { return lookup(kVpsExtensionTypes, v); }
const char* attribute_type(uint64_t v) { return lookup(kAttributeTypes, v); }
const char* mesh_attribute_type(uint64_t v) { return lookup(kMeshAttributeTypes, v); }
const char* pin_region_type(uint64_t v) { return v >= 2 && v <= 5 ? v3c_unit_type(v) : nullptr; }

}  // namespace v3c::names
