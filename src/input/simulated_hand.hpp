// A hand for people without a sensor: its state (position, pose, palm tilt, keys) is set by the mouse
// and keyboard in the application, and it produces ordinary HandFrames, so every recogniser and tool
// works with it as with a real hand.
#pragma once

#include <string>
#include <vector>

#include "input/hand_frame.hpp"
#include "input/hand_pose.hpp"

namespace airclay {

struct SimulatedHandState {
  glm::dvec3 tip{0, 250, 0};  // device mm: the index fingertip
  HandPose pose = HandPose::Pointing;
  double yaw = 0;    // radians: the fingers turned left (+)
  double pitch = 0;  // radians: the fingers up (+)
  std::vector<std::string> keys;  // keys pressed this frame (GLFW names), e.g. "space"
  // Gestures played on keys, so they need no steady mouse hand: a key tap (the fingertip dips
  // kSimulatedTapDepth and comes back) and one circle of kSimulatedCircleRadius. Start times in the
  // frame clock; negative: not playing.
  double tap_started = -1;
  double circle_started = -1;
  bool circle_clockwise = true;  // as the user, looking at the screen, sees it
};

inline constexpr double kSimulatedTapDepth = 30.0, kSimulatedTapDuration = 0.3;  // mm, s
inline constexpr double kSimulatedCircleRadius = 30.0, kSimulatedCircleDuration = 0.8, kSimulatedCircleTurns = 1.1;

// The frame the simulated right hand (id 100) shows at time t, with any tap or circle under way.
HandFrame simulated_hand_frame(const SimulatedHandState& state, double t);

// The frames a sensor running at `rate` would have given after `from` up to `to` (the last at `to`
// itself; at most a second of them), the keys in the first: a window drawing 10 frames a second
// still hands the recognisers a tap's whole dip. `from` < 0: just the frame at `to`.
std::vector<HandFrame> simulated_hand_frames(const SimulatedHandState& state, double from, double to, double rate = 120);

}  // namespace airclay
