#include <gtest/gtest.h>

#include "scene/picking.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(Picking, RayFromTheFrontHitsTheNearestObjectThroughItsTransform) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  Picker picker;
  for (Entity e : scene.objects()) {
    const Bounds b = world_bounds(scene.registry, e);
    const glm::dvec3 c = to_glm(b.center());
    const auto hit = picker.pick(scene, c + glm::dvec3(0, 0, 1000), glm::dvec3(0, 0, -1));
    ASSERT_TRUE(hit.has_value());
    // The ray may meet another object in front first; then that one must be nearer along the ray.
    if (hit->entity != e) EXPECT_LT(hit->distance, 1000 - (b.max[2] - c.z));
    else EXPECT_TRUE(hit->point.z >= b.min[2] - 1e-9 && hit->point.z <= b.max[2] + 1e-9) << hit->point.z;
  }
  EXPECT_FALSE(picker.pick(scene, {0, 1000, 0}, {0, 1, 0}).has_value()) << "pointing away from everything";
}

TEST(Picking, FollowsAMovedObject) {
  Scene scene = load_scene(test::cgal("cube_quad.off"));
  Picker picker;
  const Entity e = scene.objects()[0];
  EXPECT_TRUE(picker.pick(scene, {0, 0, 10}, {0, 0, -1}).has_value());
  scene.registry.get<Transform>(e)->translation = {100, 0, 0};
  EXPECT_FALSE(picker.pick(scene, {0, 0, 10}, {0, 0, -1}).has_value());
  const auto hit = picker.pick(scene, {100, 0, 10}, {0, 0, -1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 9.0, 1e-12);
  EXPECT_NEAR(hit->point.z, 1.0, 1e-12);
}

}  // namespace
}  // namespace airclay
