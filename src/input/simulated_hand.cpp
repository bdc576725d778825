#include "input/simulated_hand.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {

namespace {

// Where a playing tap or circle moves the fingertip from where the mouse put it.
glm::dvec3 gesture_offset(const SimulatedHandState& s, double t) {
  glm::dvec3 offset(0.0);
  if (s.tap_started >= 0 && t >= s.tap_started && t < s.tap_started + kSimulatedTapDuration) {
    const double u = (t - s.tap_started) / kSimulatedTapDuration;
    offset.y -= kSimulatedTapDepth * std::sin(M_PI * u);
  }
  if (s.circle_started >= 0 && t >= s.circle_started && t < s.circle_started + kSimulatedCircleDuration) {
    const double u = (t - s.circle_started) / kSimulatedCircleDuration;
    // In the screen plane, starting and ending (after a whole turn) where the tip was.
    const double a = (s.circle_clockwise ? -1 : 1) * 2 * M_PI * kSimulatedCircleTurns * u;
    offset += kSimulatedCircleRadius * glm::dvec3(std::cos(a) - 1, std::sin(a), 0);
  }
  return offset;
}

}  // namespace

HandFrame simulated_hand_frame(const SimulatedHandState& state, double t) {
  SimulatedHandState s = state;
  s.tip += gesture_offset(state, t);
  HandFrame frame;
  frame.t = t;
  frame.keys = s.keys;
  Hand h;
  h.id = 100;
  h.side = HandSide::Right;
  h.direction = {-std::sin(s.yaw) * std::cos(s.pitch), std::sin(s.pitch), -std::cos(s.yaw) * std::cos(s.pitch)};
  h.palm_normal = {0, -1, 0};
  // The palm sits 80 mm behind the fingertip, along the hand's direction, a little higher.
  h.palm_position = s.tip - 80.0 * h.direction + glm::dvec3(0, 15, 0);
  h.stabilized_position = h.palm_position;
  bool extended[5] = {false, false, false, false, false};
  switch (s.pose) {
    case HandPose::Pointing: extended[1] = true; break;
    case HandPose::TwoFingers: extended[1] = extended[2] = true; break;
    case HandPose::FourFingers: extended[1] = extended[2] = extended[3] = extended[4] = true; break;
    case HandPose::OpenHand: for (bool& e : extended) e = true; break;
    default: break;  // fist, unknown: all curled
  }
  const glm::dvec3 side = glm::normalize(glm::cross(h.direction, glm::dvec3(0, 1, 0)));
  for (int k = 0; k < 5; ++k) {
    Finger f;
    f.type = FingerType(k);
    f.direction = h.direction;
    f.extended = extended[k];
    if (k == 1) f.tip = s.tip;
    else if (extended[k]) f.tip = s.tip + side * (12.0 * (k - 1)) - h.direction * (k == 0 ? 40.0 : 5.0 * k);
    else f.tip = h.palm_position + side * (10.0 * (k - 2)) + h.direction * 25.0 - glm::dvec3(0, 12, 0);
    h.fingers.push_back(f);
  }
  frame.hands.push_back(h);
  return frame;
}

std::vector<HandFrame> simulated_hand_frames(const SimulatedHandState& state, double from, double to, double rate) {
  std::vector<HandFrame> frames;
  if (from >= 0 && to > from) {
    const double first = std::max(from, to - 1.0);
    const int steps = int(std::ceil((to - first) * rate - 1e-9));
    for (int k = steps - 1; k >= 1; --k) frames.push_back(simulated_hand_frame(state, to - k / rate));
  }
  frames.push_back(simulated_hand_frame(state, to));
  for (std::size_t k = 1; k < frames.size(); ++k) frames[k].keys.clear();  // a key press counts once
  return frames;
}

}  // namespace airclay
