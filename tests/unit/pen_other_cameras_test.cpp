// The chain on cameras other than the rig's (StereoCameras::other_example: 1280 x 800, 80 mm apart,
// 70 degrees across, k1 = -0.25) and a sensor unit at 200 Hz with twice the rig's gyroscope bias and
// noise: the square at 50 cm, clean, in a room, and with the right camera 8 ms late.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "input/pen/pen_samples.hpp"

namespace airclay {
namespace {

struct Errors {
  std::size_t tracked = 0, frames = 0;
  double raw = 0, fused = 0;
};

Errors run(const RigPath& path) {
  const StereoCameras cameras = StereoCameras::other_example();
  CameraSeries series = track_rig(path, cameras, PenGeometry{}, false);
  SensorOptions unit;
  unit.rate = 200, unit.gyro_bias = 0.02, unit.gyro_noise = 0.01, unit.accel_noise = 0.1;
  series.inertial = synthetic_inertial(path, cameras, unit);
  const std::vector<PenSample> samples = replay(series);
  Errors e;
  int n = 0;
  for (const PenSample& s : samples) {
    ++e.frames;
    if (!s.camera_tip || s.quality != PenQuality::Tracked) continue;
    ++e.tracked;
    if (s.t < 0.5) continue;
    const glm::dvec3 truth = rig_pose(path, s.t, cameras.world_to_camera).tip;
    e.raw += std::pow(glm::length(*s.camera_tip - truth), 2), e.fused += std::pow(glm::length(s.tip - truth), 2), ++n;
  }
  e.raw = std::sqrt(e.raw / std::max(n, 1)), e.fused = std::sqrt(e.fused / std::max(n, 1));
  return e;
}

TEST(PenOtherCameras, TheSquareCleanInARoomAndWithCamerasApart) {
  RigPath square;
  square.kind = "square", square.depth = 500, square.seconds = 4;
  RigPath room = square;
  room.room.ambient = room_lamps(2), room.room.glints = room_glints(4);
  RigPath apart = square;
  apart.camera_offset_s = 0.008;
  const Errors clean = run(square), in_room = run(room), late = run(apart);
  for (const auto& [name, e] : {std::pair{"clean", clean}, {"two lamps, four glints", in_room}, {"right camera 8 ms late", late}}) {
    std::cout << name << ": " << e.tracked << " of " << e.frames << " tracked, raw " << e.raw << " mm RMS, fused " << e.fused << "\n";
    EXPECT_EQ(e.tracked, e.frames) << name;
  }
  EXPECT_LT(clean.raw, 0.1);
  EXPECT_LT(clean.fused, 0.1);
  EXPECT_LT(in_room.fused, 1.2 * clean.fused);
  EXPECT_LT(late.fused, 2.5 * clean.fused);
}

}  // namespace
}  // namespace airclay
