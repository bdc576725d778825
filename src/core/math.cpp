#include "core/math.hpp"

#include <algorithm>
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

bool decompose_trs(const glm::dmat4& m, glm::dvec3& translation, glm::dquat& rotation, glm::dvec3& scale) {
  double size = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) size = std::max(size, std::abs(m[c][r]));
  if (!(size > 0) || !std::isfinite(size)) return false;
  const double tolerance = 1e-9 * size;
  if (std::abs(m[0][3]) > tolerance || std::abs(m[1][3]) > tolerance || std::abs(m[2][3]) > tolerance ||
      std::abs(m[3][3] - 1) > 1e-9)
    return false;
  glm::dmat3 linear(m);
  scale = {glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])};
  if (scale.x < tolerance || scale.y < tolerance || scale.z < tolerance) return false;
  if (glm::determinant(linear) < 0) scale.x = -scale.x;
  const glm::dmat3 turn(linear[0] / scale.x, linear[1] / scale.y, linear[2] / scale.z);
  rotation = glm::normalize(glm::quat_cast(turn));
  translation = glm::dvec3(m[3]);
  // Made again, the product must be the matrix: a shear leaves the columns' directions non-orthogonal.
  const glm::dmat3 again = glm::mat3_cast(rotation) * glm::dmat3(glm::dvec3(scale.x, 0, 0), glm::dvec3(0, scale.y, 0),
                                                                 glm::dvec3(0, 0, scale.z));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(again[c][r] - linear[c][r]) > tolerance) return false;
  return true;
}

}  // namespace airclay
