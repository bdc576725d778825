// From the user's stereo settings and what is in view to the camera pair of one frame: convergence,
// eye separation (rule of 1/30, then the parallax budget), depth range.
#pragma once

#include "core/mesh_checks.hpp"
#include "render/view_settings.hpp"

namespace airclay {

struct StereoFrame {
  StereoParams params;
  ParallaxRange parallax;   // of the objects in view, on the physical screen
  double wanted_separation = 0;  // before the budget
};

// objects: the bounds the parallax budget protects (the models); visible: everything drawn (models
// and grid), for the depth range. aspect: of each eye's image.
StereoFrame stereo_frame(const CameraState& camera, double aspect, const Bounds& objects, const Bounds& visible,
                         const StereoSettings& settings);

}  // namespace airclay
