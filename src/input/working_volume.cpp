#include "input/working_volume.hpp"

#include <cmath>

namespace airclay {

double camera_yaw(const glm::dvec3& eye, const glm::dvec3& target) {
  const glm::dvec3 d = target - eye;
  if (std::abs(d.x) + std::abs(d.z) < 1e-12) return 0;
  return std::atan2(-d.x, -d.z);  // 0 looking along -z; positive turning left (towards -x)
}

glm::dvec3 device_direction_to_scene(const glm::dvec3& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

glm::dvec3 device_to_scene(const glm::dvec3& device, double yaw) {
  glm::dvec3 p = device_direction_to_scene(device, yaw);
  p.y -= kDeviceShiftDown;
  return p;
}

}  // namespace airclay
