// Hand poses (thesis section 3.3.2): pointing finger (navigation), fist (translate), four fingers with
// the thumb hidden (rotate), open hand (zoom, align), two extended fingers (axial scale). Classified
// from the fingers' "extended" flags; a pose must hold for a few frames before it is reported, so a
// one-frame flicker of the sensor does not switch tools.
#pragma once

#include <map>

#include "input/gesture_thresholds.hpp"
#include "input/hand_frame.hpp"

namespace airclay {

enum class HandPose { Unknown, Pointing, Fist, FourFingers, OpenHand, TwoFingers };

const char* to_string(HandPose pose);

// The pose this frame's fingers show, without hysteresis.
HandPose classify_pose(const Hand& hand);

// Poses with hysteresis, per hand id.
class PoseTracker {
 public:
  explicit PoseTracker(const GestureThresholds& thresholds = {}) : thresholds_(thresholds) {}
  // Feeds a frame; returns nothing, query pose() after.
  void update(const HandFrame& frame);
  // The stable pose of a hand (Unknown for a hand not in the last frame).
  HandPose pose(int hand_id) const;

 private:
  struct State {
    HandPose stable = HandPose::Unknown;
    HandPose candidate = HandPose::Unknown;
    int candidate_frames = 0;
  };
  GestureThresholds thresholds_;
  std::map<int, State> hands_;
};

}  // namespace airclay
