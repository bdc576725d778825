#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/camera.hpp"

namespace airclay {
namespace {

Bounds box(Vec3 lo, Vec3 hi) {
  Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

TEST(Camera, FramingKeepsEveryCornerInView) {
  for (double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    const Bounds b = box({-120, 0, -60}, {90, 86, 80});
    const CameraState s = frame_bounds(b, 50, aspect);
    const CameraView v = make_camera_view(s, aspect, b);
    for (int c = 0; c < 8; ++c) {
      const glm::dvec4 p{c & 1 ? b.max[0] : b.min[0], c & 2 ? b.max[1] : b.min[1], c & 4 ? b.max[2] : b.min[2], 1};
      const glm::dvec4 clip = v.view_projection() * p;
      const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
      EXPECT_LE(std::abs(ndc.x), 1.0) << aspect;
      EXPECT_LE(std::abs(ndc.y), 1.0) << aspect;
      EXPECT_GE(ndc.z, 0.0);
      EXPECT_LE(ndc.z, 1.0);
    }
  }
}

TEST(Camera, VulkanClipSpaceHasYDown) {
  const CameraState s{{0, 0, 100}, {0, 0, 0}, 50};
  const CameraView v = make_camera_view(s, 1.0, box({-1, -1, -1}, {1, 1, 1}));
  const glm::dvec4 up = v.view_projection() * glm::dvec4(0, 10, 0, 1);
  EXPECT_LT(up.y / up.w, 0.0) << "a point above the target is in the upper half of the image";
}

TEST(Camera, ParsesTheCameraOption) {
  const CameraState s = parse_camera("eye:1,2,3,target:4,5.5,-6,fov:35", CameraState{});
  EXPECT_EQ(s.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.target, glm::dvec3(4, 5.5, -6));
  EXPECT_EQ(s.fov_deg, 35);
  const CameraState partial = parse_camera("fov:20", s);
  EXPECT_EQ(partial.eye, s.eye);
  EXPECT_EQ(partial.fov_deg, 20);
  EXPECT_THROW(parse_camera("eye:1,2", CameraState{}), UsageError);
  EXPECT_THROW(parse_camera("fov:500", CameraState{}), UsageError);
  EXPECT_THROW(parse_camera("look:1,2,3", CameraState{}), UsageError);
}

TEST(OrbitCamera, StateRoundTripsAndOrbitKeepsDistance) {
  const CameraState s{{30, 80, 400}, {10, 20, 0}, 45};
  OrbitCamera cam(s);
  EXPECT_NEAR(glm::length(cam.state().eye - s.eye), 0, 1e-9);
  const double d = glm::length(s.eye - s.target);
  cam.orbit(0.7, -0.3);
  EXPECT_NEAR(glm::length(cam.state().eye - cam.state().target), d, 1e-9);
  cam.zoom(0.5);
  EXPECT_NEAR(glm::length(cam.state().eye - cam.state().target), d * 0.5, 1e-9);
  const glm::dvec3 target = cam.state().target;
  cam.pan(0.2, 0.0);
  EXPECT_GT(glm::length(cam.state().target - target), 1.0);
}

}  // namespace
}  // namespace airclay
