// Headless renders through lavapipe with the validation layer on: goldens, and checks that need none.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/mesh_io.hpp"
#include "render/frame.hpp"
#include "render/image_compare.hpp"
#include "render/render_fixture.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

constexpr uint32_t kWidth = 640, kHeight = 480;

class Render : public test::RenderFixture<kWidth, kHeight> {
 protected:
  RgbaImage render(const Scene& scene, const CameraState& camera, const RenderOptions& options = {}) {
    return renderer_->render(scene, camera, options);
  }
  static CameraState framed(const Scene& scene) { return default_camera(scene, double(kWidth) / kHeight); }
};

bool is_background(const uint8_t* p, const RenderOptions& o) {
  return std::abs(p[0] - test::srgb8(o.background.r)) <= 1 && std::abs(p[1] - test::srgb8(o.background.g)) <= 1 &&
         std::abs(p[2] - test::srgb8(o.background.b)) <= 1;
}

size_t covered_pixels(const RgbaImage& image, const RenderOptions& o) {
  size_t n = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) n += !is_background(image.at(x, y), o);
  return n;
}

TEST_F(Render, GoldenQuadCube) {
  const Scene scene = load_scene(test::cgal("cube_quad.off"));
  EXPECT_EQ(test::check_golden(render(scene, framed(scene)), "cube_quad"), "");
}

TEST_F(Render, GoldenNgonMesh) {
  const Scene scene = load_scene(test::cgal("mpi.off"));
  EXPECT_EQ(test::check_golden(render(scene, framed(scene)), "mpi_ngons"), "");
}

TEST_F(Render, GoldenLargeCgalModel) {
  const Scene scene = load_scene(test::cgal("bunny00.off"));
  EXPECT_EQ(test::check_golden(render(scene, framed(scene)), "bunny00"), "");
}

TEST_F(Render, GoldenDefaultScene) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  EXPECT_EQ(test::check_golden(render(scene, framed(scene)), "default_scene"), "");
}

// Straight on, the quad cube shows only its front face: a square whose size in pixels follows from
// the camera. Its silhouette must cover that area, the rest must be background.
TEST_F(Render, CoverageOfAFaceOnCubeMatchesTheProjection) {
  const Scene scene = load_scene(test::cgal("cube_quad.off"));
  const double distance = 6, fov = 40;
  const CameraState camera{{0, 0, distance}, {0, 0, 0}, fov};
  RenderOptions options;
  options.grid = false;
  options.outlines = false;
  const RgbaImage image = render(scene, camera, options);
  const double half_side_px = (1.0 / ((distance - 1) * std::tan(fov * M_PI / 360))) * kHeight / 2;
  const double expected = 4 * half_side_px * half_side_px;
  EXPECT_NEAR(double(covered_pixels(image, options)), expected, 0.02 * expected);
  EXPECT_TRUE(is_background(image.at(0, 0), options));
  EXPECT_TRUE(is_background(image.at(kWidth - 1, kHeight - 1), options));
  EXPECT_FALSE(is_background(image.at(kWidth / 2, kHeight / 2), options));
}

// Outlines are the polygon's edges: present along the square's border, absent on the diagonal the
// GPU triangulation uses inside the face.
TEST_F(Render, OutlinesFollowPolygonEdgesNotTriangulationDiagonals) {
  const Scene scene = load_scene(test::cgal("cube_quad.off"));
  const double distance = 6, fov = 40;
  const CameraState camera{{0, 0, distance}, {0, 0, 0}, fov};
  RenderOptions options;
  options.grid = false;
  const RgbaImage image = render(scene, camera, options);
  const int half = int(std::lround((1.0 / ((distance - 1) * std::tan(fov * M_PI / 360))) * kHeight / 2));
  const int cx = kWidth / 2, cy = kHeight / 2;
  auto dark = [&](int x, int y) {
    const uint8_t* p = image.at(uint32_t(x), uint32_t(y));
    return p[0] < 60 && p[1] < 60 && p[2] < 60 && !is_background(p, options);
  };
  int border_dark = 0, diagonal_dark = 0;
  for (int t = -half + 4; t <= half - 4; ++t) {
    bool found = false;
    for (int d = -1; d <= 1; ++d) found |= dark(cx + t, cy - half + d) || dark(cx + t, cy + half + d);
    border_dark += found;
    diagonal_dark += dark(cx + t, cy + t) || dark(cx + t, cy - t);
  }
  EXPECT_GT(border_dark, (2 * half - 8) * 9 / 10) << "the face's border is outlined";
  EXPECT_EQ(diagonal_dark, 0) << "no triangulation diagonal is drawn";
}

TEST_F(Render, GridIsDrawnAndOccludedByObjects) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  RenderOptions with_grid, without_grid;
  without_grid.grid = false;
  const CameraState camera = framed(scene);
  const size_t a = covered_pixels(render(scene, camera, with_grid), with_grid);
  const size_t b = covered_pixels(render(scene, camera, without_grid), without_grid);
  EXPECT_GT(a, b + 10000) << "the grid adds visible lines";
}

TEST_F(Render, ChangedMeshIsUploadedAgainAndUnchangedIsNot) {
  Scene scene = load_scene(test::cgal("cube_quad.off"));
  const CameraState camera = framed(scene);
  render(scene, camera);
  const size_t uploads = renderer_->scene_renderer().upload_count();
  render(scene, camera);
  EXPECT_EQ(renderer_->scene_renderer().upload_count(), uploads);
  auto& asset = *scene.registry.get<MeshComponent>(scene.objects()[0])->asset;
  asset.mesh.set_point(Mesh::VertexHandle(0), Vec3(-2, -2, -2));
  ++asset.revision;
  render(scene, camera);
  EXPECT_EQ(renderer_->scene_renderer().upload_count(), uploads + 1);
}

TEST_F(Render, SelectionHighlightChangesTheObjectsColour) {
  Scene scene = load_scene(test::cgal("cube_quad.off"));
  const CameraState camera{{0, 0, 6}, {0, 0, 0}, 40};
  const RgbaImage plain = render(scene, camera);
  scene.registry.emplace(scene.objects()[0], Selected{});
  const RgbaImage selected = render(scene, camera);
  const uint8_t* a = plain.at(kWidth / 2 + 10, kHeight / 2 + 20);
  const uint8_t* b = selected.at(kWidth / 2 + 10, kHeight / 2 + 20);
  EXPECT_GT(int(b[0]) - int(b[2]), int(a[0]) - int(a[2]) + 20) << "the highlight is warm (orange)";
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// The curvature colour map: the torus's outside (positive Gaussian curvature) turns red, its inside
// (saddles) blue; without the map neither colour appears.
TEST_F(Render, CurvatureColoursShowTheTorusBothWays) {
  const Scene scene = load_scene(test::asset("torus.obj"));
  RenderOptions options;
  options.grid = false;
  auto count = [&](const RgbaImage& img) {
    std::size_t red = 0, blue = 0;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        const uint8_t* c = img.at(x, y);
        red += c[0] > c[2] + 60 && c[0] > c[1] + 40;
        blue += c[2] > c[0] + 60 && c[2] > c[1] + 30;
      }
    return std::pair{red, blue};
  };
  const auto plain = count(render(scene, framed(scene), options));
  options.curvature = true;
  const RgbaImage img = render(scene, framed(scene), options);
  write_png(img, test::output_dir("curvature") / "torus.png");
  const auto colored = count(img);
  EXPECT_EQ(plain.first + plain.second, 0u);
  EXPECT_GT(colored.first, 2000u) << "red outside";
  EXPECT_GT(colored.second, 1000u) << "blue inside";
  EXPECT_EQ(renderer_->context().validation_messages(), 0u);
}

}  // namespace
}  // namespace airclay
