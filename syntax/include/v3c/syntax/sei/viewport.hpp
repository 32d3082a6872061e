// The viewport SEI messages (ISO/IEC 23090-5 F.2.11): viewport camera parameters and viewport
// position. fl(32) values are kept as their IEEE 754 bits, so that rewriting is exact; read them
// with sei_detail::as_float.
#pragma once

#include <array>
#include <cstdint>

#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct ViewportCameraParameters {
  uint16_t vcp_camera_id = 0;
  bool vcp_cancel_flag = false;
  bool vcp_persistent_flag = false;
  uint8_t vcp_camera_type = 0;  // 0 equirectangular, 1 perspective, 2 orthographic
  uint32_t vcp_erp_horizontal_fov = 0;
  uint32_t vcp_erp_vertical_fov = 0;
  uint32_t vcp_perspective_aspect_ratio = 0;  // fl(32)
  uint32_t vcp_perspective_horizontal_fov = 0;
  uint32_t vcp_ortho_aspect_ratio = 0;     // fl(32)
  uint32_t vcp_ortho_horizontal_size = 0;  // fl(32)
  uint32_t vcp_clipping_near_plane = 0;    // fl(32)
  uint32_t vcp_clipping_far_plane = 0;     // fl(32)
  bool operator==(const ViewportCameraParameters&) const = default;
};

struct ViewportPosition {
  uint32_t vp_viewport_id = 0;
  bool vp_camera_parameters_present_flag = false;
  uint16_t vp_vcp_camera_id = 0;
  bool vp_cancel_flag = false;
  bool vp_persistent_flag = false;
  std::array<uint32_t, 3> vp_position{};  // fl(32)
  int16_t vp_rotation_qx = 0;
  int16_t vp_rotation_qy = 0;
  int16_t vp_rotation_qz = 0;
  bool vp_center_view_flag = false;
  bool vp_left_view_flag = false;
  bool operator==(const ViewportPosition&) const = default;
};

template <class V, class S>
Status viewport_camera_parameters(V& v, S& s);

template <class V, class S>
Status viewport_position(V& v, S& s);

}  // namespace v3c
