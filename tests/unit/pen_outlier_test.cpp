// The Kalman filter's gate on camera tips: a misread tip far from the prediction is left out (its
// sample says "predicted" and "rejected"), and a second in a row restarts the filter from the cameras
// (the filter lost the pen, not the cameras). Legitimate motion - the square, a trembling hand, the
// pivoting pen - never reaches the gate.
#include <gtest/gtest.h>

#include <cmath>

#include "input/pen/pen_samples.hpp"

namespace airclay {
namespace {

RigPath square() {
  RigPath path;
  path.kind = "square", path.depth = 600, path.seconds = 4;
  return path;
}

TEST(PenOutliers, OneMisreadTipIsLeftOut) {
  const RigPath path = square();
  CameraSeries series = track_rig(path);
  const std::size_t bad = 60;
  ASSERT_TRUE(series.seen[bad]);
  series.seen[bad]->tip += glm::dvec3(0, 25, 40);  // LEDs told wrongly: the tip 47 mm off
  for (bool sensors : {true, false}) {
    CameraSeries s = series;
    if (!sensors) s.inertial.clear();
    TrackReport report;
    const std::vector<PenSample> samples = replay(s, {}, &report);
    EXPECT_EQ(report.rejected_camera_tips, 1u) << sensors;
    EXPECT_TRUE(samples[bad].rejected);
    EXPECT_EQ(samples[bad].quality, PenQuality::Predicted);
    // The left-out frame is the filter's prediction (on the cameras alone a constant velocity through
    // the stroke's acceleration: a few mm), the frames after it are tracked as before.
    auto error = [&](std::size_t i) { return glm::length(samples[i].tip - rig_pose(path, samples[i].t).tip); };
    EXPECT_LT(error(bad), sensors ? 0.5 : 5.0) << sensors;
    double after = 0;
    for (std::size_t i = bad + 1; i < bad + 5; ++i) after = std::max(after, error(i));
    EXPECT_LT(after, sensors ? 0.3 : 1.0) << sensors;
    EXPECT_EQ(samples[bad + 1].quality, PenQuality::Tracked);
  }
}

TEST(PenOutliers, ATipThatStaysAwayRestartsTheFilter) {
  // From frame 60 the cameras put the pen 30 mm further (as if the pen were really there): the first
  // such tip is left out, the second restarts the filter, which then follows it.
  CameraSeries series = track_rig(square(), StereoCameras::example(), PenGeometry{}, false);
  for (std::size_t i = 60; i < series.seen.size(); ++i)
    if (series.seen[i]) series.seen[i]->tip.x += 30;
  TrackReport report;
  const std::vector<PenSample> samples = replay(series, {}, &report);
  EXPECT_EQ(report.rejected_camera_tips, 1u);
  EXPECT_TRUE(samples[60].rejected);
  EXPECT_EQ(samples[61].quality, PenQuality::Tracked);
  EXPECT_LT(glm::length(samples[61].tip - *samples[61].camera_tip), 0.5);
}

TEST(PenOutliers, LegitimateMotionNeverReachesTheGate) {
  for (const char* kind : {"square", "pivot", "line", "poses"})
    for (double tremor : {0.0, 1.0}) {
      RigPath path;
      path.kind = kind, path.depth = 550, path.seconds = 4, path.tremor_mm = tremor;
      const CameraSeries series = track_rig(path);
      CameraSeries cameras_only = series;
      cameras_only.inertial.clear();
      for (const CameraSeries* s : {&series, const_cast<const CameraSeries*>(&cameras_only)}) {
        TrackReport report;
        replay(*s, {}, &report);
        EXPECT_EQ(report.rejected_camera_tips, 0u) << kind << ", tremor " << tremor << (s == &series ? ", fused" : ", cameras only");
      }
    }
}

}  // namespace
}  // namespace airclay
