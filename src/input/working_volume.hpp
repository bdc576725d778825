// The hand sensor's working volume and its mapping to the scene (thesis section 3.3.2, figure 3.6):
// about 400 x 450 x 400 mm above the sensor, shifted 200 mm down, turned about the vertical axis with
// the camera's yaw so that moving the hand right always moves right on screen.
#pragma once

#include "core/math.hpp"

namespace airclay {

inline constexpr double kDeviceShiftDown = 200.0;  // mm

// The camera's yaw: the angle about +y from the default view direction (-z) to its view direction.
double camera_yaw(const glm::dvec3& eye, const glm::dvec3& target);

// Device point (mm, sensor frame) to scene point, for a camera with the given yaw. With yaw 0 (the
// default camera) (x, y, z) becomes (x, y - 200, z).
glm::dvec3 device_to_scene(const glm::dvec3& device, double yaw);
// Directions turn with the yaw and do not shift.
glm::dvec3 device_direction_to_scene(const glm::dvec3& direction, double yaw);

}  // namespace airclay
