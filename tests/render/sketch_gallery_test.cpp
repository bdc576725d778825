// The sketching gallery as goldens (issue 8): each curve network of assets/sketch drawn three ways
// side by side (its curves as tubes, sharp ones red; its polyline mesh; its surface at level 3),
// rendered headlessly and compared with tests/golden/sketch_*.png (docs/sketching.md shows them).
#include <gtest/gtest.h>

#include <cmath>

#include "modelling/sketch/network_file.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/polyline_mesh.hpp"
#include "render/frame.hpp"
#include "render/image_compare.hpp"
#include "render/render_fixture.hpp"
#include "scene/components.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

class SketchGallery : public test::RenderFixture<720, 360>, public ::testing::WithParamInterface<const char*> {};

void add(Scene& scene, const std::string& name, Mesh mesh, glm::dvec3 at, glm::vec3 color) {
  if (mesh.n_faces() == 0) return;
  ObjectSpec spec;
  spec.name = name;
  spec.mesh = std::make_shared<MeshAsset>();
  spec.mesh->mesh = std::move(mesh);
  spec.transform.translation = at;
  spec.color = color;
  assign_object(scene.registry, scene.registry.create(), spec);
}

TEST_P(SketchGallery, NetworkPolylineMeshAndSurface) {
  const std::string name = GetParam();
  const CurveNetwork network = read_curve_network(test::asset("sketch/" + name + ".json"));
  const SketchSurface s = surface_network(network, {3, 4});
  const Bounds b = mesh_bounds(s.surface);
  const double step = 1.25 * std::max({b.size()[0], b.size()[1], b.size()[2]});
  Scene scene;
  const double tube = 0.012 * step;
  add(scene, "curves", curve_tubes(network, tube, false), {-step, 0, 0}, {0.2f, 0.45f, 0.95f});
  add(scene, "sharp curves", curve_tubes(network, tube, true), {-step, 0, 0}, {0.9f, 0.2f, 0.15f});
  add(scene, "polyline mesh", polyline_mesh(network, s.faces.faces, 4), {0, 0, 0}, {0.75f, 0.75f, 0.8f});
  add(scene, "surface", s.surface, {step, 0, 0}, {0.85f, 0.8f, 0.7f});
  RenderOptions options;
  options.grid = false;
  // Close in on the three, a little from above and the side.
  Bounds all = b;
  all.extend(b.min - Vec3(step, 0, 0));
  all.extend(b.max + Vec3(step, 0, 0));
  CameraState camera;
  camera.fov_deg = 30;
  camera.target = to_glm(all.center());
  const double half_width = 0.5 * all.size()[0], aspect = double(kWidth) / kHeight;
  const double distance = 1.1 * half_width / (std::tan(camera.fov_deg * M_PI / 360) * aspect) + 0.5 * all.size()[2];
  camera.eye = camera.target + distance * glm::normalize(glm::dvec3(0.15, 0.35, 1.0));
  const RgbaImage image = renderer_->render(scene, camera, options);
  std::size_t covered = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) covered += std::abs(int(image.at(x, y)[0]) - int(image.at(0, 0)[0])) > 8;
  EXPECT_GT(covered, image.width * image.height / 20) << "an empty picture";
  EXPECT_EQ(test::check_golden(image, "sketch_" + name), "");
}

INSTANTIATE_TEST_SUITE_P(Assets, SketchGallery,
                         ::testing::Values("box-sharp", "box-round", "box-tremor", "truncated-cube", "l-block", "vase-symmetry",
                                           "vase-handle", "submarine"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

}  // namespace
}  // namespace airclay
