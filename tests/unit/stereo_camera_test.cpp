// The off-axis pair against equations 3.1-3.9 and the geometry they promise.
#include <gtest/gtest.h>

#include "render/stereo_camera.hpp"

namespace airclay {
namespace {

glm::dvec3 ndc(const CameraView& v, const glm::dvec3& p) {
  const glm::dvec4 c = v.view_projection() * glm::dvec4(p, 1.0);
  return glm::dvec3(c) / c.w;
}

struct Case {
  double fov, aspect, near_plane, convergence, separation;
};
const Case kCases[] = {{45, 16.0 / 9, 1, 600, 20}, {60, 4.0 / 3, 5, 300, 10}, {50, 1.0, 0.5, 1200, 40},
                       {55, 2.0, 2, 450, 15}};

StereoParams params(const Case& c) {
  StereoParams p;
  p.fov_deg = c.fov;
  p.aspect = c.aspect;
  p.near_plane = c.near_plane;
  p.far_plane = 5000;
  p.convergence = c.convergence;
  p.eye_separation = c.separation;
  return p;
}

TEST(OffAxis, FrustumPlanesAreEquations3_1To3_9) {
  for (const Case& c : kCases) {
    const OffAxisFrusta f = off_axis_frusta(params(c));
    const double t = std::tan(c.fov * M_PI / 360);
    const double top = c.near_plane * t;
    const double w_half = c.aspect * c.convergence * t;
    const double small = w_half - c.separation / 2, large = w_half + c.separation / 2;
    const double k = c.near_plane / c.convergence;
    EXPECT_DOUBLE_EQ(f.left_eye.top, top);
    EXPECT_DOUBLE_EQ(f.left_eye.bottom, -top);
    EXPECT_DOUBLE_EQ(f.right_eye.top, top);
    EXPECT_DOUBLE_EQ(f.w_half, w_half);
    EXPECT_DOUBLE_EQ(f.left_eye.left, -small * k);
    EXPECT_DOUBLE_EQ(f.left_eye.right, large * k);
    EXPECT_DOUBLE_EQ(f.right_eye.left, -large * k);
    EXPECT_DOUBLE_EQ(f.right_eye.right, small * k);
  }
}

TEST(OffAxis, BothEyesShareTheProjectionPlaneAndHaveNoVerticalParallax) {
  const CameraState camera{{30, 120, 500}, {0, 20, 0}, 50};
  for (const Case& c : kCases) {
    StereoParams p = params(c);
    p.fov_deg = camera.fov_deg;
    const StereoViews v = stereo_views(camera, p);
    const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const OffAxisFrusta f = off_axis_frusta(p);
    const double h_half = f.w_half / p.aspect;
    // The corners of the plane at the convergence distance are the corners of both eyes' images.
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const glm::dvec3 corner = camera.eye + forward * p.convergence + right * (sx * f.w_half) + up * (sy * h_half);
        for (int e = 0; e < 2; ++e) {
          const glm::dvec3 n = ndc(v.eye[e], corner);
          EXPECT_NEAR(n.x, sx, 1e-9);
          EXPECT_NEAR(n.y, -sy, 1e-9) << "Vulkan's y points down";
        }
      }
    // Any point, any depth: the same image row in both eyes.
    for (double z : {0.3, 0.8, 1.0, 2.5})
      for (double sx : {-0.7, 0.2})
        for (double sy : {-0.6, 0.5}) {
          const glm::dvec3 q = camera.eye + forward * (p.convergence * z) + right * (sx * 100) + up * (sy * 100);
          EXPECT_NEAR(ndc(v.eye[0], q).y, ndc(v.eye[1], q).y, 1e-12);
        }
  }
}

TEST(OffAxis, ParallaxFollowsTheFormulaAndItsSign) {
  const CameraState camera{{0, 0, 800}, {0, 0, 0}, 50};
  StereoParams p = params(kCases[0]);
  p.fov_deg = 50;
  p.convergence = 800;
  p.eye_separation = 800.0 / 30;
  const StereoViews v = stereo_views(camera, p);
  const double width_px = 1280;
  for (double z : {300.0, 600.0, 800.0, 1200.0, 3000.0}) {
    const glm::dvec3 q{40, -25, 800 - z};
    const double measured = (ndc(v.eye[1], q).x - ndc(v.eye[0], q).x) * width_px / 2;  // right minus left
    EXPECT_NEAR(measured, parallax_pixels(p, z, width_px), 1e-9) << z;
    if (z < p.convergence) {
      EXPECT_LT(measured, 0) << "crossed in front of the screen";
    }
    if (z > p.convergence) {
      EXPECT_GT(measured, 0) << "uncrossed behind it";
    }
  }
}

TEST(ToeIn, HasVerticalParallaxOffCentre) {
  const CameraState camera{{0, 0, 600}, {0, 0, 0}, 60};
  StereoParams p = params(kCases[0]);
  p.fov_deg = 60;
  p.convergence = 600;
  p.eye_separation = 20;
  const StereoViews v = stereo_views(camera, p, StereoMethod::ToeIn);
  const glm::dvec3 corner{250, 180, -100};  // off-centre, off the convergence plane
  const double vertical = std::abs(ndc(v.eye[0], corner).y - ndc(v.eye[1], corner).y);
  EXPECT_GT(vertical * 720 / 2, 0.5) << "more than half a pixel of vertical parallax at 720 rows";
  const StereoViews off = stereo_views(camera, p, StereoMethod::OffAxis);
  EXPECT_NEAR(ndc(off.eye[0], corner).y, ndc(off.eye[1], corner).y, 1e-12);
}

TEST(ParallaxBudget, SeparationIsReducedUntilTheNearestPointFits) {
  StereoParams p = params(kCases[0]);
  p.convergence = 600;
  p.eye_separation = 20;
  ViewingSetup setup;
  const double nearest = 200, farthest = 900;
  const double wanted = 60;
  const double d = budgeted_eye_separation(p, setup, nearest, farthest, wanted, setup.max_crossed_mm());
  EXPECT_LT(d, wanted);
  p.eye_separation = d;
  const ParallaxRange r = parallax_range(p, setup, nearest, farthest);
  EXPECT_NEAR(-r.crossed_mm, setup.max_crossed_mm(), 1e-9) << "at the limit, not below it";
  EXPECT_LE(r.uncrossed_mm, setup.interocular_mm);
  // A budget that already holds leaves the wanted separation alone.
  EXPECT_DOUBLE_EQ(budgeted_eye_separation(p, setup, 550, 650, 5, setup.max_crossed_mm()), 5);
}

}  // namespace
}  // namespace airclay
