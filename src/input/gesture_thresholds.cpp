#include "input/gesture_thresholds.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace airclay {

GestureThresholds gesture_thresholds_from_json(const nlohmann::json& j, const std::string& where) {
  GestureThresholds t;
  if (!j.is_object()) throw InputError(where + ": expected an object");
  auto read = [&](const char* key, double& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number() || !(j[key].get<double>() > 0)) throw InputError(where + "." + key + ": expected a positive number");
    out = j[key].get<double>();
  };
  read("tap_min_depth_mm", t.tap_min_depth_mm);
  read("tap_min_speed_mm_s", t.tap_min_speed_mm_s);
  read("tap_max_duration_s", t.tap_max_duration_s);
  read("tap_max_drift_mm", t.tap_max_drift_mm);
  read("swipe_min_length_mm", t.swipe_min_length_mm);
  read("swipe_min_speed_mm_s", t.swipe_min_speed_mm_s);
  read("swipe_max_deviation", t.swipe_max_deviation);
  read("circle_min_radius_mm", t.circle_min_radius_mm);
  read("circle_max_radius_mm", t.circle_max_radius_mm);
  read("circle_min_turns", t.circle_min_turns);
  read("circle_max_radial_spread", t.circle_max_radial_spread);
  read("circle_window_s", t.circle_window_s);
  double frames = t.pose_stable_frames;
  read("pose_stable_frames", frames);
  t.pose_stable_frames = int(frames);
  return t;
}

}  // namespace airclay
