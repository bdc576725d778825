#include "render/stereo_camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace airclay {

OffAxisFrusta off_axis_frusta(const StereoParams& p) {
  const double t = std::tan(glm::radians(p.fov_deg) / 2);
  OffAxisFrusta f;
  const double top = p.near_plane * t;                      // (3.1)
  const double bottom = -top;                               // (3.2)
  f.w_half = p.aspect * p.convergence * t;                  // (3.3)
  f.d_small = f.w_half - p.eye_separation / 2;              // (3.4)
  f.d_large = f.w_half + p.eye_separation / 2;              // (3.5)
  const double scale = p.near_plane / p.convergence;
  f.left_eye = {-f.d_small * scale, f.d_large * scale, bottom, top};   // (3.6), (3.7)
  f.right_eye = {-f.d_large * scale, f.d_small * scale, bottom, top};  // (3.8), (3.9)
  return f;
}

namespace {

glm::dmat4 vulkan_frustum(const Frustum& f, double n, double far) {
  glm::dmat4 m = glm::frustum(f.left, f.right, f.bottom, f.top, n, far);  // depth 0..1 (GLM_FORCE_DEPTH_ZERO_TO_ONE)
  m[1][1] *= -1.0;  // Vulkan clip space has y pointing down
  return m;
}

struct Basis {
  glm::dvec3 forward, right, up;
};

Basis camera_basis(const CameraState& c) {
  Basis b;
  b.forward = c.forward();
  const glm::dvec3 world_up = std::abs(b.forward.y) > 0.999 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
  b.right = glm::normalize(glm::cross(b.forward, world_up));
  b.up = glm::cross(b.right, b.forward);
  return b;
}

}  // namespace

StereoViews stereo_views(const CameraState& camera, const StereoParams& p, StereoMethod method) {
  const Basis b = camera_basis(camera);
  StereoViews out;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -0.5 : 0.5;
    const glm::dvec3 eye = camera.eye + b.right * (side * p.eye_separation);
    CameraView& v = out.eye[i];
    v.eye = eye;
    if (method == StereoMethod::OffAxis) {
      v.view = glm::lookAt(eye, eye + b.forward, b.up);  // parallel to the centre camera
      const OffAxisFrusta f = off_axis_frusta(p);
      v.projection = vulkan_frustum(i == 0 ? f.left_eye : f.right_eye, p.near_plane, p.far_plane);
    } else {
      const glm::dvec3 focus = camera.eye + b.forward * p.convergence;
      v.view = glm::lookAt(eye, focus, b.up);
      const double top = p.near_plane * std::tan(glm::radians(p.fov_deg) / 2);
      v.projection = vulkan_frustum({-top * p.aspect, top * p.aspect, -top, top}, p.near_plane, p.far_plane);
    }
  }
  return out;
}

double plane_parallax(const StereoParams& p, double z) { return p.eye_separation * (z - p.convergence) / z; }

double parallax_pixels(const StereoParams& p, double z, double image_width_px) {
  return plane_parallax(p, z) * image_width_px / (2 * off_axis_frusta(p).w_half);
}

double parallax_on_screen_mm(const StereoParams& p, double z, const ViewingSetup& setup) {
  return plane_parallax(p, z) * setup.screen_width_mm / (2 * off_axis_frusta(p).w_half);
}

ParallaxRange parallax_range(const StereoParams& p, const ViewingSetup& setup, double nearest, double farthest) {
  ParallaxRange r;
  r.nearest = nearest;
  r.farthest = farthest;
  r.crossed_mm = std::min(0.0, parallax_on_screen_mm(p, nearest, setup));
  r.uncrossed_mm = std::max(0.0, parallax_on_screen_mm(p, farthest, setup));
  return r;
}

double budgeted_eye_separation(const StereoParams& p, const ViewingSetup& setup, double nearest, double farthest,
                               double wanted, double max_crossed_mm) {
  // Screen parallax is linear in D_eye: find the per-millimetre parallax and scale to the limits.
  StereoParams unit = p;
  unit.eye_separation = 1.0;
  double limit = wanted;
  const double crossed_per_mm = -parallax_on_screen_mm(unit, std::max(nearest, p.near_plane), setup);
  if (crossed_per_mm > 0) limit = std::min(limit, max_crossed_mm / crossed_per_mm);
  const double uncrossed_per_mm = parallax_on_screen_mm(unit, farthest, setup);
  if (uncrossed_per_mm > 0) limit = std::min(limit, setup.interocular_mm / uncrossed_per_mm);
  return std::max(0.0, limit);
}

}  // namespace airclay
