#include "input/xr_hand_joints.hpp"

namespace airclay {
namespace {

constexpr int kPalm = 0;
constexpr int kThumbProximal = 3, kThumbTip = 5;
constexpr int kIndexProximal = 7;
// Finger k (1 index ... 4 little): metacarpal 1 + 5k, proximal 2 + 5k, ..., tip 5 + 5k.
constexpr int tip_of(int k) { return 5 + 5 * k; }

double path(const XrJoints& j, int from, int to) {
  double length = 0;
  for (int i = from; i < to; ++i) length += glm::length(j[i + 1]->position - j[i]->position);
  return length;
}

}  // namespace

glm::dvec3 xr_to_device(const glm::dvec3& metres) { return metres * 1000.0 + kXrOriginInDevice; }

std::optional<Hand> hand_from_xr_joints(const XrJoints& joints, int id, HandSide side) {
  if (!joints[kPalm]) return std::nullopt;
  for (int k = 0; k < 5; ++k)
    if (!joints[tip_of(k)]) return std::nullopt;
  Hand h;
  h.id = id;
  h.side = side;
  const JointPose& palm = *joints[kPalm];
  h.palm_position = xr_to_device(palm.position);
  h.stabilized_position = h.palm_position;
  // The palm joint's +y leaves the back of the hand and its -z points to the fingers.
  h.palm_normal = palm.orientation * glm::dvec3(0, -1, 0);
  h.direction = palm.orientation * glm::dvec3(0, 0, -1);
  for (int i = 0; i < 26; ++i)
    if (joints[i]) h.joints[i] = xr_to_device(joints[i]->position);
  for (int k = 0; k < 5; ++k) {
    Finger f;
    f.type = FingerType(k);
    const int tip = tip_of(k), distal = tip - 1, proximal = k == 0 ? kThumbProximal : tip - 3;
    f.tip = xr_to_device(joints[tip]->position);
    const bool chain = joints[proximal] && joints[distal] && (k == 0 || joints[tip - 2]);
    if (joints[distal]) {
      const glm::dvec3 d = joints[tip]->position - joints[distal]->position;
      if (glm::length(d) > 1e-9) f.direction = glm::normalize(d);
    }
    f.extended = false;
    if (chain) {
      const double bones = path(joints, proximal, tip);
      const double straight = bones > 1e-9 ? glm::length(joints[tip]->position - joints[proximal]->position) / bones : 0;
      f.extended = straight > kExtendedStraightness;
      if (k == 0 && joints[kIndexProximal])
        f.extended = f.extended && glm::length(joints[kThumbTip]->position - joints[kIndexProximal]->position) * 1000.0 >
                                       kThumbClearance;
    }
    h.fingers.push_back(f);
  }
  return h;
}

}  // namespace airclay
