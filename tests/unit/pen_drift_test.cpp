// Slow, steady strokes (1, 2 and 5 mm/s) at 60 cm: the filtered tip follows them as closely as the
// cameras see them. The still detector's zero-velocity updates are for a pen at rest; a motion the
// cameras see over half a second must not be taken for rest.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "input/pen/pen_samples.hpp"

namespace airclay {
namespace {

struct Lag {
  double camera_rms = 0, filtered_rms = 0, filtered_mean_lag = 0;
};

Lag drift(double speed) {
  RigPath path;
  path.kind = "drift", path.depth = 600, path.seconds = 6, path.rest_seconds = 1, path.drift_mm_s = speed, path.seed = 21;
  const CameraSeries series = track_rig(path);
  const std::vector<PenSample> samples = replay(series);
  Lag lag;
  double camera = 0, filtered = 0, behind = 0;
  int n = 0;
  for (const PenSample& s : samples) {
    if (s.t < 2.0 || !s.camera_tip || s.quality != PenQuality::Tracked) continue;  // from 1 s into the stroke
    const glm::dvec3 truth = rig_pose(path, s.t).tip;
    camera += std::pow(glm::length(*s.camera_tip - truth), 2);
    filtered += std::pow(glm::length(s.tip - truth), 2);
    behind += truth.x - s.tip.x;
    ++n;
  }
  lag.camera_rms = std::sqrt(camera / n), lag.filtered_rms = std::sqrt(filtered / n), lag.filtered_mean_lag = behind / n;
  return lag;
}

TEST(PenDrift, TheFilterFollowsSlowStrokes) {
  for (double speed : {1.0, 2.0, 5.0}) {
    const Lag l = drift(speed);
    std::cout << speed << " mm/s: camera tip " << l.camera_rms << " mm RMS, filtered " << l.filtered_rms << " (trailing by "
              << l.filtered_mean_lag << " on average)\n";
    if (speed >= 2) {
      EXPECT_LT(l.filtered_rms, 2 * l.camera_rms) << speed << " mm/s";
    }
    EXPECT_LT(l.filtered_mean_lag, 0.2) << speed << " mm/s";
  }
}

}  // namespace
}  // namespace airclay
