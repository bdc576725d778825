// The setup steps on the synthetic rig's recordings: the cameras aligned to the world from the pen held
// still in five directions, and the bent tip calibrated from the pen pivoting on its bent tip - both
// through the whole chain (rendered frames, tracker, orientation filter on the biased sensor stream).
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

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

}  // namespace
}  // namespace airclay
