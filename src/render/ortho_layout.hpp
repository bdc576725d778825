// The orthogonal-view cue layout (thesis figure 3.18): three static orthographic views on top (front,
// side, top), each framed on the working volume with its grid, and the perspective view below.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "render/camera.hpp"

namespace airclay {

enum class PaneKind { Front, Side, Top, Perspective };

struct Pane {
  PaneKind kind = PaneKind::Perspective;
  VkRect2D area{};
  CameraView view;
};

// Front looks along -z, side along -x (onto the left wall), top down -y with -z up the image.
CameraView orthographic_view(PaneKind kind, const Bounds& frame, double aspect);

// The four panes of an image of the given size; `visible` is what the ortho views frame (the
// working volume's grid and the objects).
std::vector<Pane> ortho_cue_panes(VkExtent2D extent, const CameraState& perspective, const Bounds& visible);

inline constexpr double kOrthoRowFraction = 0.36;  // the top row's share of the height
inline constexpr uint32_t kPaneGap = 2;            // pixels of background between panes

}  // namespace airclay
