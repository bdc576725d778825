#include "input/pen/orientation_filter.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace airclay {

std::optional<glm::dquat> OrientationFilter::absolute(const glm::dvec3& accel, const glm::dvec3& mag) {
  // TRIAD: up is the specific force's direction, north the magnetic field's horizontal part.
  if (glm::length(accel) < 1e-6 || glm::length(mag) < 1e-12) return std::nullopt;
  const glm::dvec3 up = glm::normalize(accel);
  glm::dvec3 north = mag - glm::dot(mag, up) * up;
  if (glm::length(north) < 1e-6 * glm::length(mag)) return std::nullopt;
  north = glm::normalize(north);
  const glm::dvec3 west = glm::cross(up, north);
  // The rows of the body-to-world rotation are the world axes seen in the body frame.
  const glm::dmat3 world_to_body(north, west, up);  // columns: world x, y, z in body coordinates
  return glm::normalize(glm::quat_cast(glm::transpose(world_to_body)));
}

void OrientationFilter::update(const InertialSample& s) {
  const std::optional<glm::dquat> measured = absolute(s.accel, s.mag);
  if (!started_) {
    // Start from a sample taken while the pen is about still: gravity alone (measured: a first sample
    // in a stroke's turn put the filter 95 degrees off, and the gain took seconds to bring it back).
    if (!measured || std::abs(glm::length(s.accel) - 9.81) > 0.05 * 9.81) return;
    q_ = *measured;
    last_t_ = s.t;
    started_ = true;
    return;
  }
  const double dt = s.t - last_t_;
  last_t_ = s.t;
  if (dt > 0 && dt < 1.0) {  // a gap of a second or more: the gyroscope's integral means nothing
    const double rate = glm::length(s.gyro);
    if (rate > 0) q_ = glm::normalize(q_ * glm::angleAxis(rate * dt, s.gyro / rate));  // body-frame rates
  }
  if (!measured) return;
  // Trust gravity less while the pen accelerates: the gain fades as |a| leaves 9.81.
  const double off = std::abs(glm::length(s.accel) - 9.81) / 9.81;
  const double gain = dt >= 1.0 ? 1.0 : gain_ * std::max(0.0, 1.0 - 5.0 * off);
  q_ = glm::normalize(glm::slerp(q_, *measured, gain));
}

}  // namespace airclay
