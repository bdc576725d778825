// The pen's filters (thesis section 2.3.1) against ground truth: the complementary filter holds the
// orientation where the gyroscope alone drifts with its bias; the Kalman filter cuts the camera's
// static noise on the synthetic rig, most on the depth axis, and follows a moving pen.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <iostream>
#include <random>

#include "input/pen/axis_carry.hpp"
#include "input/pen/bent_tip.hpp"
#include "input/pen/camera_acceleration.hpp"
#include "input/pen/orientation_filter.hpp"
#include "input/pen/pen_kalman.hpp"
#include "input/pen/pen_samples.hpp"
#include "input/pen/pen_tracker.hpp"
#include "input/pen/pen_tuning.hpp"

namespace airclay {
namespace {

double angle_between(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))))));
}

TEST(OrientationFilter, GravityAndNorthGiveTheOrientation) {
  const glm::dquat truth = glm::angleAxis(0.7, glm::normalize(glm::dvec3(0.3, -0.5, 1.0)));
  const glm::dvec3 up(0, 0, 9.81), field(20, 0, -40);  // north and down-dipping, as in Europe
  const auto q = OrientationFilter::absolute(glm::inverse(truth) * up, glm::inverse(truth) * field);
  ASSERT_TRUE(q);
  EXPECT_LT(angle_between(*q, truth), 1e-6);
  EXPECT_FALSE(OrientationFilter::absolute(glm::dvec3(0.0), field)) << "no gravity, no tilt";
  EXPECT_FALSE(OrientationFilter::absolute(up, glm::dvec3(0, 0, 5))) << "a field along gravity has no north";
}

TEST(OrientationFilter, HoldsTheOrientationWhereTheGyroscopeAloneDrifts) {
  // The pen turning at up to 1 rad/s for 30 s, 100 samples a second; the gyroscope 0.02 rad/s off
  // (bias) and noisy, gravity and the magnetic field noisy too.
  std::mt19937 rng(1);
  std::normal_distribution<double> unit(0.0, 1.0);
  auto noisy = [&](glm::dvec3 v, double sigma) { return v + sigma * glm::dvec3(unit(rng), unit(rng), unit(rng)); };
  auto truth_at = [](double t) {
    return glm::angleAxis(0.8 * std::sin(0.9 * t), glm::dvec3(1, 0, 0)) * glm::angleAxis(0.6 * t, glm::dvec3(0, 0, 1)) *
           glm::angleAxis(0.4 * std::sin(1.3 * t), glm::dvec3(0, 1, 0));
  };
  OrientationFilter filtered;
  glm::dquat integrated{1, 0, 0, 0};
  const glm::dvec3 bias(0.02, -0.015, 0.01), up(0, 0, 9.81), field(20, 0, -40);
  double worst_filtered = 0, final_integrated = 0;
  const double dt = 0.01;
  for (int i = 0; i <= 3000; ++i) {
    const double t = i * dt;
    const glm::dquat q = truth_at(t), next = truth_at(t + dt);
    // Body rates taking q to next over dt: q * exp(w dt) = next.
    const glm::dquat step = glm::inverse(q) * next;
    const glm::dvec3 rates = glm::axis(step) * glm::angle(step) / dt;
    InertialSample s{t, noisy(rates + bias, 0.01), noisy(glm::inverse(q) * up, 0.05), noisy(glm::inverse(q) * field, 0.5)};
    filtered.update(s);
    if (i == 0) integrated = q;
    const double w = glm::length(s.gyro);
    if (i > 0 && w > 0) integrated = glm::normalize(integrated * glm::angleAxis(w * dt, s.gyro / w));
    if (i > 100) worst_filtered = std::max(worst_filtered, angle_between(filtered.orientation(), q));
    final_integrated = angle_between(integrated, q);
    // the next sample's rates are those from t to t + dt, applied at t + dt: integrated lags one step
  }
  std::cout << "orientation after 30 s: gyroscope alone " << final_integrated << "° off, filtered at most "
            << worst_filtered << "° off\n";
  EXPECT_GT(final_integrated, 10) << "the bias integrates";
  EXPECT_LT(worst_filtered, 3.0);
}

TEST(OrientationFilter, TheHandsAccelerationTakenOffLeavesGravity) {
  // A pen held level in orientation, pushed sideways at 0.3 m/s^2 all the time (as a pen turning about
  // its bent tip swings its sensor unit): the accelerometer's gravity leans 30 mrad; told the push (as
  // the cameras see it), the filter keeps the tilt.
  const glm::dquat truth = glm::angleAxis(0.4, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
  const glm::dvec3 push(0.3, -0.1, 0.0), up(0, 0, 9.81), field(20, 0, -40);
  OrientationFilter told, untold;
  for (int i = 0; i <= 1200; ++i) {
    const InertialSample s{i / 120.0, glm::dvec3(0.0), glm::inverse(truth) * (up + push), glm::inverse(truth) * field};
    told.update(s, false, OrientationFilter::HandAcceleration{s.t, push});
    untold.update(s);
  }
  const double told_mrad = glm::radians(angle_between(told.orientation(), truth)) * 1000;
  const double untold_mrad = glm::radians(angle_between(untold.orientation(), truth)) * 1000;
  std::cout << "pushed at 0.32 m/s^2: " << told_mrad << " mrad off told the push, " << untold_mrad << " not told\n";
  EXPECT_GT(untold_mrad, 25);
  EXPECT_LT(told_mrad, 1);
}

TEST(OrientationFilter, AnAccelerationKnownLateIsTakenOffTheSampleItBelongsTo) {
  // The push turning at 2 rad/s (a pen swung round its bent tip), known only 0.1 s late (the cameras'
  // fit is best in its middle): taken off the sample of its own time, gravity comes out right; taken
  // off the newest sample, it is a tenth of a second stale and leans gravity.
  const glm::dquat truth = glm::angleAxis(0.4, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
  const glm::dvec3 up(0, 0, 9.81), field(20, 0, -40);
  auto push = [](double t) { return 0.3 * glm::dvec3(std::cos(2 * t), std::sin(2 * t), 0.0); };
  OrientationFilter matched, stale;
  double matched_sum = 0, stale_sum = 0;
  int n = 0;
  for (int i = 0; i <= 1200; ++i) {
    const double t = i / 120.0;
    const InertialSample s{t, glm::dvec3(0.0), glm::inverse(truth) * (up + push(t)), glm::inverse(truth) * field};
    matched.update(s, false, OrientationFilter::HandAcceleration{t - 0.1, push(t - 0.1)});
    stale.update(s, false, OrientationFilter::HandAcceleration{t, push(t - 0.1)});
    if (t < 5) continue;
    matched_sum += std::pow(glm::radians(angle_between(matched.orientation(), truth)) * 1000, 2);
    stale_sum += std::pow(glm::radians(angle_between(stale.orientation(), truth)) * 1000, 2), ++n;
  }
  const double matched_mrad = std::sqrt(matched_sum / n), stale_mrad = std::sqrt(stale_sum / n);
  std::cout << "a turning push known 0.1 s late: " << matched_mrad << " mrad RMS off taken off its own sample, "
            << stale_mrad << " off the newest\n";
  EXPECT_LT(matched_mrad, 1.0);
  EXPECT_GT(stale_mrad, 2.0);
}

TEST(CameraAcceleration, TheCubicFollowsATurningTipAndKnowsWhenItCannot) {
  // A tip swung round a 30 mm circle at 2 rad/s (120 mm/s^2 toward the centre), seen at 30 Hz, its
  // acceleration asked at sensor samples between frames. Without noise the cubic follows the turn; with
  // 0.05 mm of noise one fit is about as noisy as the acceleration is large, and what counts is that
  // noise averaged over the 0.4 s the orientation filter's gain takes.
  auto tip = [](double t) { return glm::dvec3(30 * std::cos(2 * t), 30 * std::sin(2 * t), 500); };
  auto truth = [](double t) { return -4.0 * glm::dvec3(30 * std::cos(2 * t), 30 * std::sin(2 * t), 0); };
  for (const double sigma : {0.0, 0.05}) {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
    CameraAcceleration fit;
    EXPECT_FALSE(fit.at(0.0)) << "nothing seen yet";
    std::vector<glm::dvec3> errors;
    for (int i = 0; i < 150; ++i) {
      const double t = i / 30.0;
      fit.add(t, tip(t) + (sigma > 0 ? glm::dvec3(noise(rng), noise(rng), noise(rng)) : glm::dvec3(0.0)));
      if (i < 5) {
        EXPECT_FALSE(fit.at(t)) << "a window too short to fit: " << i;
        continue;
      }
      for (double after : {0.0, 0.01, 0.02, 0.03}) {
        const auto a = fit.at(t + after);
        ASSERT_TRUE(a) << t;
        errors.push_back(*a - truth(t + after));
      }
    }
    double one = 0, averaged = 0;
    const std::size_t span = 48;  // 0.4 s of samples
    for (std::size_t k = 0; k < errors.size(); ++k) {
      one += glm::dot(errors[k], errors[k]);
      if (k + span > errors.size()) continue;
      glm::dvec3 mean(0.0);
      for (std::size_t m = k; m < k + span; ++m) mean += errors[m] / double(span);
      averaged += glm::dot(mean, mean);
    }
    one = std::sqrt(one / double(errors.size())), averaged = std::sqrt(averaged / double(errors.size() - span + 1));
    std::cout << "turning tip, " << sigma << " mm of noise: acceleration " << one << " mm/s^2 RMS off (of 120), "
              << averaged << " over 0.4 s\n";
    if (sigma == 0) {
      EXPECT_LT(one, 12) << "the cubic follows the turn";
    }
    EXPECT_LT(averaged, 20) << sigma;
    EXPECT_FALSE(fit.at(5.0 + 0.2)) << "the cameras stopped";
    fit.add(1.0, tip(1.0));  // time went back: a fresh window
    EXPECT_FALSE(fit.at(1.0));
  }
}

// The tip the cameras see for a pen standing still at `depth`, 30 frames a second for 3 s, raw and
// filtered, the sensor unit saying "still" at 120 Hz (zero-velocity updates) when `still_updates`.
struct StaticNoise {
  glm::dvec3 raw{0.0}, filtered{0.0};  // standard deviation per axis (mm)
};
StaticNoise static_noise(double depth, bool still_updates) {
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  PenKalman kalman;
  std::mt19937 rng(21);
  PenPose pose;
  pose.tip = {10, 40, depth};
  pose.axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));
  std::vector<glm::dvec3> raw, filtered;
  for (int i = 0; i < 90; ++i) {
    const auto e = tracker.track(render_pen_frames(cameras, tracker.pen(), pose, RigOptions{}, rng));
    if (!e) continue;
    if (still_updates)
      for (int k = 1; k <= 4 && i > 0; ++k) kalman.measure_still((i - 1) / 30.0 + k / 120.0);
    kalman.measure_position(i / 30.0, e->tip);
    if (i < 30) continue;  // the filter settles in the first second
    raw.push_back(e->tip);
    filtered.push_back(kalman.position());
  }
  return {per_axis_deviation(raw), per_axis_deviation(filtered)};
}

TEST(PenKalman, ZeroVelocityUpdatesCutTheStaticNoiseOfAStillPen) {
  // The filter as tuned (defaults) on the cameras alone leaves a still pen's noise as it is (its Q must
  // let a stroke's corners through); told by the sensors that the pen stands still it averages. The
  // whole chain with the still detector and tuning is in pen_tuning_test.
  for (double depth : {400.0, 600.0}) {
    const StaticNoise alone = static_noise(depth, false), still = static_noise(depth, true);
    std::cout << depth / 10 << " cm static noise (mm, x y depth): raw " << alone.raw.x << " " << alone.raw.y << " "
              << alone.raw.z << ", cameras alone " << alone.filtered.z << ", with still updates " << still.filtered.x << " "
              << still.filtered.y << " " << still.filtered.z << "\n";
    EXPECT_GT(alone.raw.z, alone.raw.x) << "stereo depth is the noisiest axis";
    EXPECT_LE(alone.filtered.z, alone.raw.z * 1.01) << depth;
    EXPECT_LT(still.filtered.z, still.raw.z / 3) << depth;
    EXPECT_LT(still.filtered.x, still.raw.x / 3) << depth;
  }
}

TEST(PenKalman, FollowsAMovingPenWithTheSensorsAcceleration) {
  // A tip moving on a 30 mm circle once a second, the cameras at 30 Hz with 0.5 mm noise, the sensor's
  // acceleration at 120 Hz: between camera frames the filter's position keeps up.
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.5);
  auto at = [](double t) { return glm::dvec3(30 * std::cos(2 * M_PI * t), 30 * std::sin(2 * M_PI * t), 500); };
  auto accel = [&](double t) { return -std::pow(2 * M_PI, 2) * (at(t) - glm::dvec3(0, 0, 500)); };
  PenKalmanOptions options;
  options.measurement_sigma = glm::dvec3(0.5);
  PenKalman with(options), without(options);
  double worst_with = 0, worst_without = 0;
  for (int i = 0; i < 480; ++i) {  // 4 s at 120 Hz
    const double t = i / 120.0;
    with.measure_acceleration(t, accel(t), accel(t) + glm::dvec3(0, 9810, 0));  // gravity along y
    if (i % 4 == 0) {
      const glm::dvec3 seen = at(t) + glm::dvec3(noise(rng), noise(rng), noise(rng));
      with.measure_position(t, seen);
      without.measure_position(t, seen);
    }
    if (t < 1) continue;
    worst_with = std::max(worst_with, glm::length(with.position_at(t) - at(t)));
    worst_without = std::max(worst_without, glm::length(without.position_at(t) - at(t)));
  }
  std::cout << "moving pen: largest error " << worst_with << " mm with the sensor's acceleration, " << worst_without
            << " mm from the cameras alone\n";
  EXPECT_LT(worst_with, worst_without);
  EXPECT_LT(worst_with, 2.0);
}

TEST(PenFusion, TheSensorStreamCarriesTheStrokeThroughAnOcclusion) {
  // The rig's 60 mm square at 60 cm, its camera tips with 0.1 mm noise at 30 Hz, its sensor stream
  // (biased gyroscope, noisy accelerometer and magnetometer) at 120 Hz through the orientation filter
  // into the Kalman filter. The cameras lose the pen for 0.3 s mid-stroke: the fused prediction stays
  // within a few millimetres of the path, where the cameras alone coast on at the last velocity.
  RigPath path;
  path.kind = "square", path.depth = 600, path.seconds = 4;
  const StereoCameras cameras = StereoCameras::example();
  const std::vector<InertialSample> sensors = synthetic_inertial(path, cameras);
  TrackOptions options;
  options.kalman.measurement_sigma = glm::dvec3(0.1);
  PenFusion fused(cameras, options), cameras_only(cameras, options);
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::size_t next = 0;
  double fused_sq = 0, worst_fused_gap = 0, worst_alone_gap = 0;
  int n = 0;
  for (int i = 0; i < 120; ++i) {
    const double t = i / 30.0;
    for (; next < sensors.size() && sensors[next].t <= t + 1e-6; ++next) fused.inertial(sensors[next]);
    const glm::dvec3 truth = rig_pose(path, t).tip;
    const bool occluded = t >= 2.1 && t < 2.4;  // mid-side, the pen at speed
    std::optional<TipEstimate> seen;
    if (!occluded) seen = TipEstimate{}, seen->tip = truth + glm::dvec3(noise(rng), noise(rng), noise(rng));
    const PenSample a = fused.frame(t, seen), b = cameras_only.frame(t, seen);
    ASSERT_EQ(a.quality, occluded ? PenQuality::Predicted : PenQuality::Tracked);
    ASSERT_TRUE(a.orientation || t < 0.1);
    if (occluded) {
      worst_fused_gap = std::max(worst_fused_gap, glm::length(a.tip - truth));
      worst_alone_gap = std::max(worst_alone_gap, glm::length(b.tip - truth));
    } else if (t >= 0.5) {
      fused_sq += std::pow(glm::length(a.tip - truth), 2), ++n;
    }
  }
  const double fused_rms = std::sqrt(fused_sq / n);
  std::cout << "square at 60 cm: fused " << fused_rms << " mm RMS; in the 0.3 s gap worst " << worst_fused_gap
            << " mm fused, " << worst_alone_gap << " mm cameras alone\n";
  EXPECT_LT(fused_rms, 0.2);
  EXPECT_LT(worst_fused_gap, 4.0);
  EXPECT_LT(worst_fused_gap, worst_alone_gap / 3);
}

// A pen tilting at 0.2 rad/s about a level axis, its gyroscope reading 17 mrad/s too much in the body
// frame (no still spell: the orientation filter has not measured it); the cameras see the axis with 0.5
// mrad of noise for 1.5 s, then 3 s of nothing.
struct TiltingPen {
  glm::dvec3 bias{0.01, -0.01, 0.01};  // rad/s, body frame
  glm::dquat start = glm::angleAxis(0.4, glm::normalize(glm::dvec3(1.0, 0.3, 0.0)));
  glm::dquat orientation(double t) const { return glm::angleAxis(0.2 * t, glm::dvec3(0, 1, 0)) * start; }
  glm::dquat gyro(double t) const {  // the body-frame rates with the bias, integrated at 1 kHz
    glm::dquat g(1, 0, 0, 0);
    const int steps = int(std::lround(t * 1000));
    for (int k = 0; k < steps; ++k) {
      const glm::dvec3 w = glm::inverse(orientation((k + 0.5) / 1000.0)) * glm::dvec3(0, 0.2, 0) + bias;
      g = glm::normalize(g * glm::angleAxis(glm::length(w) / 1000.0, glm::normalize(w)));
    }
    return g;
  }
  glm::dvec3 axis(double t) const { return orientation(t) * glm::dvec3(0, 0, 1); }
};

TEST(AxisCarry, TheCamerasMeasureTheBiasAcrossThePenAndTheCarryTakesItOff) {
  const TiltingPen pen;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5e-3);
  AxisCarry carry;
  for (int i = 0; i <= 45; ++i) {
    const double t = i / 30.0;
    const glm::dvec3 seen = glm::normalize(pen.axis(t) + glm::dvec3(noise(rng), noise(rng), noise(rng)));
    carry.seen({t, seen, 0.5e-3 * 0.5e-3, pen.orientation(t), pen.gyro(t)});
  }
  const double t = 1.5 + 3.0;
  const auto c = carry.carried(t, pen.orientation(t), pen.gyro(t), 0.02, 0.005, 0.003);
  ASSERT_TRUE(c);
  const double error = std::acos(std::min(1.0, glm::dot(c->axis, pen.axis(t))));
  // The gyroscope alone: the turn with the bias in it.
  const glm::dvec3 raw = pen.orientation(1.5) * (glm::inverse(pen.gyro(1.5)) * pen.gyro(t)) * glm::inverse(pen.orientation(1.5)) * pen.axis(1.5);
  const double raw_error = std::acos(std::min(1.0, glm::dot(glm::normalize(raw), pen.axis(t))));
  std::cout << "carried 3 s: " << error * 1e3 << " mrad off (sd " << std::sqrt(c->variance) * 1e3 << "), the gyroscope alone "
            << raw_error * 1e3 << " mrad; bias found " << glm::length(c->bias) * 1e3 << " mrad/s\n";
  EXPECT_GT(raw_error, 0.03);
  EXPECT_LT(error, 3e-3);
  EXPECT_LT(error, 3 * std::sqrt(c->variance)) << "its variance says as much";
  EXPECT_GT(std::sqrt(c->variance), 0.2e-3);
}

TEST(AxisCarry, NothingToCarryWithoutAFrameOrLongAfterTheLast) {
  AxisCarry carry;
  EXPECT_FALSE(carry.carried(1.0, {1, 0, 0, 0}, {1, 0, 0, 0}, 0.02, 0.005, 0.01));
  carry.seen({0.0, {0, 0, 1}, 1e-6, {1, 0, 0, 0}, {1, 0, 0, 0}});
  const auto soon = carry.carried(0.1, {1, 0, 0, 0}, {1, 0, 0, 0}, 0.02, 0.005, 0.01);
  ASSERT_TRUE(soon);
  EXPECT_NEAR(soon->axis.z, 1.0, 1e-9);
  EXPECT_FALSE(carry.carried(0.0 + carry.max_age + 0.1, {1, 0, 0, 0}, {1, 0, 0, 0}, 0.02, 0.005, 0.01));
}

TEST(BentTip, PivotCalibrationFindsTheOffsetWithinAMillimetre) {
  // A bent tip 25 mm off the axis at 40 degrees, held on one point 55 cm away while the pen is turned
  // about its axis and tilted: 24 poses through the whole video chain (rendered frames, blobs,
  // triangulation, tip by 2.5-2.7) with the orientation known to 0.5 degrees. The calibration gives
  // d_o and phi; the bent tip of new poses then lands within a millimetre of the point (the issue's
  // target: the bent-tip offset within 1 mm of truth).
  const StereoCameras cameras = StereoCameras::example();
  const glm::dmat3 camera_to_world = glm::transpose(cameras.world_to_camera);
  const BentTip truth{25.0, glm::radians(40.0)};
  const glm::dvec3 pivot(10, 60, 550);
  const glm::dvec3 up_the_pen = glm::normalize(camera_to_world * glm::dvec3(0.1, -1.0, 0.2));
  std::mt19937 rng(12);
  std::normal_distribution<double> wobble(0.0, glm::radians(0.5));
  PenTracker tracker(cameras, PenGeometry{});
  auto pose_at = [&](double roll, double tilt, double tilt_towards) {
    // Body z along the pen, tilted from its base direction, rolled about itself.
    const glm::dvec3 side = glm::normalize(glm::cross(up_the_pen, glm::dvec3(std::cos(tilt_towards), std::sin(tilt_towards), 0)));
    const glm::dvec3 z = glm::angleAxis(tilt, side) * up_the_pen;
    const glm::dvec3 x0 = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), z));
    const glm::dquat level = glm::quat_cast(glm::dmat3(x0, glm::cross(z, x0), z));
    return glm::angleAxis(roll, z) * level;  // body to world
  };
  auto observe = [&](const glm::dquat& body_to_world) -> std::optional<PivotSample> {
    PenPose pose;
    pose.tip = pivot - cameras.world_to_camera * (body_to_world * truth.in_body());
    pose.axis = cameras.world_to_camera * (body_to_world * glm::dvec3(0, 0, 1));
    const auto e = tracker.track(render_pen_frames(cameras, tracker.pen(), pose, RigOptions{}, rng));
    if (!e) return std::nullopt;
    const glm::dquat noisy = glm::angleAxis(wobble(rng), glm::dvec3(1, 0, 0)) * glm::angleAxis(wobble(rng), glm::dvec3(0, 1, 0)) *
                             glm::angleAxis(wobble(rng), glm::dvec3(0, 0, 1)) * body_to_world;
    return PivotSample{e->tip, noisy};
  };
  std::vector<PivotSample> samples;
  for (int i = 0; i < 24; ++i)
    if (auto s = observe(pose_at(i * glm::radians(15.0), glm::radians(10.0 + 15.0 * (i % 3)), i * 1.3))) samples.push_back(*s);
  ASSERT_GE(samples.size(), 20u);
  const auto c = calibrate_bent_tip(samples, cameras.world_to_camera);
  ASSERT_TRUE(c);
  std::cout << "bent tip: d_o " << c->tip.offset_mm << " mm (truth 25), phi " << glm::degrees(c->tip.angle)
            << " degrees (truth 40), pivot " << glm::length(c->pivot - pivot) << " mm off, residual " << c->rms_residual << " mm\n";
  EXPECT_NEAR(c->tip.offset_mm, truth.offset_mm, 1.0);
  EXPECT_LT(glm::length(c->pivot - pivot), 1.0);
  double worst = 0;
  for (int i = 0; i < 8; ++i) {  // new poses: the calibrated bent tip against the point it touches
    const auto s = observe(pose_at(0.4 + i * 0.7, glm::radians(20.0), 2.0 + i));
    if (!s) continue;
    worst = std::max(worst, glm::length(c->tip.apply(s->tip, s->body_to_world, cameras.world_to_camera) - pivot));
  }
  std::cout << "bent tip of new poses: at most " << worst << " mm from the point\n";
  EXPECT_LT(worst, 1.0);
  // The same through the fusion: the sensor unit's gravity and north give the orientation, the sample's
  // tip is the bent one.
  TrackOptions options;
  options.bent_tip = c->tip;
  PenFusion fusion(cameras, options);
  const glm::dquat held = pose_at(1.0, glm::radians(15.0), 0.5);
  fusion.inertial({0.0, glm::dvec3(0.0), glm::inverse(held) * glm::dvec3(0, 0, 9.81), glm::inverse(held) * glm::dvec3(20, 0, -40)});
  const auto seen = observe(held);
  ASSERT_TRUE(seen);
  TipEstimate e;
  e.tip = seen->tip;
  EXPECT_LT(glm::length(fusion.frame(0.0, e).tip - pivot), 1.0);
  EXPECT_FALSE(calibrate_bent_tip(std::vector<PivotSample>(6, samples[0]), cameras.world_to_camera)) << "not turned";
}
TEST(PenFusion, TheCamerasAxisCorrectsTheOrientationInTheKalmanState) {
  // The rig's square at 60 cm with its sensor stream (gyroscope biased 0.01 rad/s): the pen is never
  // quiet long enough for gravity to correct the orientation filter, which drifts tens of mrad. The
  // cameras see the tip (0.1 mm noise) and the axis of four LEDs (1 mrad): the Kalman filter's
  // orientation error state takes the axis as a measurement, and its tilt through the positions.
  // From 2 to 3 s the pen is out of view (lost after 0.5 s, the position filter restarts): the
  // orientation's error is kept, so the fused tilt is right on the first frames back (the axis
  // measures only two of its three directions: started afresh, the roll would be the sensor unit's).
  RigPath path;
  path.kind = "square", path.depth = 600, path.seconds = 4;
  const StereoCameras cameras = StereoCameras::example();
  const std::vector<InertialSample> sensors = synthetic_inertial(path, cameras);
  PenFusion fusion(cameras);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  const PenGeometry pen;
  std::size_t next = 0;
  double axis_alone = 0, axis_fused = 0, tilt_alone = 0, tilt_fused = 0, worst_back_fused = 0, worst_back_alone = 0;
  int n = 0;
  bool lost = false;
  auto angle = [](const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)); };
  for (int i = 0; i < 120; ++i) {
    const double t = i / 30.0;
    for (; next < sensors.size() && sensors[next].t <= t + 1e-6; ++next) fusion.inertial(sensors[next]);
    const PenPose pose = rig_pose(path, t, cameras.world_to_camera);
    TipEstimate seen;
    seen.tip = pose.tip + 0.1 * glm::dvec3(noise(rng), noise(rng), noise(rng));
    seen.axis = glm::normalize(pose.axis + 1e-3 * glm::dvec3(noise(rng), noise(rng), noise(rng)));
    seen.visible = {true, true, true, true};
    seen.rms_line_distance = 0.05;
    double mean = 0, spread = 0;
    for (int k = 0; k < 4; ++k) mean += pen.cumulative(k) / 4;
    for (int k = 0; k < 4; ++k) spread += std::pow(pen.cumulative(k) - mean, 2);
    seen.spread_mm2 = spread, seen.centroid = seen.tip + seen.axis * (pen.spacing[0] + mean), seen.lever_mm = pen.spacing[0] + mean;
    const bool away = t >= 2.0 && t < 3.0;
    const PenSample s = fusion.frame(t, away ? std::nullopt : std::optional(seen));
    lost = lost || s.quality == PenQuality::Lost;
    if (t < 0.5 || !s.orientation || away) continue;
    const glm::dquat truth = rig_body_to_world(pose, cameras.world_to_camera);
    const glm::dvec3 z(0, 0, 1);
    if (t < 3.2) {  // the first frames back
      worst_back_fused = std::max(worst_back_fused, 1000 * angle(glm::inverse(*s.orientation) * z, glm::inverse(truth) * z));
      worst_back_alone = std::max(worst_back_alone, 1000 * angle(glm::inverse(*s.sensor_orientation) * z, glm::inverse(truth) * z));
    }
    axis_alone += std::pow(angle(*s.sensor_orientation * z, truth * z), 2);
    axis_fused += std::pow(angle(*s.orientation * z, truth * z), 2);
    tilt_alone += std::pow(angle(glm::inverse(*s.sensor_orientation) * z, glm::inverse(truth) * z), 2);
    tilt_fused += std::pow(angle(glm::inverse(*s.orientation) * z, glm::inverse(truth) * z), 2);
    ++n;
  }
  axis_alone = 1000 * std::sqrt(axis_alone / n), axis_fused = 1000 * std::sqrt(axis_fused / n);
  tilt_alone = 1000 * std::sqrt(tilt_alone / n), tilt_fused = 1000 * std::sqrt(tilt_fused / n);
  std::cout << "square at 60 cm, RMS mrad: axis " << axis_alone << " sensor unit alone, " << axis_fused << " fused; tilt "
            << tilt_alone << " alone, " << tilt_fused << " fused; back after 1 s away: worst tilt " << worst_back_fused
            << " fused, " << worst_back_alone << " alone\n";
  ASSERT_TRUE(lost);
  EXPECT_LT(worst_back_fused, worst_back_alone / 4) << "kept while the pen was away";
  EXPECT_GT(worst_back_alone, 20.0);
  EXPECT_GT(axis_alone, 20) << "the orientation filter drifts through the strokes";
  EXPECT_LT(axis_fused, 2.0);
  EXPECT_LT(tilt_fused, tilt_alone / 5);
}

TEST(PenKalman, GravityAndTheAxisMeasureTheOrientationError) {
  // A filter whose nominal orientation is 20 mrad off about x (cameras' frame): the cameras' axis
  // along z shows the x and y parts of it and not the roll about z; gravity and north show all three.
  PenKalmanOptions options;
  PenKalman k(options);
  k.measure_position(0, glm::dvec3(0, 0, 500));
  const glm::dvec3 truth(0.02, 0.0, 0.01);  // the rotation from the nominal to the truth
  const glm::dvec3 nominal_axis(0, 0, 1);
  const glm::dvec3 seen = rotation_from_vector(truth) * nominal_axis;
  for (int i = 1; i <= 30; ++i) k.measure_axis(i / 30.0, seen, nominal_axis, 1e-6);
  EXPECT_NEAR(k.orientation_error().x, truth.x, 1e-3);
  EXPECT_NEAR(k.orientation_error().y, truth.y, 1e-3);
  EXPECT_NEAR(k.orientation_error().z, 0.0, 1e-3) << "the roll about the axis is not seen";
  EXPECT_FALSE(k.measure_axis(1.1, glm::dvec3(0, 1, 0), nominal_axis, 1e-6)) << "90 degrees off: not taken";
  for (int i = 1; i <= 240; ++i) k.measure_orientation(1.0 + i / 120.0, truth, 25e-6);
  EXPECT_NEAR(k.orientation_error().z, truth.z, 1e-3);
  // The nominal turned by the whole error: nothing is left of it.
  k.turn_nominal(truth);
  EXPECT_LT(glm::length(k.orientation_error()), 1e-3);
  // Lost pen: the error is kept, and gravity goes on measuring it; a restarted orientation filter: gone.
  k.measure_orientation(3.1, truth, 25e-6);
  k.reset();
  for (int i = 1; i <= 240; ++i) k.measure_orientation(3.1 + i / 120.0, truth, 25e-6);
  EXPECT_NEAR(k.orientation_error().z, truth.z, 2e-3) << "measured while the pen is away";
  k.measure_position(6.0, glm::dvec3(0, 0, 500));
  EXPECT_NEAR(k.orientation_error().z, truth.z, 2e-3) << "kept when it is back";
  k.forget_orientation();
  EXPECT_EQ(glm::length(k.orientation_error()), 0.0);
}

}  // namespace
}  // namespace airclay
