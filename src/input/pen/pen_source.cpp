#include "input/pen/pen_source.hpp"
#include "input/pen/steady_clock.hpp"

#include <chrono>

#include "core/error.hpp"

namespace airclay {
glm::dvec3 pen_to_device(const glm::dvec3& c) { return {-c.x, 250.0 - c.y, c.z - 500.0}; }

std::string PenStatus::text() const {
  std::string s;
  if (cameras) s += std::string("cameras ") + to_string((*cameras)[0]) + "/" + to_string((*cameras)[1]) + ", ";
  if (sensor) s += std::string("sensor unit ") + to_string(*sensor) + ", ";
  s += std::string("pen ") + to_string(quality);
  if (quality == PenQuality::Tracked) {
    int n = 0;
    for (bool b : leds) n += b;
    s += " (" + std::to_string(n) + " LEDs)";
  }
  return s;
}

RecordedPenSource::RecordedPenSource(const PenRecording& recording, const TrackOptions& options)
    : samples_(track_recording(recording, options)) {}

std::vector<PenSample> RecordedPenSource::poll(double t) {
  std::vector<PenSample> out;
  if (samples_.empty()) return out;
  if (!offset_) offset_ = t - samples_.front().t;
  for (; next_ < samples_.size() && samples_[next_].t + *offset_ <= t; ++next_) {
    PenSample s = samples_[next_];
    s.t += *offset_;
    status_.quality = s.quality, status_.leds = s.leds;
    out.push_back(s);
  }
  if (finished()) status_.quality = PenQuality::Lost;
  return out;
}

LivePenSource::LivePenSource(StereoCameras cameras, PenGeometry pen, const TrackOptions& options,
                             StereoCaptureOptions capture, std::unique_ptr<HidTransport> sensor,
                             SensorUnitOptions sensor_options)
    : tracker_(cameras, pen),
      fusion_(cameras, options),
      coast_seconds_(options.coast_seconds),
      sensor_rate_samples_(options.sensor_rate_samples),
      capture_(std::move(capture), steady_seconds),
      sensor_(std::move(sensor), sensor_options, steady_seconds),
      last_pair_(steady_seconds()) {}

std::unique_ptr<LivePenSource> LivePenSource::open(const PenSettings& settings) {
  StereoCameras cameras = StereoCameras::example();
  PenGeometry pen;
  if (!settings.devices.calibration.empty()) {
    // cameras.json as `airclay calibrate` writes it, read through the recording reader's parser.
    const PenRecording calibrated = read_pen_camera_file(settings.devices.calibration);
    cameras = calibrated.cameras, pen = calibrated.pen;
  }
  StereoCaptureOptions capture;
  capture.left = settings.devices.left_camera, capture.right = settings.devices.right_camera;
  capture.side_by_side = settings.devices.side_by_side_camera;
  capture.size = cameras.size;
  SensorUnitOptions unit;
  unit.vendor_id = settings.devices.vendor_id, unit.product_id = settings.devices.product_id;
  return std::make_unique<LivePenSource>(cameras, pen, settings.track, capture, make_hidapi_transport(), unit);
}

std::vector<PenSample> LivePenSource::poll(double) {
  std::vector<PenSample> out;
  for (InertialSample& s : sensor_.take()) inertial_.push_back(s);
  std::size_t fed = 0;
  while (auto pair = capture_.take_pair()) {
    // The sensor samples up to this pair first, in their order.
    // The tip is the pen's at the pair's time, between its two cameras' times.
    const double t_pair = pair->frames.t();
    for (; fed < inertial_.size() && inertial_[fed].t <= t_pair; ++fed) {
      const std::optional<PenSample> between = fusion_.inertial(inertial_[fed]);
      if (between && sensor_rate_samples_ && between->t < t_pair - 1e-6) out.push_back(*between);
    }
    const std::optional<TipEstimate> seen = tracker_.track(pair->frames);
    out.push_back(fusion_.frame(t_pair, seen));
    last_pair_ = pair->t;
  }
  const double t = steady_seconds();
  // No pair for a while (a camera stopped or is missing): the stroke ends once the filter has coasted.
  if (out.empty() && quality_ != PenQuality::Lost && t - last_pair_ > coast_seconds_) out.push_back(fusion_.frame(t, std::nullopt));
  if (out.empty() && t - last_pair_ > 0.1) {
    // No frames for a while: the sensor samples still drive the filter (and the still detector). With
    // frames coming they wait for the next pair, so each pair is measured after the samples before it.
    for (; fed < inertial_.size(); ++fed) fusion_.inertial(inertial_[fed]);
  }
  inertial_.erase(inertial_.begin(), inertial_.begin() + std::ptrdiff_t(fed));
  if (!out.empty()) quality_ = out.back().quality, leds_ = out.back().leds;
  return out;
}

PenStatus LivePenSource::status() const {
  PenStatus s;
  s.cameras = std::array<CameraStatus, 2>{capture_.status(0), capture_.status(1)};
  s.sensor = sensor_.status();
  s.quality = quality_, s.leds = leds_;
  return s;
}

}  // namespace airclay
