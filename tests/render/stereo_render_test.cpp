// Stereo output modes through lavapipe with the validation layer on: each eye's image lands where the
// mode puts it, parallax has the sign and size the formulas predict, goldens for every mode.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/mesh_io.hpp"
#include "render/frame.hpp"
#include "render/grid.hpp"
#include "render/image_compare.hpp"
#include "render/render_fixture.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

constexpr uint32_t kWidth = 640, kHeight = 360;

class Stereo : public test::RenderFixture<kWidth, kHeight> {
 protected:
  void TearDown() override {
    RenderFixture::TearDown();
    unsetenv("AIRCLAY_FORCE_MULTIVIEW");
  }
};

RenderOptions black() {
  RenderOptions o;
  o.background = {0, 0, 0};
  o.grid = false;
  o.outlines = false;
  return o;
}

const CameraState kCamera{{0, 0, 500}, {0, 0, 0}, 50};

ViewSettings stereo(OutputMode mode) {
  ViewSettings v;
  v.stereo.mode = mode;
  v.stereo.convergence_mm = 500;
  v.stereo.eye_separation_mm = 40;
  v.stereo.parallax_budget = false;
  return v;
}

Entity add_cube(Scene& scene, glm::dvec3 center, double size, glm::vec3 color) {
  static const MeshAssetPtr cube = [] {
    auto a = std::make_shared<MeshAsset>();
    a->mesh = read_mesh(test::asset("cube.obj"));  // 60 mm, resting on y = 0, centred in x and z
    return a;
  }();
  Transform t;
  t.scale = glm::dvec3(size / 60.0);
  t.translation = center - glm::dvec3(0, size / 2, 0);
  const Entity e = scene.registry.create();
  assign_object(scene.registry, e, ObjectSpec{"cube", cube, t, color, false});
  return e;
}

glm::dvec2 ndc(const CameraView& v, const glm::dvec3& p) {
  const glm::dvec4 c = v.view_projection() * glm::dvec4(p, 1.0);
  return glm::dvec2(c) / c.w;
}

bool inside(const CameraView& v, const Bounds& b) {
  for (int c = 0; c < 8; ++c) {
    const glm::dvec2 n = ndc(v, {c & 1 ? b.max[0] : b.min[0], c & 2 ? b.max[1] : b.min[1], c & 4 ? b.max[2] : b.min[2]});
    if (std::abs(n.x) > 1 || std::abs(n.y) > 1) return false;
  }
  return true;
}
bool outside(const CameraView& v, const Bounds& b) {
  for (int c = 0; c < 8; ++c) {
    const glm::dvec2 n = ndc(v, {c & 1 ? b.max[0] : b.min[0], c & 2 ? b.max[1] : b.min[1], c & 4 ? b.max[2] : b.min[2]});
    if (std::abs(n.x) <= 1 && std::abs(n.y) <= 1) return false;
  }
  return true;
}

// Two white cubes 200 mm in front of the eyes near the image's left and right edges. With crossed
// parallax the left eye sees near objects further right: the left cube only the left eye sees, the
// right cube only the right eye.
struct OneEyeScene {
  Scene scene;
  Entity left_only = kNoEntity, right_only = kNoEntity;
};

OneEyeScene one_eye_scene(OutputMode mode) {
  OneEyeScene s;
  const double distance = 150, size = 12;
  const EyeLayout layout = eye_layout(mode, {kWidth, kHeight});
  const double half_width = distance * std::tan(glm::radians(kCamera.fov_deg) / 2) * layout.aspect;
  s.left_only = add_cube(s.scene, {-1.0 * half_width, 0, 500 - distance}, size, {1, 1, 1});
  s.right_only = add_cube(s.scene, {1.0 * half_width, 0, 500 - distance}, size, {1, 1, 1});
  const Bounds objects = scene_bounds(s.scene);
  const StereoFrame f = stereo_frame(kCamera, layout.aspect, objects, visible_bounds(objects), stereo(mode).stereo);
  const StereoViews v = stereo_views(kCamera, f.params);
  const Bounds l = world_bounds(s.scene.registry, s.left_only), r = world_bounds(s.scene.registry, s.right_only);
  EXPECT_TRUE(inside(v.eye[0], l) && outside(v.eye[1], l)) << "precondition: the left cube is the left eye's only";
  EXPECT_TRUE(inside(v.eye[1], r) && outside(v.eye[0], r)) << "precondition: the right cube is the right eye's only";
  return s;
}

struct ChannelSums {
  double r = 0, g = 0, b = 0;
  size_t lit = 0;  // pixels with any channel above zero
};
ChannelSums sums(const RgbaImage& img, uint32_t x0, uint32_t x1, uint32_t y0 = 0, uint32_t y1 = kHeight,
                 int row_parity = -1) {
  ChannelSums s;
  for (uint32_t y = y0; y < y1; ++y) {
    if (row_parity >= 0 && int(y & 1) != row_parity) continue;
    for (uint32_t x = x0; x < x1; ++x) {
      const uint8_t* p = img.at(x, y);
      s.r += p[0];
      s.g += p[1];
      s.b += p[2];
      s.lit += (p[0] | p[1] | p[2]) != 0;
    }
  }
  return s;
}

TEST_F(Stereo, AnaglyphsPutEachEyeOnlyInItsFilterChannels) {
  for (OutputMode mode : {OutputMode::AnaglyphRedBlue, OutputMode::AnaglyphRedCyan, OutputMode::AnaglyphDubois}) {
    const OneEyeScene s = one_eye_scene(mode);
    const RgbaImage img = renderer_->render(s.scene, kCamera, black(), stereo(mode));
    write_png(img, test::output_dir("stereo_" + to_string(mode)) / "one_eye.png");
    const ChannelSums left = sums(img, 0, kWidth / 2), right = sums(img, kWidth / 2, kWidth);
    EXPECT_GT(left.lit, 20u) << to_string(mode) << ": the left-only cube is visible";
    EXPECT_GT(right.lit, 20u) << to_string(mode);
    EXPECT_GT(left.r, 0) << to_string(mode);
    EXPECT_EQ(left.g, 0) << to_string(mode) << ": the left eye's image is in red only";
    EXPECT_EQ(left.b, 0) << to_string(mode);
    EXPECT_EQ(right.r, 0) << to_string(mode) << ": the right eye's image has no red";
    EXPECT_GT(right.b, 0) << to_string(mode);
    if (mode == OutputMode::AnaglyphRedBlue) EXPECT_EQ(right.g, 0) << "red-blue: the right eye is blue only";
    else EXPECT_GT(right.g, 0) << to_string(mode) << ": cyan is green and blue";
  }
}

TEST_F(Stereo, SideBySideTopBottomAndInterlacedPlaceEachEye) {
  struct Case {
    OutputMode mode;
    bool swap;
  };
  for (const Case c : {Case{OutputMode::SideBySideFull, false}, Case{OutputMode::SideBySideHalf, false},
                       Case{OutputMode::SideBySideFull, true}, Case{OutputMode::TopBottom, false},
                       Case{OutputMode::Interlaced, false}, Case{OutputMode::Interlaced, true}}) {
    const OneEyeScene s = one_eye_scene(c.mode);
    ViewSettings v = stereo(c.mode);
    v.stereo.swap_eyes = c.swap;
    const RgbaImage img = renderer_->render(s.scene, kCamera, black(), v);
    // Where the first-shown eye's image goes, and where the other's.
    ChannelSums first_place, second_place;
    if (c.mode == OutputMode::TopBottom) {
      first_place = sums(img, 0, kWidth, 0, kHeight / 2);
      second_place = sums(img, 0, kWidth, kHeight / 2, kHeight);
    } else if (c.mode == OutputMode::Interlaced) {
      first_place = sums(img, 0, kWidth, 0, kHeight, 0);
      second_place = sums(img, 0, kWidth, 0, kHeight, 1);
    } else {
      first_place = sums(img, 0, kWidth / 2);
      second_place = sums(img, kWidth / 2, kWidth);
    }
    // Each eye sees one cube: both places show exactly one cube's worth of pixels...
    EXPECT_GT(first_place.lit, 10u) << to_string(c.mode);
    EXPECT_GT(second_place.lit, 10u) << to_string(c.mode);
    // ...and which cube tells the eye: the left eye's cube is on the left of its image.
    auto left_part = [&](bool first) {
      if (c.mode == OutputMode::TopBottom)
        return first ? sums(img, 0, kWidth / 2, 0, kHeight / 2) : sums(img, 0, kWidth / 2, kHeight / 2, kHeight);
      if (c.mode == OutputMode::Interlaced) return sums(img, 0, kWidth / 2, 0, kHeight, first ? 0 : 1);
      return first ? sums(img, 0, kWidth / 4) : sums(img, kWidth / 2, 3 * kWidth / 4);
    };
    const bool left_first = !c.swap;
    EXPECT_EQ(left_part(true).lit > 0, left_first) << to_string(c.mode) << (c.swap ? " swapped" : "");
    EXPECT_EQ(left_part(false).lit > 0, !left_first) << to_string(c.mode) << (c.swap ? " swapped" : "");
  }
}

// A marker's horizontal offset between the eyes, measured in a red-blue anaglyph, is the parallax
// equations predict: crossed (negative, left eye's image to the right) nearer than the convergence
// plane, uncrossed beyond it.
TEST_F(Stereo, DisparityOfAMarkerMatchesTheFormula) {
  for (double z_eye : {300.0, 400.0, 800.0, 1200.0}) {
    Scene scene;
    add_cube(scene, {30, 10, 500 - z_eye}, 10, {1, 1, 1});
    const ViewSettings v = stereo(OutputMode::AnaglyphRedBlue);
    const RgbaImage img = renderer_->render(scene, kCamera, black(), v);
    double sx[2] = {0, 0}, sw[2] = {0, 0};
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kWidth; ++x) {
        const uint8_t* p = img.at(x, y);
        sx[0] += p[0] * (x + 0.5);
        sw[0] += p[0];
        sx[1] += p[2] * (x + 0.5);
        sw[1] += p[2];
      }
    ASSERT_GT(sw[0], 0);
    ASSERT_GT(sw[1], 0);
    const double measured = sx[1] / sw[1] - sx[0] / sw[0];  // right eye's x minus left eye's x
    // The cube's front face is nearer than its centre: predict for the depth of the visible face.
    const StereoParams p = renderer_->last_frame().stereo_frame.params;
    const double predicted = parallax_pixels(p, z_eye - 5, kWidth);
    EXPECT_NEAR(measured, predicted, 0.6) << "at " << z_eye << " mm";
    EXPECT_EQ(measured < 0, z_eye < 500) << "sign at " << z_eye << " mm";
  }
}

TEST_F(Stereo, MultiviewMatchesTwoPassWhereNothingIsClipped) {
  Scene scene;
  add_cube(scene, {-20, 0, 0}, 60, {0.8f, 0.5f, 0.3f});
  add_cube(scene, {50, 20, -80}, 40, {0.3f, 0.6f, 0.8f});
  RenderOptions o;
  o.grid = false;
  const ViewSettings v = stereo(OutputMode::SideBySideFull);
  const RgbaImage two_pass = renderer_->render(scene, kCamera, o, v);
  EXPECT_FALSE(renderer_->last_frame().multiview) << "lavapipe defaults to two passes";
  setenv("AIRCLAY_FORCE_MULTIVIEW", "1", 1);
  const RgbaImage multiview = renderer_->render(scene, kCamera, o, v);
  ASSERT_TRUE(renderer_->last_frame().multiview);
  const test::ImageDifference d = test::compare_images(two_pass, multiview);
  EXPECT_EQ(d.differing_fraction, 0.0);
  EXPECT_LT(d.mean_difference, 0.01);
}

// Watches the lavapipe defect that keeps multiview off there: a mesh crossing the view's edge is drawn
// into the left eye only. When this starts failing, Mesa has fixed it: let lavapipe use multiview.
TEST_F(Stereo, LavapipeMultiviewDefectIsStillPresent) {
  if (renderer_->context().driver_id() != VK_DRIVER_ID_MESA_LLVMPIPE) GTEST_SKIP() << "lavapipe only";
  Scene scene;
  add_cube(scene, {0, -200, 0}, 800, {0.3f, 0.6f, 0.8f});  // larger than the view: clipped
  const ViewSettings v = stereo(OutputMode::SideBySideFull);
  const RgbaImage two_pass = renderer_->render(scene, kCamera, black(), v);
  setenv("AIRCLAY_FORCE_MULTIVIEW", "1", 1);
  const RgbaImage multiview = renderer_->render(scene, kCamera, black(), v);
  EXPECT_GT(sums(two_pass, kWidth / 2, kWidth).lit, 1000u);
  EXPECT_EQ(sums(multiview, kWidth / 2, kWidth).lit, 0u) << "the right eye got the clipped mesh: defect fixed?";
}

TEST_F(Stereo, GoldenForEveryMode) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  const CameraState camera = default_camera(scene, double(kWidth) / kHeight);
  for (size_t m = 1; m < output_mode_names().size(); ++m) {
    ViewSettings v;
    v.stereo.mode = OutputMode(m);
    EXPECT_EQ(test::check_golden(renderer_->render(scene, camera, RenderOptions{}, v), "stereo_" + to_string(OutputMode(m))), "");
  }
}

}  // namespace
}  // namespace airclay
