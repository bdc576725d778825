#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(SceneFile, DefaultSceneLoadsAFewObjectsOnTheGrid) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  ASSERT_GE(scene.objects().size(), 3u);
  for (Entity e : scene.objects()) {
    const Bounds b = world_bounds(scene.registry, e);
    EXPECT_NEAR(b.min[1], 0.0, 1e-6) << "objects rest on the horizontal plane";
    EXPECT_LT(b.max[1], 450.0) << "inside the working volume";
  }
}

TEST(SceneFile, SaveAndLoadRoundTrip) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  const Entity first = scene.objects()[0];
  scene.registry.get<Transform>(first)->translation = {1, 2, 3};
  // A changed mesh is written beside the scene; unchanged ones are referenced where they are.
  auto* mesh = scene.registry.get<MeshComponent>(first);
  mesh->asset->mesh.set_point(Mesh::VertexHandle(0), Vec3(-40, 0, -40));
  ++mesh->asset->revision;
  scene.camera = CameraState{{1, 2, 300}, {0, 0, 0}, 40};
  const auto dir = test::output_dir("scene_roundtrip");
  save_scene(scene, dir / "saved.json");
  EXPECT_TRUE(std::filesystem::exists(dir / ("saved-" + scene.registry.get<Name>(first)->value + ".off")));

  const Scene again = load_scene(dir / "saved.json");
  ASSERT_EQ(again.objects().size(), scene.objects().size());
  const Entity e = again.objects()[0];
  EXPECT_EQ(again.registry.get<Transform>(e)->translation, glm::dvec3(1, 2, 3));
  EXPECT_EQ(again.registry.get<MeshComponent>(e)->asset->mesh.point(Mesh::VertexHandle(0)), Vec3(-40, 0, -40));
  for (size_t i = 0; i < scene.objects().size(); ++i) {
    const Entity a = scene.objects()[i], b = again.objects()[i];
    EXPECT_EQ(scene.registry.get<Name>(a)->value, again.registry.get<Name>(b)->value);
    EXPECT_EQ(scene.registry.get<Material>(a)->color, again.registry.get<Material>(b)->color);
    EXPECT_NEAR(glm::length(scene.registry.get<Transform>(a)->rotation - again.registry.get<Transform>(b)->rotation), 0,
                1e-12);
  }
  ASSERT_TRUE(again.camera.has_value());
  EXPECT_EQ(again.camera->fov_deg, 40);
}

TEST(SceneFile, MeshFileIsASceneOfOneObjectAtTheOrigin) {
  const Scene scene = load_scene(test::cgal("cow.off"));
  ASSERT_EQ(scene.objects().size(), 1u);
  EXPECT_EQ(*scene.registry.get<Transform>(scene.objects()[0]), Transform{});
}

void expect_scene_error(const std::string& json, const char* fragment) {
  const auto path = test::output_dir("bad_scene") / "bad.json";
  std::ofstream(path) << json;
  try {
    load_scene(path);
    ADD_FAILURE() << "accepted: " << json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SceneFile, BadScenesAreReportedWithTheField) {
  expect_scene_error("{", "not valid JSON");
  expect_scene_error("{\"things\": []}", "\"objects\" array");
  expect_scene_error("{\"objects\": [{\"name\": \"x\"}]}", "objects[0]");
  expect_scene_error("{\"objects\": [{\"mesh\": \"missing.off\"}]}", "no such file");
  const std::string cow = test::cgal("cow.off").string();
  expect_scene_error("{\"objects\": [{\"mesh\": \"" + cow + "\", \"translation\": [1, 2]}]}",
                     "objects[0].translation");
  expect_scene_error("{\"objects\": [{\"mesh\": \"" + cow + "\", \"rotation\": [0, 0, 0, 0]}]}", "zero quaternion");
}

}  // namespace
}  // namespace airclay
