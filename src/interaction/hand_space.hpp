// Where hands meet the scene: the camera yaw the working volume turns with, and which object a point
// of the hand is in or nearest to.
#pragma once

#include <algorithm>
#include <limits>

#include "input/working_volume.hpp"
#include "scene/scene.hpp"

namespace airclay {

inline double scene_yaw(const Scene& scene) {
  return scene.camera ? camera_yaw(scene.camera->eye, scene.camera->target) : 0.0;
}

inline bool inside(const Bounds& b, const glm::dvec3& p) {
  return !b.empty && p.x >= b.min[0] && p.x <= b.max[0] && p.y >= b.min[1] && p.y <= b.max[1] && p.z >= b.min[2] &&
         p.z <= b.max[2];
}

inline double distance_to(const Bounds& b, const glm::dvec3& p) {
  if (b.empty) return std::numeric_limits<double>::infinity();
  glm::dvec3 d(0.0);
  for (int k = 0; k < 3; ++k) d[k] = std::max({b.min[k] - p[k], 0.0, p[k] - b.max[k]});
  return glm::length(d);
}

// The object whose world bounding box is nearest to p (0 inside), or kNoEntity in an empty scene.
inline Entity nearest_object(const Scene& scene, const glm::dvec3& p) {
  Entity best = kNoEntity;
  double best_distance = std::numeric_limits<double>::infinity();
  for (Entity e : scene.objects()) {
    const double d = distance_to(world_bounds(scene.registry, e), p);
    if (d < best_distance) {
      best_distance = d;
      best = e;
    }
  }
  return best;
}

}  // namespace airclay
