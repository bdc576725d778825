#include "input/simulated_hand.hpp"

#include <cmath>

namespace airclay {

HandFrame simulated_hand_frame(const SimulatedHandState& s, double t) {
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

}  // namespace airclay
