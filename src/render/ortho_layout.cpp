#include "render/ortho_layout.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace airclay {

CameraView orthographic_view(PaneKind kind, const Bounds& frame, double aspect) {
  const glm::dvec3 c = to_glm(frame.center());
  const glm::dvec3 size = to_glm(frame.size());
  glm::dvec3 forward, up;
  double half_w = 0, half_h = 0;
  switch (kind) {
    case PaneKind::Side:
      forward = {-1, 0, 0};
      up = {0, 1, 0};
      half_w = size.z / 2;
      half_h = size.y / 2;
      break;
    case PaneKind::Top:
      forward = {0, -1, 0};
      up = {0, 0, -1};
      half_w = size.x / 2;
      half_h = size.z / 2;
      break;
    default:
      forward = {0, 0, -1};
      up = {0, 1, 0};
      half_w = size.x / 2;
      half_h = size.y / 2;
      break;
  }
  const double s = std::max({half_w / aspect, half_h, 1.0}) * 1.08;  // a margin around the volume
  const double depth = glm::length(size) + 10.0;
  CameraView v;
  v.eye = c - forward * depth;
  v.view = glm::lookAt(v.eye, c, up);
  v.projection = glm::ortho(-s * aspect, s * aspect, -s, s, 1.0, 2 * depth + 10.0);
  v.projection[1][1] *= -1.0;  // Vulkan clip space has y pointing down
  return v;
}

std::vector<Pane> ortho_cue_panes(VkExtent2D extent, const CameraState& perspective, const Bounds& visible) {
  const uint32_t top_h = std::max(1u, uint32_t(extent.height * kOrthoRowFraction));
  const uint32_t col_w = std::max(1u, extent.width / 3);
  std::vector<Pane> panes;
  const PaneKind kinds[3] = {PaneKind::Front, PaneKind::Side, PaneKind::Top};
  for (uint32_t i = 0; i < 3; ++i) {
    Pane p;
    p.kind = kinds[i];
    const uint32_t x0 = i * col_w, x1 = i == 2 ? extent.width : (i + 1) * col_w;
    p.area = {{int32_t(x0 + (i > 0 ? kPaneGap / 2 : 0)), 0},
              {std::max(1u, x1 - x0 - (i > 0 ? kPaneGap / 2 : 0) - (i < 2 ? kPaneGap / 2 : 0)), top_h}};
    p.view = orthographic_view(p.kind, visible, double(p.area.extent.width) / p.area.extent.height);
    panes.push_back(p);
  }
  Pane bottom;
  bottom.kind = PaneKind::Perspective;
  const uint32_t y0 = std::min(extent.height - 1, top_h + kPaneGap);
  bottom.area = {{0, int32_t(y0)}, {extent.width, std::max(1u, extent.height - y0)}};
  bottom.view = make_camera_view(perspective, double(bottom.area.extent.width) / bottom.area.extent.height, visible);
  panes.push_back(bottom);
  return panes;
}

}  // namespace airclay
