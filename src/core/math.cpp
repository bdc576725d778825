#include "core/math.hpp"

#include <cmath>

namespace airclay {

glm::dvec3 rotation_vector(const glm::dquat& q) {
  // q and -q are the same rotation: take the one with w >= 0, whose angle is at most pi.
  const glm::dquat r = q.w < 0 ? -q : q;
  const glm::dvec3 v(r.x, r.y, r.z);
  const double s = glm::length(v);
  if (s < 1e-300) return glm::dvec3(0.0);
  return v * (2.0 * std::atan2(s, r.w) / s);
}

glm::dquat rotation_from_vector(const glm::dvec3& v) {
  const double angle = glm::length(v);
  if (angle < 1e-300) return {1, 0, 0, 0};
  return glm::angleAxis(angle, v / angle);
}

}  // namespace airclay
