// Where the application's PenSamples come from: live devices (the stereo cameras and the sensor unit)
// or a recording played in real time. Each poll hands out the samples since the last; status() says
// what each device is doing, for the panel. A stroke in progress ends cleanly when the pen is lost: a
// "lost" sample comes once the filter has coasted `coast_seconds` with nothing seen, whether the LEDs
// are hidden, a camera stopped or frames are corrupt; tracking resumes when the signal returns.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/pen/pen_samples.hpp"
#include "input/pen/pen_settings.hpp"
#include "input/pen/pen_tracker.hpp"
#include "input/pen/sensor_unit.hpp"
#include "input/pen/stereo_capture.hpp"

namespace airclay {

// The pen's tip (the cameras' frame, mm) in the hand sensor's device frame (x right, y up, z toward the
// user; input/working_volume), for cameras above the screen facing the user: the point 500 mm in front
// of them at their height is the working volume's centre. An interim mapping until the camera-to-world
// alignment step exists (docs/architecture.md).
glm::dvec3 pen_to_device(const glm::dvec3& camera_tip);

struct PenStatus {
  std::optional<std::array<CameraStatus, 2>> cameras;  // live only
  std::optional<SensorStatus> sensor;                  // live only
  PenQuality quality = PenQuality::Lost;
  std::array<bool, 4> leds{};
  // One line: "cameras running/running, sensor unit connected, pen tracked (4 LEDs)".
  std::string text() const;
};

class PenSource {
 public:
  virtual ~PenSource() = default;
  virtual std::vector<PenSample> poll(double t) = 0;  // t: the application's clock, s
  virtual PenStatus status() const = 0;
  virtual std::string name() const = 0;
};

// A recording: its video chain run once when opened (track_recording), then its samples handed out
// as the clock passes their times (shifted so the first comes at the first poll).
class RecordedPenSource final : public PenSource {
 public:
  RecordedPenSource(const PenRecording& recording, const TrackOptions& options);
  std::vector<PenSample> poll(double t) override;
  PenStatus status() const override { return status_; }
  std::string name() const override { return "pen recording"; }
  bool finished() const { return next_ >= samples_.size(); }

 private:
  std::vector<PenSample> samples_;
  std::size_t next_ = 0;
  std::optional<double> offset_;
  PenStatus status_;
};

// The live devices. The cameras' and the sensor unit's threads stamp with the same steady clock;
// poll() ignores its t and uses that clock.
class LivePenSource final : public PenSource {
 public:
  LivePenSource(StereoCameras cameras, PenGeometry pen, const TrackOptions& options, StereoCaptureOptions capture,
                std::unique_ptr<HidTransport> sensor, SensorUnitOptions sensor_options = {});
  // From the settings: the cameras by name, the calibration file (or the rig's example cameras), the
  // sensor unit over hidapi. Throws InputError for a calibration file that cannot be read.
  static std::unique_ptr<LivePenSource> open(const PenSettings& settings);

  std::vector<PenSample> poll(double t) override;
  PenStatus status() const override;
  std::string name() const override { return "pen"; }

 private:
  PenTracker tracker_;
  PenFusion fusion_;
  double coast_seconds_;
  bool sensor_rate_samples_;
  StereoCapture capture_;
  SensorUnit sensor_;
  std::vector<InertialSample> inertial_;  // taken from the unit, not yet fed (newer than the last pair)
  PenQuality quality_ = PenQuality::Lost;
  std::array<bool, 4> leds_{};
  double last_pair_ = 0;
};

}  // namespace airclay
