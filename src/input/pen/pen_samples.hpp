// The pen's output stream: one `PenSample` per camera frame pair, what the sketching tool consumes.
// `track_recording` runs the whole chain over a recording: each frame pair through the PenTracker
// (thesis section 2.3.2), the sensor unit's samples through the orientation filter as their times come,
// the tip through the Kalman filter (2.1-2.4). A frame pair that cannot be read, or shows fewer than two
// LEDs, gives a sample from the filter's prediction ("predicted") for up to `coast_seconds`, then "lost"
// (the filter starts again when the pen is seen again).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "input/pen/bent_tip.hpp"
#include "input/pen/pen_kalman.hpp"
#include "input/pen/pen_recording.hpp"

namespace airclay {

enum class PenQuality { Tracked, Predicted, Lost };
const char* to_string(PenQuality q);

struct PenSample {
  double t = 0;
  PenQuality quality = PenQuality::Lost;
  glm::dvec3 tip{0.0};                     // mm, the cameras' frame, filtered (not meaningful when lost)
  std::optional<glm::dvec3> camera_tip;    // this frame's tip before the filter, when the LEDs gave one
  std::optional<glm::dquat> orientation;   // from the sensor unit, when it reported
  std::array<bool, 4> leds{};              // which LEDs this frame identified
};

struct TrackOptions {
  PenKalmanOptions kalman;
  double coast_seconds = 0.5;
  // A bent tip (calibrated by calibrate_bent_tip): applied to each camera tip once the orientation
  // filter runs; frames before that are taken as the straight tip's.
  std::optional<BentTip> bent_tip;
};

// The fusion behind the samples, for a caller with its own frames (the accuracy report, live devices):
// sensor samples in as they come, one camera result per frame pair.
class PenFusion {
 public:
  PenFusion(const StereoCameras& cameras, const TrackOptions& options = {})
      : world_to_camera_(cameras.world_to_camera), options_(options), kalman_(options.kalman) {}
  void inertial(const InertialSample& s);
  PenSample frame(double t, const std::optional<TipEstimate>& seen);

 private:
  glm::dmat3 world_to_camera_;
  TrackOptions options_;
  PenKalman kalman_;
  OrientationFilter orientation_;
  double last_seen_ = -1e300;
};

struct TrackReport {
  std::size_t frames = 0, tracked = 0, predicted = 0, lost = 0, unreadable = 0;
  std::string first_unreadable;  // the first frame file that could not be read
};

std::vector<PenSample> track_recording(const PenRecording& recording, const TrackOptions& options = {},
                                       TrackReport* report = nullptr);

}  // namespace airclay
