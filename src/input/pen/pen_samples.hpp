// The pen's output stream: one `PenSample` per camera frame pair (and, when asked, one per sensor
// sample between them), what the sketching tool consumes.
// `track_recording` runs the whole chain over a recording: each frame pair through the PenTracker
// (thesis section 2.3.2), the sensor unit's samples through the orientation filter as their times come,
// the tip through the Kalman filter (2.1-2.4). A frame pair that cannot be read, or shows fewer than two
// LEDs, gives a sample from the filter's prediction ("predicted") for up to `coast_seconds`, then "lost"
// (the filter starts again when the pen is seen again).
#pragma once

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "input/pen/axis_carry.hpp"
#include "input/pen/bent_tip.hpp"
#include "input/pen/camera_acceleration.hpp"
#include "input/pen/pen_kalman.hpp"
#include "input/pen/pen_recording.hpp"
#include "input/pen/sensor_gate.hpp"
#include "input/pen/still_detector.hpp"

namespace airclay {

enum class PenQuality { Tracked, Predicted, Lost };
const char* to_string(PenQuality q);

struct PenSample {
  double t = 0;
  PenQuality quality = PenQuality::Lost;
  glm::dvec3 tip{0.0};                     // mm, the cameras' frame, filtered (not meaningful when lost)
  std::optional<glm::dvec3> camera_tip;    // this frame's tip before the filter, when the LEDs gave one
  // The pen's body-to-world orientation, when the sensor unit has reported: fused (the orientation
  // filter corrected by the Kalman filter's estimate of its error, which the cameras' axis measures),
  // and the sensor unit's alone (what calibrations of the cameras against the sensor unit need: the
  // fused one has been pulled toward the cameras' present alignment).
  std::optional<glm::dquat> orientation, sensor_orientation;
  std::array<bool, 4> leds{};              // which LEDs this frame identified
  bool rejected = false;                   // camera_tip was beyond the filter's gate: left out
  bool between_frames = false;             // a sensor sample's time between camera frames (no camera_tip)
  unsigned buttons = 0;                    // the sensor unit's last report (bit 0 tip switch, bit 1 side)
  bool still = false;                      // at rest, by the sensor unit and the cameras (its last sample)
};

struct TrackOptions {
  PenKalmanOptions kalman;
  StillOptions still;
  double coast_seconds = 0.5;
  // A bent tip (calibrated by calibrate_bent_tip): applied to each camera tip once the orientation
  // filter runs; frames before that are taken as the straight tip's.
  std::optional<BentTip> bent_tip;
  // Where the sensor unit sits: mm from the straight tip along the pen toward the LEDs (config
  // pen.sensor_unit.offset_mm). The cameras' acceleration taken off its accelerometer is of that point:
  // a pen turning at 2 rad/s accelerates a point 80 mm up it 0.3 m/s^2 more than its tip.
  double sensor_offset_mm = 0;
  SensorLimits sensor_limits;  // samples beyond them are dropped (sensor_gate)
  // A camera tip further from the filter's prediction than both of these (innovation sigmas, mm) is
  // left out: a misread the identification let through, not the pen (a hand trembling 1 mm at 8 Hz
  // is 9 mm from the cameras-only prediction at most, and early in a stroke the filter's sigmas are
  // overconfident up to 37, where the tip is a few mm off). The next tip beyond them too means the filter lost the pen, not the
  // cameras: it starts again from that one.
  double gate_sigmas = 20, gate_mm = 15;
  // A sample at each sensor sample's time between camera frames too (the filter's position, carried
  // by the sensor unit's acceleration since the last frame): the sensor's rate, not the cameras'.
  bool sensor_rate_samples = false;
};

// The fusion behind the samples, for a caller with its own frames (the accuracy report, live devices):
// sensor samples in as they come, one camera result per frame pair.
class PenFusion {
 public:
  PenFusion(const StereoCameras& cameras, const TrackOptions& options = {})
      : world_to_camera_(cameras.world_to_camera), options_(options), kalman_(options.kalman), gate_(options.sensor_limits),
        still_(options.still) {}
  // A sensor sample; the pen's sample at its time while the filter follows the pen (nothing when the
  // sample is dropped or the pen is lost).
  std::optional<PenSample> inertial(const InertialSample& s);
  // Sensor samples dropped so far (not finite, back in time, saturated, an impossible jump).
  std::size_t dropped_samples() const { return gate_.dropped(); }
  // Camera tips left out so far, beyond the filter's gate.
  std::size_t rejected_tips() const { return rejected_; }
  PenSample frame(double t, const std::optional<TipEstimate>& seen);
  // The Kalman filter's innovation cost of the last frame's camera tip (0 when it had none).
  double innovation_cost() const { return innovation_cost_; }
  // The pen's orientation (body to world): the orientation filter's, corrected by the Kalman filter's
  // estimate of its error while that runs. Meaningful once the sensor unit has reported.
  glm::dquat orientation() const;

 private:
  glm::dmat3 world_to_camera_;
  TrackOptions options_;
  PenKalman kalman_;
  SensorGate gate_;
  OrientationFilter orientation_;
  StillDetector still_;
  bool still_now_ = false;
  double last_seen_ = -1e300;
  double innovation_cost_ = 0;
  static constexpr double kBetweenFramesSeconds = 0.1;
  std::size_t rejected_ = 0;
  bool rejected_last_ = false;  // the last camera tip was beyond the gate
  unsigned buttons_ = 0;
  // The axes seen lately (three or more LEDs, and pairs): with only two LEDs the axis is the noisy part
  // of the tip, and the one the gyroscope carries from them is blended in by inverse variances.
  AxisCarry axis_carry_;
  // The camera tips of the last 0.5 s: moving more than 1.5 mm over it, or at a steady speed the
  // tips' own scatter cannot make (a least-squares line through them: above 0.5 mm/s and five times
  // the speed's uncertainty from the line's residual), is motion, whatever the sensor unit's still
  // detector says. (By the displacement alone, a 2 mm/s stroke looked still and the zero-velocity
  // updates held the tip 0.8 mm behind it.)
  static constexpr double kMotionWindowSeconds = 0.5, kMotionMm = 1.5, kMotionSpeed = 0.5;
  std::deque<std::pair<double, glm::dvec3>> recent_tips_;
  CameraAcceleration camera_acceleration_;  // the hand's, for the orientation filter's gravity
  static constexpr double kGravityDelaySeconds = 0.1;
  bool cameras_see_motion(double t) const;
  double led_var_ = -1;  // mm^2: the LEDs' noise, measured (below 0 until a frame with three)
  double orientation_var_ = 0.01 * 0.01;  // rad^2: the orientation's error, measured
  TipEstimate aided(double t, const TipEstimate& seen);
  double axis_variance(const TipEstimate& seen) const;  // rad^2 across the cameras' axis
  glm::dmat3 axis_covariance(const TipEstimate& seen) const;  // rad^2, cameras' frame, across it
  glm::dvec3 sensor_axis() const;  // the orientation filter's pen axis (body z), cameras' frame
};

struct TrackReport {
  std::size_t frames = 0, tracked = 0, predicted = 0, lost = 0, unreadable = 0;
  std::size_t dropped_sensor_samples = 0;  // by the sensor gate
  std::size_t rejected_camera_tips = 0;    // beyond the filter's gate (their samples are "predicted")
  std::size_t between_frames = 0;          // samples at sensor times between frames (sensor_rate_samples)
  std::string first_unreadable;  // the first frame file that could not be read
};

// A recording's video chain run once: what the cameras saw at each frame time, and the sensor stream.
// The filters are replayed over it as often as tuning needs (the frames are the expensive part).
struct CameraSeries {
  StereoCameras cameras;
  std::optional<BentTip> bent_tip;
  std::vector<double> t;
  std::vector<std::optional<TipEstimate>> seen;  // one per frame pair, nothing when unreadable or unseen
  std::vector<InertialSample> inertial;
  std::size_t unreadable = 0;
  std::string first_unreadable;
};
CameraSeries track_cameras(const PenRecording& recording);
// The same for the synthetic rig's `path`, rendered in memory (no PNG round trip), with its sensor
// stream unless `sensors` is false. One frame with every LED lit comes first and is not in the series:
// the tracker learns the pen's direction, as when the pen comes into view, and pairs of LEDs can be told.
CameraSeries track_rig(const RigPath& path, const StereoCameras& cameras = StereoCameras::example(),
                       const PenGeometry& pen = {}, bool sensors = true);

// The filters over a series: the samples, and the summed innovation cost when `cost` is given.
std::vector<PenSample> replay(const CameraSeries& series, const TrackOptions& options = {}, TrackReport* report = nullptr,
                              double* cost = nullptr);

std::vector<PenSample> track_recording(const PenRecording& recording, const TrackOptions& options = {},
                                       TrackReport* report = nullptr);

}  // namespace airclay
