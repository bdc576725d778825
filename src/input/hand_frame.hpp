// One frame of hand tracking (thesis tables 3.1-3.3, a subset, plus the 26 OpenXR joints where a
// source knows them). Device space: millimetres, origin at the sensor, y up, z towards the user.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace airclay {

enum class HandSide { Left, Right };
enum class FingerType { Thumb, Index, Middle, Ring, Pinky };

struct Finger {
  FingerType type = FingerType::Index;
  glm::dvec3 tip{0.0};
  glm::dvec3 direction{0, 0, -1};
  bool extended = true;
};

struct Hand {
  int id = 0;
  HandSide side = HandSide::Right;
  glm::dvec3 palm_position{0.0};
  glm::dvec3 stabilized_position{0.0};
  glm::dvec3 palm_normal{0, -1, 0};
  glm::dvec3 direction{0, 0, -1};
  std::vector<Finger> fingers;
  std::array<std::optional<glm::dvec3>, 26> joints{};  // XR_HAND_JOINT_* order, when known

  const Finger* finger(FingerType type) const;
};

struct HandFrame {
  double t = 0;  // seconds
  std::vector<Hand> hands;
  std::vector<std::string> keys;  // GLFW key names pressed in this frame, lower case

  bool pressed(const std::string& key) const;
};

}  // namespace airclay
