// The perspective camera: view and projection matrices for Vulkan (depth 0..1, y down in clip space),
// framing of a bounding box, and an orbit camera (orbit, pan, zoom) that the mouse drives.
#pragma once

#include "core/math.hpp"
#include "core/mesh_checks.hpp"
#include "scene/scene.hpp"

namespace airclay {

struct CameraView {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  glm::dvec3 eye{0.0};
  glm::dmat4 view_projection() const { return projection * view; }
};

// Near and far planes for a camera that must see `visible` (depth precision spent where the model is).
struct DepthRange {
  double near_plane = 1, far_plane = 10000;
};
DepthRange depth_range(const CameraState& camera, const Bounds& visible);

// Near and far planes are fitted to what must be visible (the scene bounds and the grid), so depth
// precision is spent where the model is.
CameraView make_camera_view(const CameraState& camera, double aspect, const Bounds& visible);

// A camera that looks at the box from the given direction (default: in front and a little above,
// looking along -z), at the distance where the box's bounding sphere fills the view.
CameraState frame_bounds(const Bounds& box, double fov_deg, double aspect,
                         glm::dvec3 from_direction = glm::dvec3(0.0, 0.45, 1.0));

// The parsed form of --camera eye:x,y,z,target:x,y,z,fov:deg (each part optional; missing parts keep
// the value of base). Throws UsageError on a malformed string.
CameraState parse_camera(const std::string& text, CameraState base);

class OrbitCamera {
 public:
  explicit OrbitCamera(const CameraState& state = {});
  CameraState state() const;
  void set_state(const CameraState& state);
  // Turns about the target: dx, dy in radians (yaw, pitch); pitch is kept short of the poles.
  void orbit(double dx, double dy);
  // Moves eye and target in the view plane by a fraction of the view height (dx, dy in [-1, 1]).
  void pan(double dx, double dy);
  // Scales the distance to the target (factor < 1 moves closer).
  void zoom(double factor);

 private:
  glm::dvec3 target_{0.0};
  double distance_ = 600;
  double yaw_ = 0;    // about +y, 0 looks along -z
  double pitch_ = 0;  // positive looks down
  double fov_deg_ = 50;
  bool orthographic_ = false;
};

}  // namespace airclay
