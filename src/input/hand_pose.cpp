#include "input/hand_pose.hpp"

namespace airclay {

const char* to_string(HandPose pose) {
  switch (pose) {
    case HandPose::Pointing: return "pointing";
    case HandPose::Fist: return "fist";
    case HandPose::FourFingers: return "four-fingers";
    case HandPose::OpenHand: return "open-hand";
    case HandPose::TwoFingers: return "two-fingers";
    default: return "unknown";
  }
}

HandPose classify_pose(const Hand& hand) {
  auto extended = [&](FingerType t) {
    const Finger* f = hand.finger(t);
    return f && f->extended;
  };
  const bool thumb = extended(FingerType::Thumb), index = extended(FingerType::Index),
             middle = extended(FingerType::Middle), ring = extended(FingerType::Ring), pinky = extended(FingerType::Pinky);
  const int others = int(middle) + int(ring) + int(pinky);
  if (!thumb && !index && others == 0) return HandPose::Fist;
  if (index && others == 0) return HandPose::Pointing;  // the thumb may stick out while pointing
  if (index && middle && !ring && !pinky) return HandPose::TwoFingers;
  if (index && others == 3) return thumb ? HandPose::OpenHand : HandPose::FourFingers;
  return HandPose::Unknown;
}

void PoseTracker::update(const HandFrame& frame) {
  std::map<int, State> next;
  for (const Hand& h : frame.hands) {
    State s = hands_.count(h.id) ? hands_[h.id] : State{};
    const HandPose now = classify_pose(h);
    if (now == s.stable) {
      s.candidate = now;
      s.candidate_frames = 0;
    } else if (now == s.candidate) {
      if (++s.candidate_frames >= thresholds_.pose_stable_frames) {
        s.stable = now;
        s.candidate_frames = 0;
      }
    } else {
      s.candidate = now;
      s.candidate_frames = 1;
      if (thresholds_.pose_stable_frames <= 1) s.stable = now;
    }
    next[h.id] = s;
  }
  hands_ = std::move(next);  // hands that left the frame forget their pose
}

HandPose PoseTracker::pose(int hand_id) const {
  auto it = hands_.find(hand_id);
  return it == hands_.end() ? HandPose::Unknown : it->second.stable;
}

}  // namespace airclay
