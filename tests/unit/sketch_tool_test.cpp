// The sketch tool of the application (interaction/sketch_tool): strokes become undoable steps, the
// surface is rebuilt in the background into the scene's "sketch" object, the preview draws the
// curves, a hole and a failed stroke.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/mesh_checks.hpp"
#include "interaction/sketch_tool.hpp"
#include "modelling/self_intersection.hpp"
#include "scene/components.hpp"
#include "unit/sketch_strokes.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

void draw(SketchTool& tool, Scene& scene, CommandStack& commands, const std::vector<glm::dvec3>& stroke) {
  tool.begin_stroke();
  for (const glm::dvec3& p : stroke) tool.add_point(p);
  tool.end_stroke(scene, commands);
}

// Polls until the background rebuild is done and shown.
void settle(SketchTool& tool, Scene& scene) {
  for (int i = 0; i < 400 * test::slowdown(); ++i) {
    tool.poll(scene);
    if (!tool.computing()) {
      tool.poll(scene);
      if (!tool.computing()) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  FAIL() << "the surface was not rebuilt";
}

Entity sketch_object(const Scene& scene) {
  for (Entity e : scene.objects())
    if (const auto* name = scene.registry.get<Name>(e); name && name->value == "sketch") return e;
  return kNoEntity;
}

TEST(SketchTool, StrokesAreUndoableStepsAndTheSurfaceFollowsInTheScene) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  tool.modes.sharp = true;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  EXPECT_EQ(commands.size(), 12u);
  EXPECT_EQ(commands.undo_name(), "sketch: sharp curve");
  settle(tool, scene);
  ASSERT_TRUE(tool.surface());
  EXPECT_EQ(tool.surface()->faces.faces.size(), 6u);
  const Entity e = sketch_object(scene);
  ASSERT_NE(e, kNoEntity);
  EXPECT_EQ(scene.registry.get<MeshComponent>(e)->asset->mesh.n_faces(), 6u * 16 * 64);
  // The preview draws the curves (sharp ones apart) and the scene itself is left alone.
  const Scene preview = tool.preview(scene);
  EXPECT_EQ(preview.objects().size(), scene.objects().size() + 1);
  // Undo a curve: the two faces beside it become one (six-sided).
  commands.undo(scene);
  EXPECT_EQ(tool.network().curves().size(), 11u);
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->faces.faces.size(), 5u);
  commands.redo(scene);
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->faces.faces.size(), 6u);
  // Clear, then undo the clear.
  tool.clear(scene, commands);
  settle(tool, scene);
  EXPECT_EQ(sketch_object(scene), kNoEntity);
  commands.undo(scene);
  settle(tool, scene);
  EXPECT_NE(sketch_object(scene), kNoEntity);
}

TEST(SketchTool, HoleModeCutsTheNextLoopAndABadStrokeIsReported) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  tool.modes.hole = true;
  draw(tool, scene, commands, test::arc_stroke({50, 80, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI));
  EXPECT_FALSE(tool.modes.hole);  // one hole per press
  EXPECT_EQ(tool.network().holes().size(), 1u);
  EXPECT_EQ(commands.undo_name(), "sketch: hole");
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->faces.faces.size(), 5u + 4);
  // A hole drawn off the surface: nothing changes, the status says why.
  tool.modes.hole = true;
  const std::size_t steps = commands.size();
  draw(tool, scene, commands, test::arc_stroke({50, 300, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI));
  EXPECT_EQ(commands.size(), steps);
  EXPECT_NE(tool.status().find("not on the surface"), std::string::npos) << tool.status();
  // A loop too small to be one (4 mm across: ends met, 12 mm round): refused with the size it needs,
  // the hole mode kept for the next try.
  draw(tool, scene, commands, test::arc_stroke({50, 80, 30}, {1, 0, 0}, {0, 0, 1}, 2, 0, 2 * M_PI));
  EXPECT_EQ(commands.size(), steps);
  EXPECT_TRUE(tool.modes.hole);
  EXPECT_NE(tool.status().find("at least 32 mm round"), std::string::npos) << tool.status();
}

TEST(SketchTool, APickedCurveIsMadeSharpOrDeletedAsOneStepEach) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  // A ray down onto the top front edge (y = 80, z = 60) at x = 50.
  tool.select_near({50, 200, 60}, {0, -1, 0}, 5);
  ASSERT_GE(tool.selected(), 0);
  const NetworkCurve& picked = tool.network().curve(tool.selected());
  EXPECT_NEAR(picked.points[picked.points.size() / 2].y, 80, 4);
  EXPECT_NEAR(picked.points[picked.points.size() / 2].z, 60, 4);
  tool.toggle_sharp_selected(scene, commands);
  EXPECT_EQ(commands.undo_name(), "sketch: curve sharp");
  EXPECT_TRUE(tool.network().curve(tool.selected()).sharp);
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->crease_edges, 4u * 8);  // one curve of 4 base segments, at level 3
  tool.delete_selected(scene, commands);
  EXPECT_EQ(tool.network().curves().size(), 11u);
  EXPECT_EQ(tool.selected(), -1);
  commands.undo(scene);
  commands.undo(scene);
  EXPECT_EQ(tool.network().curves().size(), 12u);
  for (const NetworkCurve& c : tool.network().curves()) EXPECT_FALSE(c.sharp);
  // Nothing near: nothing picked.
  tool.select_near({500, 500, 500}, {1, 0, 0}, 5);
  EXPECT_EQ(tool.selected(), -1);
}

TEST(SketchTool, AFaceGuessedWrongIsOpenedTheHolesClosedTheSidesFlipped) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  settle(tool, scene);
  const double volume = mesh_stats(tool.surface()->surface).volume;
  ASSERT_GT(volume, 0);
  // Looking down at the top face.
  tool.open_face_at(scene, commands, {50, 300, 30}, {0, -1, 0});
  EXPECT_EQ(commands.undo_name(), "sketch: open a face");
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->faces.faces.size(), 5u);
  EXPECT_EQ(mesh_stats(tool.surface()->surface).boundary_loops, 1u);
  tool.close_holes(scene, commands);
  settle(tool, scene);
  EXPECT_EQ(tool.surface()->faces.faces.size(), 6u);
  tool.flip(scene, commands);
  settle(tool, scene);
  EXPECT_NEAR(mesh_stats(tool.surface()->surface).volume, -volume, 1e-4 * volume);  // inside out (the fits converge to 1 um)
  // Nothing under the cursor: said, nothing done.
  const std::size_t steps = commands.size();
  tool.open_face_at(scene, commands, {500, 500, 500}, {1, 0, 0});
  EXPECT_EQ(commands.size(), steps);
  EXPECT_NE(tool.status().find("no face under the cursor"), std::string::npos);
}

TEST(SketchTool, AGuideStrokeSkinsATubeBetweenTheLastTwoLoopsAlongIt) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  // Two holes in the top, then a guide arching 60 mm above from one to the other.
  for (double x : {25.0, 75.0}) {
    tool.modes.hole = true;
    draw(tool, scene, commands, test::arc_stroke({x, 80, 30}, {1, 0, 0}, {0, 0, 1}, 10, 0, 2 * M_PI));
  }
  ASSERT_EQ(tool.network().holes().size(), 2u);
  tool.modes.guide = true;
  draw(tool, scene, commands, test::arc_stroke({50, 80, 30}, {-1, 0, 0}, {0, 1, 0}, 25, 0, M_PI));
  EXPECT_FALSE(tool.modes.guide);
  EXPECT_EQ(commands.undo_name(), "sketch: skin") << tool.status();
  double highest = 0;
  for (const NetworkCurve& c : tool.network().curves())
    for (const glm::dvec3& p : c.points) highest = std::max(highest, p.y);
  EXPECT_GT(highest, 100);  // the tube follows the guide's arch
  settle(tool, scene);
  ASSERT_TRUE(tool.surface()) << tool.status();
  const MeshStats stats = mesh_stats(tool.surface()->surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_EQ(stats.genus, 1);  // a handle on the box
  EXPECT_FALSE(find_self_intersection(tool.surface()->surface));
}

// Three holes in the box's top: the last two drawn would be the middle and the right one; picking
// the left and the right (alt + click into them) skins those two instead, and the two loops a skin
// would join are drawn. A click at nothing picks nothing and keeps the loops picked.
TEST(SketchTool, PickedLoopsAreTheOnesSkinned) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) draw(tool, scene, commands, stroke);
  for (double x : {20.0, 50.0, 80.0}) {
    tool.modes.hole = true;
    draw(tool, scene, commands, test::arc_stroke({x, 80, 30}, {1, 0, 0}, {0, 0, 1}, 7, 0, 2 * M_PI));
  }
  ASSERT_EQ(tool.network().holes().size(), 3u) << tool.status();
  EXPECT_EQ(tool.loops_for_skinning(), 2u);
  const std::size_t objects = tool.preview(scene).objects().size();
  EXPECT_FALSE(tool.pick_loop({500, 300, 500}, {1, 0, 0}));  // into empty space
  EXPECT_EQ(tool.loops_for_skinning(), 2u);
  for (double x : {20.0, 80.0}) EXPECT_TRUE(tool.pick_loop({x, 300, 30}, {0, -1, 0})) << x;
  EXPECT_EQ(tool.preview(scene).objects().size(), objects);  // the loops to skin: one object, redrawn
  tool.skin_last_loops(scene, commands);
  ASSERT_EQ(commands.undo_name(), "sketch: skin") << tool.status();
  EXPECT_EQ(tool.loops_for_skinning(), 0u);
  // The tube's curves arch from the left hole to the right one; none ends at the middle hole.
  int arches = 0;
  for (const NetworkCurve& c : tool.network().curves()) {
    double highest = 0;
    for (const glm::dvec3& p : c.points) highest = std::max(highest, p.y);
    if (highest < 95) continue;
    ++arches;
    const double a = std::min(c.points.front().x, c.points.back().x), b = std::max(c.points.front().x, c.points.back().x);
    EXPECT_NEAR(a, 20, 9);
    EXPECT_NEAR(b, 80, 9);
  }
  EXPECT_EQ(arches, 4);  // one a node of each four-node loop
  settle(tool, scene);
  ASSERT_TRUE(tool.surface()) << tool.status();
  const MeshStats stats = mesh_stats(tool.surface()->surface);
  EXPECT_EQ(stats.boundary_loops, 1u);  // the middle hole, not skinned, stays open
  EXPECT_EQ(stats.genus, 1);            // the handle
  EXPECT_TRUE(stats.manifold);
}

// The surface goes into the scene as soon as it is built; its check follows, and a surface that
// crosses itself (two boxes drawn into each other) is then said to be unsound.
TEST(SketchTool, TheSurfaceIsShownAtOnceAndItsDefectsFollowItsCheck) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  tool.modes.sharp = true;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 100, 100})) draw(tool, scene, commands, stroke);
  for (const auto& stroke : test::box_edges({50, 20, 20}, {150, 80, 80})) draw(tool, scene, commands, stroke);
  for (int i = 0; i < 400 * test::slowdown() && (tool.poll(scene), tool.rebuilding()); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(tool.surface());
  EXPECT_NE(sketch_object(scene), kNoEntity) << "shown before its check ends";
  if (!tool.checked()) {
    EXPECT_NE(tool.status().find("checking"), std::string::npos) << tool.status();
  }
  settle(tool, scene);
  ASSERT_TRUE(tool.checked());
  ASSERT_FALSE(tool.defects().empty());
  EXPECT_EQ(tool.defects().front().what, "surface crosses itself");
  EXPECT_EQ(tool.status().find("checking"), std::string::npos) << tool.status();
  // The second box undone, nothing is left to be unsound.
  for (int k = 0; k < 12; ++k) commands.undo(scene);
  settle(tool, scene);
  ASSERT_TRUE(tool.surface());
  EXPECT_TRUE(tool.checked());
  EXPECT_TRUE(tool.defects().empty()) << describe_defects(tool.defects());
}

}  // namespace
}  // namespace airclay
