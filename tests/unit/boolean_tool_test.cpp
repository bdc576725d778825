// Booleans in the application: computed in the background, previewed in place of the two objects,
// applied as one undoable step.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <optional>
#include <cmath>
#include <thread>

#include <glm/gtc/quaternion.hpp>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "interaction/boolean_tool.hpp"
#include "scene/scene_commands.hpp"
#include "unit/test_meshes.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

Scene two_cubes(glm::dvec3 offset) {
  Scene scene;
  auto asset = std::make_shared<MeshAsset>();
  asset->mesh = read_mesh(test::asset("cube.obj"));  // 60 mm, resting on y = 0
  for (int k = 0; k < 2; ++k) {
    ObjectSpec spec{k == 0 ? "left" : "right", asset, Transform{}, {0.8f, 0.5f, 0.3f}, false};
    spec.transform.translation = k == 0 ? glm::dvec3(0.0) : offset;
    assign_object(scene.registry, scene.registry.create(), spec);
  }
  return scene;
}

BooleanTool::State wait(BooleanTool& tool) {
  for (int i = 0; i < 1000 * test::slowdown() && tool.poll() == BooleanTool::State::Computing; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return tool.state();
}

TEST(BooleanTool, PreviewsInPlaceAndAppliesAsOneUndoableStep) {
  Scene scene = two_cubes({30, 30, 30});
  const auto objects = scene.objects();
  CommandStack commands;
  BooleanTool tool;
  tool.start(scene, objects[0], objects[1]);
  ASSERT_EQ(wait(tool), BooleanTool::State::Ready) << tool.error();
  tool.show(BooleanOp::Intersection);
  const Scene preview = tool.preview(scene);
  ASSERT_EQ(preview.objects().size(), 1u) << "the two objects give way to the result";
  const MeshAsset& shown = *preview.registry.get<MeshComponent>(preview.objects()[0])->asset;
  EXPECT_NEAR(mesh_stats(shown.mesh).volume, 30.0 * 30 * 30, 1e-6);
  EXPECT_EQ(scene.objects().size(), 2u) << "previewing changes nothing";
  tool.show(BooleanOp::Union);
  tool.apply(scene, commands);
  EXPECT_EQ(tool.state(), BooleanTool::State::Idle);
  ASSERT_EQ(scene.objects().size(), 1u);
  const Entity result = scene.objects()[0];
  EXPECT_EQ(scene.registry.get<Name>(result)->value, "left + right");
  EXPECT_NEAR(mesh_stats(scene.registry.get<MeshComponent>(result)->asset->mesh).volume, 2 * 216000.0 - 27000.0, 1e-6);
  EXPECT_EQ(commands.size(), 1u);
  commands.undo(scene);
  ASSERT_EQ(scene.objects().size(), 2u);
  EXPECT_EQ(scene.registry.get<Transform>(scene.objects()[1])->translation, glm::dvec3(30, 30, 30));
}

// Two 60 mm cubes sharing a face: the union previewed has the ten other faces, closed.
void expect_pure_union_of_two_cubes(const Scene& scene) {
  BooleanTool tool;
  tool.start(scene, scene.objects()[0], scene.objects()[1]);
  ASSERT_EQ(wait(tool), BooleanTool::State::Ready) << tool.error();
  tool.show(BooleanOp::Union);
  const Scene preview = tool.preview(scene);
  ASSERT_EQ(preview.objects().size(), 1u);
  const MeshStats u = mesh_stats(preview.registry.get<MeshComponent>(preview.objects()[0])->asset->mesh);
  EXPECT_TRUE(u.closed && u.manifold);
  EXPECT_EQ(u.faces, 10u) << "the shared faces are gone";
  EXPECT_NEAR(u.volume, 2 * 216000.0, 1e-6);
}

TEST(BooleanTool, ObjectsSideBySideGiveThePureUnion) {
  Scene scene = two_cubes({60, 0, 0});  // sharing a face
  expect_pure_union_of_two_cubes(scene);
}

TEST(BooleanTool, AQuarterTurnedObjectSideBySideGivesThePureUnion) {
  // A quarter turn made by a quaternion has entries a rounding off 0 and 1 (cos pi/4 squared is not
  // 1/2 in doubles): unsnapped, the shared face is a rounding off coplanar and the union keeps slivers
  // or is refused. The transform snaps such entries, so the turned cube shares the face exactly.
  Scene scene = two_cubes({60, 0, 0});
  Transform& turned = *scene.registry.get<Transform>(scene.objects()[1]);
  turned.rotation = glm::angleAxis(M_PI / 2, glm::dvec3(0, 1, 0));
  turned.translation = {60, 0, 0};  // the cube's centre is on its y axis: turned in place
  const glm::dmat4 m = turned.matrix();
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_TRUE(m[c][r] == 0 || std::abs(m[c][r]) == 1) << c << r << ": " << m[c][r];
  expect_pure_union_of_two_cubes(scene);
}

TEST(BooleanTool, AResultThatCannotBeAManifoldIsNamedAndTheOthersShown) {
  Scene scene = two_cubes({60, 60, 0});  // sharing only an edge: the union would not be a manifold
  BooleanTool tool;
  tool.start(scene, scene.objects()[0], scene.objects()[1]);
  ASSERT_EQ(wait(tool), BooleanTool::State::Ready) << tool.error();
  EXPECT_FALSE(tool.made(BooleanOp::Union));
  EXPECT_NE(tool.why_not(BooleanOp::Union).find("manifold"), std::string::npos) << tool.why_not(BooleanOp::Union);
  EXPECT_NE(tool.shown(), BooleanOp::Union) << "the first result shown is one that was made";
  tool.show(BooleanOp::Union);
  EXPECT_NE(tool.shown(), BooleanOp::Union) << "the union cannot be shown";
  tool.show(BooleanOp::AMinusB);
  const Scene preview = tool.preview(scene);
  ASSERT_EQ(preview.objects().size(), 1u);
  EXPECT_NEAR(mesh_stats(preview.registry.get<MeshComponent>(preview.objects()[0])->asset->mesh).volume, 216000.0, 1e-6)
      << "A minus B is A itself";
  tool.cancel();
  EXPECT_EQ(scene.objects().size(), 2u);
}

TEST(BooleanTool, ReportsItsProgressAndStopsWhenCancelled) {
  Scene scene;
  auto elephant = std::make_shared<MeshAsset>();
  elephant->mesh = read_mesh(test::cgal("elephant.off"));
  for (int k = 0; k < 2; ++k) {
    ObjectSpec spec{k == 0 ? "a" : "b", elephant, Transform{}, {0.8f, 0.5f, 0.3f}, false};
    spec.transform.translation = glm::dvec3(0.013 * k, 0.021 * k, 0.007 * k);
    assign_object(scene.registry, scene.registry.create(), spec);
  }
  BooleanTool tool;
  tool.start(scene, scene.objects()[0], scene.objects()[1]);
  double last = 0;
  bool monotone = true, between = false;
  while (tool.poll() == BooleanTool::State::Computing) {
    monotone = monotone && tool.fraction_done() >= last;
    last = tool.fraction_done();
    between = between || (last > 0 && last < 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(tool.state(), BooleanTool::State::Ready) << tool.error();
  EXPECT_TRUE(monotone);
  EXPECT_TRUE(between) << "some fraction between none and all was seen (the job takes a tenth of a second)";
  EXPECT_EQ(tool.fraction_done(), 1.0);
  // Cancelled right away: back to Idle, no result, and the job is gone.
  tool.start(scene, scene.objects()[0], scene.objects()[1]);
  const auto t0 = std::chrono::steady_clock::now();
  tool.cancel();
  EXPECT_EQ(tool.state(), BooleanTool::State::Idle);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(BooleanTool, WorldMeshesCarryTheTransform) {
  Scene scene = two_cubes({10, 0, 0});
  const Mesh m = world_mesh(scene, scene.objects()[1]);
  EXPECT_NEAR(mesh_bounds(m).min[0], 10.0 - 30.0, 1e-12);
  EXPECT_NEAR(mesh_stats(m).volume, 216000.0, 1e-6);
}

// The four results of a scene, each its volume or nothing where it was not made.
std::array<std::optional<double>, 4> results_of(const Scene& scene) {
  BooleanTool tool;
  tool.start(scene, scene.objects()[0], scene.objects()[1]);
  std::array<std::optional<double>, 4> out;
  EXPECT_EQ(wait(tool), BooleanTool::State::Ready) << tool.error();
  if (tool.state() != BooleanTool::State::Ready) return out;
  for (BooleanOp op : kBooleanOps) {
    if (!tool.made(op)) continue;
    const MeshStats st = mesh_stats(tool.result(op));
    EXPECT_TRUE(tool.result(op).n_faces() == 0 || (st.closed && st.manifold)) << to_string(op);
    out[int(op)] = st.volume;
  }
  return out;
}

TEST(BooleanTool, ObjectsFlushAndTurnedTogetherGiveWhatTheyGiveUnturned) {
  // The placements of BooleanVsCgal.BoxesSideBySideTurnedTogetherAreRightOrRefused, in the scene: in
  // world coordinates the kernel refuses 35 of those 224 results (the shared faces a rounding off
  // coplanar); in A's coordinates the turn is gone and every result is what the unturned pair gives.
  const auto placements = test::flush_turned_placements(60, 60.0);
  int compared = 0, made = 0;
  for (int pair = 0; pair < 60; ++pair) {
    const auto& [offset, angle, axis] = placements[std::size_t(pair)];
    Scene flat = two_cubes(offset), turned = two_cubes(offset);
    const glm::dquat turn = glm::angleAxis(angle, axis);
    for (Entity e : turned.objects()) {  // both turned about the origin, as a group is
      Transform& t = *turned.registry.get<Transform>(e);
      t.rotation = turn * t.rotation;
      t.translation = turn * t.translation;
    }
    const auto expected = results_of(flat), got = results_of(turned);
    for (BooleanOp op : kBooleanOps) {
      SCOPED_TRACE("pair " + std::to_string(pair) + " " + to_string(op));
      const auto& e = expected[int(op)];
      const auto& g = got[int(op)];
      ASSERT_EQ(e.has_value(), g.has_value());
      ++compared;
      if (!e) continue;
      ++made;
      EXPECT_NEAR(*g, *e, 1e-9 * 216000.0);
    }
  }
  std::printf("%d results compared, %d made (the others cannot be manifolds, turned or not)\n", compared, made);
  EXPECT_EQ(compared, 240);
}

TEST(BooleanTool, AnObjectTwistedOnAnotherAndBothTurnedMeetsItFlush) {
  // A cube stood on another and twisted about the vertical, then the pair turned in the air: in A's
  // coordinates B's bottom is exactly in A's top plane (a turn about y leaves y as it was), so the
  // contact is a coplanar one and the union is the pure union: of the shared plane it keeps only what
  // lies under one of the two squares (A's top's corners, B's bottom's), none of where they meet.
  for (double twist : {0.3, 0.5236, 1.1}) {
    SCOPED_TRACE("twist " + std::to_string(twist));
    Scene scene = two_cubes({0, 60, 0});  // 60 mm cubes centred on the y axis: B on A's top
    Transform& b = *scene.registry.get<Transform>(scene.objects()[1]);
    b.rotation = glm::angleAxis(twist, glm::dvec3(0, 1, 0));
    const glm::dquat turn = glm::angleAxis(0.83, glm::normalize(glm::dvec3(1, 2, -1)));
    for (Entity e : scene.objects()) {
      Transform& t = *scene.registry.get<Transform>(e);
      t.rotation = turn * t.rotation;
      t.translation = turn * t.translation + glm::dvec3(11, -7, 5);
    }
    const auto volumes = results_of(scene);
    for (BooleanOp op : {BooleanOp::Union, BooleanOp::AMinusB, BooleanOp::BMinusA}) {
      ASSERT_TRUE(volumes[int(op)]) << to_string(op);
      EXPECT_NEAR(*volumes[int(op)], op == BooleanOp::Union ? 2 * 216000.0 : 216000.0, 1e-9 * 216000.0) << to_string(op);
    }
    BooleanTool tool;
    tool.start(scene, scene.objects()[0], scene.objects()[1]);
    ASSERT_EQ(wait(tool), BooleanTool::State::Ready);
    const Mesh& u = tool.result(BooleanOp::Union);
    auto under_a = [](double x, double z) { return std::abs(x) < 30 && std::abs(z) < 30; };
    auto under_b = [&](double x, double z) {  // B's square: A's turned by the twist about y
      return under_a(x * std::cos(twist) - z * std::sin(twist), x * std::sin(twist) + z * std::cos(twist));
    };
    int in_plane = 0;
    for (auto f : u.faces()) {
      Vec3 c(0, 0, 0);
      bool flat = true;
      int n = 0;
      for (auto v : u.fv_range(f)) flat = flat && u.point(v)[1] == 60.0, c += u.point(v), ++n;
      if (!flat) continue;
      ++in_plane;
      c /= n;
      EXPECT_FALSE(under_a(c[0], c[2]) && under_b(c[0], c[2])) << "face " << f.idx() << " is where the two meet";
    }
    EXPECT_GE(in_plane, 8) << "four corners of A's top and four of B's bottom";
  }
}

TEST(BooleanTool, TheRelativeTransformOfObjectsTurnedTogetherIsTheirOffset) {
  Transform a, b;
  a.rotation = b.rotation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, -2, 1)));
  a.translation = a.rotation * glm::dvec3(0, 0, 0) + glm::dvec3(5, 7, 9);
  b.translation = a.rotation * glm::dvec3(60, 30, 0) + glm::dvec3(5, 7, 9);
  const glm::dmat4 m = relative_transform(a, b);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_EQ(m[c][r], c == r ? 1.0 : 0.0) << c << r;
  EXPECT_EQ(glm::dvec3(m[3]), glm::dvec3(60, 30, 0)) << "exactly: a rounding off the grid is put on it";
  b.translation = a.translation + glm::dvec3(0.1234567, 0, 0);  // not near the grid: left as it is
  EXPECT_NEAR(relative_transform(a, b)[3][0], (glm::transpose(glm::dmat3(a.matrix())) * glm::dvec3(0.1234567, 0, 0)).x, 1e-15);
  b.scale = glm::dvec3(2.0);  // A's frame: B's scale stays B's
  EXPECT_NEAR(glm::determinant(glm::dmat3(relative_transform(a, b))), 8.0, 1e-12);
  a.scale = b.scale = glm::dvec3(49.0);  // 1/49 * 49 is not 1 in doubles; 49 / 49 is
  EXPECT_EQ(glm::dmat3(relative_transform(a, b)), glm::dmat3(1.0));
  a.scale = glm::dvec3(1.0, 2.0, 4.0);
  b.scale = glm::dvec3(1.0);
  b.rotation = a.rotation;
  const glm::dmat4 m2 = relative_transform(a, b);  // into A's stretched coordinates: each axis shrunk by A's scale
  EXPECT_EQ(glm::dvec3(m2 * glm::dvec4(1, 1, 1, 0)), glm::dvec3(1.0, 0.5, 0.25));
}

TEST(BooleanTool, AnObjectThatCrossesItselfIsRefusedWithItsName) {
  Scene scene = two_cubes({30, 30, 30});
  const auto objects = scene.objects();
  // The right object becomes two overlapping cubes in one mesh: it crosses itself.
  Mesh doubled = read_mesh(test::asset("cube.obj"));
  const Mesh second = read_mesh(test::asset("cube.obj"));
  std::vector<Mesh::VertexHandle> added;
  for (auto v : second.vertices()) added.push_back(doubled.add_vertex(second.point(v) + Vec3(20, 20, 20)));
  for (auto f : second.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    for (auto v : second.fv_range(f)) corners.push_back(added[std::size_t(v.idx())]);
    doubled.add_face(corners);
  }
  auto asset = std::make_shared<MeshAsset>();
  asset->mesh = doubled;
  scene.registry.get<MeshComponent>(objects[1])->asset = asset;
  BooleanTool tool;
  tool.start(scene, objects[0], objects[1]);
  ASSERT_EQ(wait(tool), BooleanTool::State::Failed);
  EXPECT_NE(tool.error().find("right crosses itself"), std::string::npos) << tool.error();
}

}  // namespace
}  // namespace airclay
