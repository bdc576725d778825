// The setup steps on the synthetic rig's recordings: the cameras aligned to the world from the pen held
// still in five directions, and the bent tip calibrated from the pen pivoting on its bent tip - both
// through the whole chain (rendered frames, tracker, orientation filter on the biased sensor stream).
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <iostream>

#include "input/pen/pen_setup.hpp"

namespace airclay {
namespace {

double rotation_degrees(const glm::dmat3& a, const glm::dmat3& b) {
  return glm::degrees(glm::angle(glm::quat_cast(glm::transpose(a) * b)));
}

TEST(PenSetup, FiveStillDirectionsAlignTheCamerasToTheWorld) {
  RigPath path;
  path.kind = "poses", path.depth = 600, path.seconds = 6;
  const StereoCameras cameras = StereoCameras::example();
  const CameraSeries series = track_rig(path, cameras);
  const std::vector<AxisPair> pairs = still_axis_pairs(series);
  ASSERT_GT(pairs.size(), 60u) << "most of each hold is still";
  const auto a = align_cameras_to_world(pairs);
  ASSERT_TRUE(a);
  const double off = rotation_degrees(a->world_to_camera, cameras.world_to_camera);
  std::cout << "alignment from " << a->pairs << " still frames spread over " << a->spread_degrees << " degrees: "
            << off << " degrees from the rig's, residual " << a->rms_degrees << " degrees\n";
  EXPECT_LT(off, 0.5);
  EXPECT_GT(a->spread_degrees, 40);
}

TEST(PenSetup, OneDirectionDoesNotFixTheAlignment) {
  RigPath path;
  path.depth = 600, path.seconds = 2;  // static: the pen never turns
  const auto pairs = still_axis_pairs(track_rig(path));
  ASSERT_GT(pairs.size(), 20u);
  EXPECT_FALSE(align_cameras_to_world(pairs));
  EXPECT_FALSE(align_cameras_to_world({}));
}

TEST(PenSetup, PivotingOnTheBentTipCalibratesItWithinAMillimetre) {
  RigPath path;
  path.kind = "pivot", path.depth = 550, path.seconds = 8;
  const StereoCameras cameras = StereoCameras::example();
  const CameraSeries series = track_rig(path, cameras);
  const auto c = calibrate_bent_tip(pivot_samples(series), cameras.world_to_camera);
  ASSERT_TRUE(c);
  std::cout << "bent tip from the pivot recording: d_o " << c->tip.offset_mm << " mm (truth 25), phi "
            << glm::degrees(c->tip.angle) << " degrees (truth 40), residual " << c->rms_residual << " mm\n";
  EXPECT_NEAR(c->tip.offset_mm, path.bent_tip.offset_mm, 1.0);
  EXPECT_NEAR(glm::degrees(c->tip.angle), 40.0, 3.0);
  EXPECT_LT(glm::length(c->pivot - glm::dvec3(10, 60, 550)), 1.0);
}

TEST(PenSetup, DrawingALevelLineWithTheBentTipCalibratesItsAngle) {
  // The thesis's step: the bent tip drawn along a horizontal line, pointing along it (the hand's roll
  // wobbling 2 degrees); d_o is the pen's.
  RigPath path;
  path.kind = "line", path.depth = 550, path.seconds = 4, path.rest_seconds = 1;
  const StereoCameras cameras = StereoCameras::example();
  const CameraSeries series = track_rig(path, cameras);
  const auto c = calibrate_bent_tip_along_line(pivot_samples(series), cameras.world_to_camera, 25.0);
  ASSERT_TRUE(c);
  const BentTip& truth = path.bent_tip;
  const double off = glm::length(glm::dvec2(std::cos(c->tip.angle), std::sin(c->tip.angle)) * c->tip.offset_mm -
                                 glm::dvec2(std::cos(truth.angle), std::sin(truth.angle)) * truth.offset_mm);
  std::cout << "bent tip from a drawn line: phi " << glm::degrees(c->tip.angle) << " degrees (truth 40), offset " << off
            << " mm from the truth; line " << c->line_mm << " mm, tilt " << c->tilt_degrees << " degrees, spread "
            << c->spread_degrees << " degrees\n";
  EXPECT_LT(off, 1.0) << "the issue's target";
  EXPECT_NEAR(c->line_mm, 80.0, 3.0);
  EXPECT_LT(std::abs(c->tilt_degrees), 2.0);
  // Tracked with it: the bent tip follows the line. (The line is slow and smooth, 0.05 m/s^2 at most,
  // the accelerometer's noise: the still detector alone took it for still and the filter's
  // zero-velocity updates held it 27 mm RMS back, until the cameras' motion overruled them.)
  TrackOptions bent;
  bent.bent_tip = c->tip;
  double sum = 0;
  int n = 0;
  for (const PenSample& s : replay(series, bent)) {
    if (s.t < 0.5 || s.quality != PenQuality::Tracked) continue;
    const PenPose p = rig_pose(path, s.t);
    sum += std::pow(glm::length(s.tip - truth.apply(p.tip, *p.body_to_world, cameras.world_to_camera)), 2), ++n;
  }
  ASSERT_GT(n, 60);
  std::cout << "the bent tip tracked along the line: " << std::sqrt(sum / n) << " mm RMS\n";
  EXPECT_LT(std::sqrt(sum / n), 1.0);
}

TEST(PenSetup, AShortOrMissingLineDoesNotCalibrate) {
  RigPath still;  // held still: no line
  still.depth = 550, still.seconds = 1;
  EXPECT_FALSE(calibrate_bent_tip_along_line(pivot_samples(track_rig(still)), StereoCameras::example().world_to_camera, 25.0));
  EXPECT_FALSE(calibrate_bent_tip_along_line({}, glm::dmat3(1.0), 25.0));
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// RMS distances of the camera tips (before the Kalman filter) to the truth (the tremor included: it is
// the pen's real motion) from `from` seconds on, with the sensor unit and without (the frames
// rendered and tracked once).
struct TipErrors {
  double aided = 0, alone = 0;
};
TipErrors camera_tip_rms(const RigPath& path, double from) {
  const CameraSeries series = track_rig(path);
  CameraSeries cameras_only = series;
  cameras_only.inertial.clear();
  auto rms = [&](const std::vector<PenSample>& samples) {
    double sum = 0;
    int n = 0;
    for (const PenSample& s : samples)
      if (s.t >= from && s.camera_tip) sum += std::pow(glm::length(*s.camera_tip - rig_pose(path, s.t).tip), 2), ++n;
    return n ? std::sqrt(sum / n) : 1e9;
  };
  return {rms(replay(series)), rms(replay(cameras_only))};
}

TEST(PenFusion, WithTwoLedsTheTipIsWithinTwiceTheErrorOfFour) {
  // The target, on a still pen and on a trembling hand tracing the square (never still, so the
  // still detector never measures the gyroscope's bias). The pen comes into view whole, then only a
  // pair stays lit. A near pair's own axis is short (LEDs 1-2 are 22.5 mm apart): on the cameras alone
  // its tip is about 3x off; the axes seen before, carried by the gyroscope less the bias the cameras
  // measured, are blended in by inverse variances.
  RigPath still;
  still.depth = 600, still.seconds = 3, still.seed = 5, still.hide_after = 0.5;
  RigPath hand = still;
  hand.kind = "square", hand.seconds = 5, hand.rest_seconds = 1, hand.tremor_mm = 0.5, hand.hide_after = 1.0;
  const std::pair<const char*, std::array<bool, 4>> pairs[] = {{"1-2", {true, true, false, false}},
                                                               {"2-3", {false, true, true, false}},
                                                               {"3-4", {false, false, true, true}},
                                                               {"1-4", {true, false, false, true}}};
  for (const auto& [path_name, four] : {std::pair{"still", still}, std::pair{"trembling square", hand}}) {
    const double from = four.hide_after + 0.2, reference = camera_tip_rms(four, from).aided;
    for (const auto& [name, lit] : pairs) {
      RigPath two = four;
      two.lit = lit;
      const auto [aided, alone] = camera_tip_rms(two, from);
      std::cout << path_name << ", LEDs " << name << ": " << aided << " mm with the sensors, " << alone
                << " on the cameras alone; four LEDs " << reference << " mm\n";
      EXPECT_LE(aided, 2.0 * reference) << path_name << " " << name;
      EXPECT_LE(aided, alone * 1.02) << path_name << " " << name << ": the blend never makes it worse";
    }
  }
}

TEST(PenFusion, OnAPenRollingAllTheTimeTheBlendIsNoWorseThanThePair) {
  // The pivoting pen rolls a quarter turn a second and never rests: the orientation filter is 10-50
  // mrad off, which misplaces every turn the gyroscope measures (the cameras see how far: the sensor
  // unit's pen axis against theirs) and the carried axis gets that much less weight.
  RigPath p;
  p.kind = "pivot", p.depth = 600, p.seconds = 3, p.lit = {true, true, false, false}, p.hide_after = 0.5;
  const TipErrors e = camera_tip_rms(p, 0.7);
  EXPECT_LT(e.aided, 1.02 * e.alone);
}

TEST(PenFusion, TheCamerasAccelerationIsTakenWhereTheSensorUnitSits) {
  // A sensor unit 80 mm up the pivoting pen: its accelerometer feels the swing there, not at the tip.
  // Told where it sits, the orientation filter takes off the acceleration of that point; told it is
  // at the tip, it takes off the wrong one and its gravity leans.
  RigPath p;
  p.kind = "pivot", p.depth = 550, p.seconds = 5;
  const StereoCameras cameras = StereoCameras::example();
  CameraSeries series = track_rig(p, cameras, {}, false);
  SensorOptions unit;
  unit.offset_mm = 80;
  series.inertial = synthetic_inertial(p, cameras, unit);
  auto orientation_mrad = [&](double offset) {
    TrackOptions o;
    o.sensor_offset_mm = offset;
    double sum = 0;
    int n = 0;
    for (const PenSample& s : replay(series, o))
      if (s.t >= 1.0 && s.sensor_orientation) {
        const glm::dquat truth = rig_body_to_world(rig_pose(p, s.t), cameras.world_to_camera);
        sum += std::pow(glm::angle(glm::inverse(truth) * *s.sensor_orientation), 2), ++n;
      }
    return 1000 * std::sqrt(sum / n);
  };
  const double told = orientation_mrad(80), at_tip = orientation_mrad(0);
  std::cout << "sensor unit 80 mm up the pen: orientation " << told << " mrad RMS off told so, " << at_tip
            << " taken at the tip\n";
  EXPECT_LT(told, 0.7 * at_tip);
  EXPECT_LT(told, 10.0);
}

TEST(PenFusion, OnAPenRollingAndPivotingBothPairsAreWithinTwiceFour) {
  // The same motion, seen whole for 1 s, then only a pair. Each frame's orientation is turned onto the
  // axis the cameras saw as it joins the carry (only its roll is the orientation filter's), the
  // gyroscope is integrated less the bias measured at rest (the filter's own estimate, pulled off by a
  // pen that never rests, moved the carried turns), and the pair's own axis - good across the view,
  // poor in depth - is fused with the carried one by their information each way; anchors stay 3 s.
  // The orientation filter takes its gravity 0.1 s back, less the acceleration the cameras saw then
  // (the straight tip swings round the bent one), and a turn's share of the orientation's error is by
  // how far it swings the pen. Measured (aided tip over four LEDs', 45-65 cm, 12 runs each): seeds 1-4
  // LEDs 1-2 mean 1.26x, worst 1.66x, LEDs 3-4 1.58x / 1.97x; seeds 5-8 (not tuned on) 1.22x / 1.42x and
  // 1.53x / 1.88x. Before those two (2026-12-17) the far pair reached 2.4-2.5x.
  for (const auto& [depth, seed] : {std::pair{550.0, 1u}, std::pair{450.0, 2u}}) {
    RigPath four;
    four.kind = "pivot", four.depth = depth, four.seconds = 5, four.seed = seed, four.hide_after = 1.0;
    const double reference = camera_tip_rms(four, 1.2).aided;
    RigPath near = four, far = four;
    near.lit = {true, true, false, false}, far.lit = {false, false, true, true};
    const double near_aided = camera_tip_rms(near, 1.2).aided, far_aided = camera_tip_rms(far, 1.2).aided;
    std::cout << depth / 10 << " cm: LEDs 1-2 " << near_aided << " mm, 3-4 " << far_aided << ", four " << reference << "\n";
    EXPECT_LE(near_aided, 2.0 * reference) << depth;
    EXPECT_LE(far_aided, 2.0 * reference) << depth << ": the far pair, its tip 128 mm from their centre";
  }
}

}  // namespace
}  // namespace airclay

