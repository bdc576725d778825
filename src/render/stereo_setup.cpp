#include "render/stereo_setup.hpp"

#include <algorithm>

#include "render/camera.hpp"

namespace airclay {

StereoFrame stereo_frame(const CameraState& camera, double aspect, const Bounds& objects, const Bounds& visible,
                         const StereoSettings& s) {
  StereoFrame f;
  StereoParams& p = f.params;
  p.fov_deg = camera.fov_deg;
  p.aspect = aspect;
  const DepthRange range = depth_range(camera, visible);
  p.near_plane = range.near_plane;
  p.far_plane = range.far_plane;

  const glm::dvec3 forward = camera.forward();
  // Depths of the objects' bounding sphere along the view direction.
  double nearest = glm::length(camera.target - camera.eye), farthest = nearest;
  if (!objects.empty) {
    const glm::dvec3 c = to_glm(objects.center());
    const double r = 0.5 * glm::length(to_glm(objects.size()));
    const double d = glm::dot(c - camera.eye, forward);
    nearest = std::max(d - r, p.near_plane);
    farthest = std::max(d + r, nearest + 1e-6);
  }
  // Automatic convergence just behind the objects: all of the model has negative (crossed) parallax
  // and appears in front of the screen, as the thesis wants (figure 3.14 c).
  p.convergence = s.convergence_mm > 0 ? s.convergence_mm : farthest;
  f.wanted_separation = s.eye_separation_mm > 0 ? s.eye_separation_mm : p.convergence / 30.0;
  p.eye_separation = f.wanted_separation;
  if (s.parallax_budget) {
    const double max_crossed = s.max_crossed_mm > 0 ? s.max_crossed_mm : s.setup.max_crossed_mm();
    p.eye_separation = budgeted_eye_separation(p, s.setup, nearest, farthest, f.wanted_separation, max_crossed);
  }
  f.parallax = parallax_range(p, s.setup, nearest, farthest);
  return f;
}

}  // namespace airclay
