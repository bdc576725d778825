// Offline tuning of the pen's Kalman filter (input/pen/pen_tuning) on the synthetic rig's recordings,
// and the issue's static-noise target measured with the tuned filter on recordings it was not tuned on.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "input/pen/pen_settings.hpp"
#include "input/pen/pen_tuning.hpp"

namespace airclay {
namespace {

RigPath still_path(double depth, unsigned seed) {
  RigPath p;
  p.depth = depth, p.seconds = 3, p.seed = seed;
  return p;
}

RigPath square_path(double depth, unsigned seed) {
  RigPath p;
  p.kind = "square", p.depth = depth, p.seconds = 4, p.seed = seed;
  return p;
}

struct Spread {
  glm::dvec3 raw{0.0}, filtered{0.0};
};

// Per-axis standard deviation of the camera tips and of the filter's, after the first second.
Spread spread(const CameraSeries& series, const TrackOptions& options) {
  const std::vector<PenSample> samples = replay(series, options);
  std::vector<glm::dvec3> raw, filtered;
  for (const PenSample& s : samples)
    if (s.t >= 1.0 && s.camera_tip) raw.push_back(*s.camera_tip), filtered.push_back(s.tip);
  return {per_axis_deviation(raw), per_axis_deviation(filtered)};
}

TEST(PenTuning, TunedOnSomeRecordingsCutsTheStaticDepthNoiseOfOthersToAThird) {
  const StereoCameras cameras = StereoCameras::example();
  const std::vector<CameraSeries> still = {track_rig(still_path(400, 11), cameras), track_rig(still_path(600, 12), cameras)};
  const std::vector<CameraSeries> moving = {track_rig(square_path(400, 13), cameras), track_rig(square_path(600, 14), cameras)};
  PenKalmanOptions untuned;  // the guesses the filter had before it was tuned
  untuned.acceleration_sigma = 15, untuned.sensor_acceleration_sigma = 3.75, untuned.bias_sigma = 20;
  untuned.measurement_sigma = {0.3, 0.3, 1.0};
  const PenTuning tuning = tune_pen_filter(still, moving, untuned);
  const PenKalmanOptions& k = tuning.kalman;
  std::cout << "tuned: R sigma " << k.measurement_sigma.x << " " << k.measurement_sigma.y << " " << k.measurement_sigma.z
            << " mm, acceleration sigma " << k.acceleration_sigma << ", with sensors " << k.sensor_acceleration_sigma
            << " mm/s^2, bias " << k.bias_sigma << "; cost cameras " << tuning.cameras_cost_before << " -> "
            << tuning.cameras_cost_after << ", fused " << tuning.fused_cost_before << " -> " << tuning.fused_cost_after << "\n";
  EXPECT_LT(tuning.cameras_cost_after, tuning.cameras_cost_before);
  EXPECT_LT(tuning.fused_cost_after, tuning.fused_cost_before);
  EXPECT_GT(k.measurement_sigma.z, k.measurement_sigma.x) << "stereo depth is the noisiest axis";

  TrackOptions tuned;
  tuned.kalman = k;
  for (double depth : {300.0, 400.0, 500.0, 600.0, 700.0}) {
    const CameraSeries held = track_rig(still_path(depth, 100 + unsigned(depth)), cameras);  // not tuned on
    CameraSeries cameras_only = held;
    cameras_only.inertial.clear();
    const Spread fused = spread(held, tuned), alone = spread(cameras_only, tuned);
    std::cout << depth / 10 << " cm depth sd: raw " << fused.raw.z << ", filtered cameras only " << alone.filtered.z
              << ", with sensors " << fused.filtered.z << " mm (ratio " << fused.filtered.z / fused.raw.z << ")\n";
    if (depth == 600) {
      EXPECT_LE(fused.filtered.z, fused.raw.z / 3) << "the issue's target at 60 cm";
    }
    EXPECT_LT(fused.filtered.z, fused.raw.z) << depth;
  }
}

TEST(PenFusion, AStrokeFromRestIsNotHeldBackByTheStillDetector) {
  // The pen rests 1 s at the square's first corner (the sensors say still: the filter averages), then
  // traces it. Over the first half second of the motion the filter stays as close to the truth as
  // the cameras are: the detector lets go as the accelerometer sees the stroke begin.
  RigPath p = square_path(600, 21);
  p.seconds = 5, p.rest_seconds = 1;
  const std::vector<PenSample> samples = replay(track_rig(p));
  double filtered = 0, raw = 0, worst = 0;
  int n = 0;
  for (const PenSample& s : samples) {
    if (s.t < 1.0 || s.t >= 1.5 || !s.camera_tip) continue;
    const glm::dvec3 truth = rig_pose(p, s.t).tip;
    filtered += std::pow(glm::length(s.tip - truth), 2), raw += std::pow(glm::length(*s.camera_tip - truth), 2), ++n;
    worst = std::max(worst, glm::length(s.tip - truth));
  }
  ASSERT_GT(n, 10);
  filtered = std::sqrt(filtered / n), raw = std::sqrt(raw / n);
  std::cout << "stroke from rest: RMS " << filtered << " mm filtered, " << raw << " mm cameras, worst " << worst << "\n";
  EXPECT_LT(filtered, 1.5 * raw);
  EXPECT_LT(worst, 0.5);
}

TEST(PenTuning, NeedsAStillRecordingWithEnoughFrames) {
  EXPECT_THROW(tune_pen_filter({}, {}), InputError);
  RigPath out_of_view = still_path(600, 3);
  out_of_view.lit = {false, false, false, false};
  out_of_view.seconds = 1;
  CameraSeries dark = track_rig(out_of_view);
  EXPECT_THROW(still_measurement_sigma(dark), InputError);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(PenSettings, ReadBackWhatTheTuningWritesAndRefuseBadValues) {
  PenKalmanOptions k;
  k.acceleration_sigma = 123, k.measurement_sigma = {0.1, 0.2, 0.3};
  StillOptions still;
  still.accel_noise = 0.07;
  const PenSettings s = pen_settings_from_json(to_json(k, still), {}, "pen");
  EXPECT_EQ(s.track.kalman.acceleration_sigma, 123);
  EXPECT_EQ(s.track.kalman.measurement_sigma, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.track.still.accel_noise, 0.07);
  EXPECT_EQ(s.devices.left_camera, "0") << "missing keys keep their defaults";
  EXPECT_EQ(pen_settings_from_json(nlohmann::json::parse(R"({"cameras": {"left": 2, "right": "/dev/video4"}})"), {}, "pen")
                .devices.right_camera,
            "/dev/video4");
  const auto message = [](const char* text) {
    try {
      pen_settings_from_json(nlohmann::json::parse(text), {}, "pen");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(R"({"kalman": {"bias_sigma": -1}})"), "pen.kalman.bias_sigma: must be a positive number");
  EXPECT_EQ(message(R"({"kalman": {"measurement_sigma": [1, 2]}})"),
            "pen.kalman.measurement_sigma: must be 3 positive numbers (mm: x, y, depth)");
  EXPECT_EQ(message(R"({"sensor_unit": {"vendor_id": 70000}})"), "pen.sensor_unit.vendor_id: must be an integer from 0 to 65535");
  EXPECT_EQ(message(R"({"cameras": 3})"), "pen.cameras: must be an object");
  EXPECT_EQ(pen_settings_from_json(nlohmann::json::parse(R"({"sensor_unit": {"offset_mm": 80}})"), {}, "pen").track.sensor_offset_mm, 80);
  EXPECT_EQ(message(R"({"sensor_unit": {"offset_mm": 500}})"), "pen.sensor_unit.offset_mm: must be a number from -100 to 300");
  const PenSettings gated = pen_settings_from_json(nlohmann::json::parse(R"({"gate_sigmas": 30, "gate_mm": 8, "sensor_rate_samples": true})"), {}, "pen");
  EXPECT_EQ(gated.track.gate_sigmas, 30);
  EXPECT_EQ(gated.track.gate_mm, 8);
  EXPECT_TRUE(gated.track.sensor_rate_samples);
  EXPECT_EQ(message(R"({"sensor_rate_samples": 1})"), "pen.sensor_rate_samples: must be true or false");
  EXPECT_EQ(message(R"({"gate_mm": 0})"), "pen.gate_mm: must be a positive number");
}

}  // namespace
}  // namespace airclay
