// A hand from the 26 joints of OpenXR's XR_EXT_hand_tracking (XR_HAND_JOINT_* order), as a tracker
// reports them in a reference space (metres, y up, -z forward): palm, tips, directions and which
// fingers are extended, in device millimetres. Kept apart from the OpenXR session so it can be tested
// on joints made up in the test.
#pragma once

#include <array>
#include <optional>

#include "input/hand_frame.hpp"

namespace airclay {

struct JointPose {
  glm::dvec3 position{0.0};                 // metres, reference space
  glm::dquat orientation{1.0, 0, 0, 0};
};
using XrJoints = std::array<std::optional<JointPose>, 26>;

// Where the reference space's origin (the headset when the session started) sits in the device
// frame, mm: hands held comfortably low in front of the face land in the working volume.
inline constexpr glm::dvec3 kXrOriginInDevice{0.0, 600.0, 350.0};

// A finger is extended when its joints lie nearly on a line (tip-to-proximal distance over the bone
// path); the thumb also needs its tip away from the index finger's base (tucked under the palm it
// is straight but hidden).
inline constexpr double kExtendedStraightness = 0.85;
inline constexpr double kThumbClearance = 45.0;  // mm from the index proximal joint

glm::dvec3 xr_to_device(const glm::dvec3& metres);

// nullopt when the palm or any fingertip is unknown.
std::optional<Hand> hand_from_xr_joints(const XrJoints& joints, int id, HandSide side);

}  // namespace airclay
