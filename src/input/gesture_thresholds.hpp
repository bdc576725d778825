// The recognisers' thresholds; defaults here equal config/airclay.json's "gestures" section.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace airclay {

struct GestureThresholds {
  // Key tap (a finger taps down) and screen tap (a finger taps forward, towards the screen).
  double tap_min_depth_mm = 6;       // how far the tip must travel before it turns back
  double tap_min_speed_mm_s = 80;    // the downward (forward) speed that starts a tap
  double tap_max_duration_s = 0.4;   // from start to the turn back
  double tap_max_drift_mm = 12;      // sideways movement allowed during a tap
  // Swipe: a long, fast, straight stroke.
  double swipe_min_length_mm = 150;
  double swipe_min_speed_mm_s = 800;
  double swipe_max_deviation = 0.15;  // largest distance from the chord, as a fraction of its length
  // Circle: a fingertip going round.
  double circle_min_radius_mm = 8;
  double circle_max_radius_mm = 150;
  double circle_min_turns = 1.0;
  double circle_max_radial_spread = 0.3;  // standard deviation of the radius / mean radius
  double circle_window_s = 1.5;
  // Poses must hold this many consecutive frames before they count.
  int pose_stable_frames = 3;
};

// Reads the fields present in j over the defaults; throws InputError naming a bad field.
GestureThresholds gesture_thresholds_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace airclay
