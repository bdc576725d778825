// The sensor unit's faults before the filters: one saturated sample, one absurd one, samples out of
// order, on the rig's square traced at 60 cm with its sensor stream.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <iostream>

#include "input/pen/pen_samples.hpp"
#include "input/pen/sensor_gate.hpp"

namespace airclay {
namespace {

std::size_t nearest(const std::vector<InertialSample>& s, double t) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::abs(s[i].t - t) < std::abs(s[best].t - t)) best = i;
  return best;
}

struct Difference {
  double tip_mm = 0, turn_deg = 0;
  bool all_finite = true;
  std::size_t tracked = 0;
};
Difference against(const std::vector<PenSample>& clean, const std::vector<PenSample>& faulty) {
  Difference d;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const PenSample &a = clean[i], &b = faulty[i];
    d.tracked += b.quality == PenQuality::Tracked;
    if (!std::isfinite(b.tip.x) || !std::isfinite(b.tip.y) || !std::isfinite(b.tip.z)) d.all_finite = false;
    if (a.quality == PenQuality::Tracked && b.quality == PenQuality::Tracked) d.tip_mm = std::max(d.tip_mm, glm::length(a.tip - b.tip));
    if (a.orientation && b.orientation)
      d.turn_deg = std::max(d.turn_deg, glm::degrees(glm::angle(*a.orientation * glm::inverse(*b.orientation))));
  }
  return d;
}

TEST(SensorGate, SaturatedAbsurdAndOutOfOrderSamplesAreDropped) {
  RigPath path;
  path.kind = "square", path.depth = 600, path.seconds = 4, path.seed = 3;
  const CameraSeries series = track_rig(path);
  ASSERT_GT(series.inertial.size(), 400u);
  TrackReport clean_report;
  const std::vector<PenSample> clean = replay(series, {}, &clean_report);
  EXPECT_EQ(clean_report.dropped_sensor_samples, 0u) << "the rig's own stream passes";

  CameraSeries saturated = series;
  InertialSample& spike = saturated.inertial[nearest(saturated.inertial, 2.0)];
  spike.gyro = glm::dvec3(34.9, -34.9, 34.9), spike.accel = glm::dvec3(156.9, 156.9, -156.9);  // 2000 deg/s, 16 g
  CameraSeries absurd = saturated;
  absurd.inertial[nearest(absurd.inertial, 3.0)].gyro = glm::dvec3(1e308, 0, 0);
  absurd.inertial[nearest(absurd.inertial, 3.2)].accel = glm::dvec3(NAN, 0, 0);
  std::swap(absurd.inertial[nearest(absurd.inertial, 3.5)].t, absurd.inertial[nearest(absurd.inertial, 3.5) + 1].t);

  TrackReport report;
  const Difference gated = against(clean, replay(absurd, {}, &report));
  TrackOptions open;  // the gate as good as off, for comparison
  open.sensor_limits.gyro_range = open.sensor_limits.accel_range = 1e300;
  open.sensor_limits.gyro_jump = open.sensor_limits.accel_jump = 1e300;
  const Difference ungated = against(clean, replay(saturated, open));
  std::cout << "one saturated sample: tip " << ungated.tip_mm << " mm, orientation " << ungated.turn_deg
            << " deg off the clean run without the gate; with it (and an absurd, a NaN and two swapped samples) "
            << gated.tip_mm << " mm, " << gated.turn_deg << " deg, " << report.dropped_sensor_samples << " dropped\n";
  EXPECT_TRUE(gated.all_finite);
  EXPECT_EQ(gated.tracked, clean_report.tracked);
  EXPECT_LT(gated.tip_mm, 0.05);
  EXPECT_LT(gated.turn_deg, 0.2);
  EXPECT_GE(report.dropped_sensor_samples, 4u);
  EXPECT_LE(report.dropped_sensor_samples, 6u) << "only the faulty ones";
  EXPECT_GT(ungated.turn_deg, 10 * gated.turn_deg);
}

TEST(SensorGate, AStepThatLastsIsTakenAfterTwoSamples) {
  SensorGate gate;
  auto at = [](double t, double gyro_x) {
    InertialSample s;
    s.t = t, s.gyro = glm::dvec3(gyro_x, 0, 0);
    return s;
  };
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(gate.admit(at(i * 0.005, 0)));
  // A jump of 20 rad/s that stays (a knock, then a real turn).
  EXPECT_FALSE(gate.admit(at(0.025, 20)));
  EXPECT_FALSE(gate.admit(at(0.030, 20)));
  EXPECT_TRUE(gate.admit(at(0.035, 20))) << "the third in a row is the new level";
  EXPECT_TRUE(gate.admit(at(0.040, 20)));
  EXPECT_EQ(gate.dropped(), 2u);
}

}  // namespace
}  // namespace airclay
