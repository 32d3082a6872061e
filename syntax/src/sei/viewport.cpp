// The descriptors of viewport.hpp and their instantiations.
#include "v3c/syntax/sei/viewport.hpp"

namespace v3c {

template <class V, class S>
Status viewport_camera_parameters(V& v, S& s) {
  auto scope = v.scope("viewport_camera_parameters", "ISO/IEC 23090-5 F.2.11.1");
  TRY(v.u(10, "vcp_camera_id", s.vcp_camera_id));
  TRY(v.u(1, "vcp_cancel_flag", s.vcp_cancel_flag));
  if (s.vcp_camera_id == 0 || s.vcp_cancel_flag) return {};
  TRY(v.u(1, "vcp_persistent_flag", s.vcp_persistent_flag));
  TRY(v.u(3, "vcp_camera_type", s.vcp_camera_type));
  if (s.vcp_camera_type == 0) {
    TRY(v.u(32, "vcp_erp_horizontal_fov", s.vcp_erp_horizontal_fov));
    TRY(v.u(32, "vcp_erp_vertical_fov", s.vcp_erp_vertical_fov));
  } else if (s.vcp_camera_type == 1) {
    TRY(v.u(32, "vcp_perspective_aspect_ratio", s.vcp_perspective_aspect_ratio));
    TRY(v.u(32, "vcp_perspective_horizontal_fov", s.vcp_perspective_horizontal_fov));
  } else if (s.vcp_camera_type == 2) {
    TRY(v.u(32, "vcp_ortho_aspect_ratio", s.vcp_ortho_aspect_ratio));
    TRY(v.u(32, "vcp_ortho_horizontal_size", s.vcp_ortho_horizontal_size));
  }
  TRY(v.u(32, "vcp_clipping_near_plane", s.vcp_clipping_near_plane));
  TRY(v.u(32, "vcp_clipping_far_plane", s.vcp_clipping_far_plane));
  return {};
}

template <class V, class S>
Status viewport_position(V& v, S& s) {
  auto scope = v.scope("viewport_position", "ISO/IEC 23090-5 F.2.11.2");
  TRY(v.ue("vp_viewport_id", s.vp_viewport_id));
  TRY(v.u(1, "vp_camera_parameters_present_flag", s.vp_camera_parameters_present_flag));
  if (s.vp_camera_parameters_present_flag) TRY(v.u(10, "vp_vcp_camera_id", s.vp_vcp_camera_id));
  TRY(v.u(1, "vp_cancel_flag", s.vp_cancel_flag));
  if (s.vp_cancel_flag) return {};
  TRY(v.u(1, "vp_persistent_flag", s.vp_persistent_flag));
  for (unsigned d = 0; d < 3; ++d) TRY(v.u(32, Name("vp_position", d), s.vp_position[d]));
  TRY(sei_detail::i_n(v, 16, "vp_rotation_qx", s.vp_rotation_qx));
  TRY(sei_detail::i_n(v, 16, "vp_rotation_qy", s.vp_rotation_qy));
  TRY(sei_detail::i_n(v, 16, "vp_rotation_qz", s.vp_rotation_qz));
  TRY(v.u(1, "vp_center_view_flag", s.vp_center_view_flag));
  if (!s.vp_center_view_flag) TRY(v.u(1, "vp_left_view_flag", s.vp_left_view_flag));
  return {};
}

template Status viewport_camera_parameters(Measurer&, const ViewportCameraParameters&);
template Status viewport_camera_parameters(Reader&, ViewportCameraParameters&);
template Status viewport_camera_parameters(Writer&, const ViewportCameraParameters&);
template Status viewport_position(Measurer&, const ViewportPosition&);
template Status viewport_position(Reader&, ViewportPosition&);
template Status viewport_position(Writer&, const ViewportPosition&);

}  // namespace v3c
