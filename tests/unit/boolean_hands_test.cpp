// Booleans with the hands (tool F9) through the simulated hand, as a user without a sensor drives
// them: point at an object and tap to select it, a circle computes, the next circle shows the next
// result, a tap applies it as one undoable step.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "input/simulated_hand.hpp"
#include "interaction/hand_tools.hpp"
#include "scene/scene_commands.hpp"
#include "unit/replay_helpers.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

struct Session : test::SimulatedSession {
  void aim_at_x(double x) {
    hand.tip = {x, 250, 0};  // scene (x, 50, 0), pointing along -z
    play(0.3);
  }
  void tap() {
    hand.tap_started = t;
    play(1.0);
  }
  void circle() {
    hand.circle_started = t;
    play(1.6);
  }
  // 300 mm to the right in a quarter of a second, then back slowly.
  void swipe() {
    const glm::dvec3 from = hand.tip;
    for (int i = 0; i <= 15; ++i) {
      hand.tip = from + glm::dvec3(20.0 * i, 0, 0);
      play(1.0 / 60);
    }
    play(0.5);
    hand.tip = from;
    play(0.3);
  }
};

// Two 60 mm cubes 200 mm in front of the hand, overlapping by 20 mm in x.
void two_cubes(Scene& scene) {
  auto asset = std::make_shared<MeshAsset>();
  asset->mesh = read_mesh(test::asset("cube.obj"));  // [-30, 30] x [0, 60] x [-30, 30]
  for (int k = 0; k < 2; ++k) {
    ObjectSpec spec{k == 0 ? "left" : "right", asset, Transform{}, {0.8f, 0.5f, 0.3f}, false};
    spec.transform.translation = glm::dvec3(40.0 * k, 20, -200);
    assign_object(scene.registry, scene.registry.create(), spec);
  }
}

TEST(BooleanHands, PointTapCircleAndTapAgainApplyTheIntersection) {
  Session s;
  two_cubes(s.scene);
  const auto objects = s.scene.objects();
  s.hand.keys = {"f9"};
  s.aim_at_x(-20);  // only the left cube
  ASSERT_EQ(s.tools.tool(), Tool::Boolean);
  ASSERT_EQ(s.tools.shapes().size(), 1u) << "the aim marker";
  EXPECT_NEAR(s.tools.shapes()[0].center.z, -200 + 30, 1e-6) << "on the left cube's front face";
  s.tap();
  EXPECT_EQ(selected_entities(s.scene), std::set<Entity>{objects[0]});
  s.circle();  // one selected: a notice, nothing computed
  EXPECT_EQ(s.tools.boolean().state(), BooleanTool::State::Idle);
  s.aim_at_x(60);  // only the right cube
  s.tap();
  EXPECT_EQ(selected_entities(s.scene), (std::set<Entity>{objects[0], objects[1]}));
  s.circle();
  for (int i = 0; i < 500 * test::slowdown() && s.tools.boolean().poll() == BooleanTool::State::Computing; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(s.tools.boolean().state(), BooleanTool::State::Ready) << s.tools.boolean().error();
  EXPECT_EQ(s.tools.boolean().shown(), BooleanOp::Union);
  s.circle();
  EXPECT_EQ(s.tools.boolean().shown(), BooleanOp::Intersection) << "a circle shows the next result";
  const std::size_t before = s.commands.size();
  s.tap();
  ASSERT_EQ(s.scene.objects().size(), 1u) << "applied";
  const Entity result = s.scene.objects()[0];
  EXPECT_NEAR(mesh_stats(s.scene.registry.get<MeshComponent>(result)->asset->mesh).volume, 20.0 * 60 * 60, 1e-6);
  EXPECT_EQ(s.commands.size(), before + 1) << "one undoable step";
  s.commands.undo(s.scene);
  EXPECT_EQ(s.scene.objects().size(), 2u);
  bool noticed = false;
  for (const std::string& n : s.tools.take_notices()) noticed = noticed || n.find("select two objects") != std::string::npos;
  EXPECT_TRUE(noticed) << "the circle with one object selected said what is missing";
}

TEST(BooleanHands, ATapOnASelectedObjectLetsItGoAndASwipeCancels) {
  Session s;
  two_cubes(s.scene);
  s.hand.keys = {"f9"};
  s.aim_at_x(-20);
  s.tap();
  EXPECT_EQ(selected_entities(s.scene).size(), 1u);
  s.tap();
  EXPECT_TRUE(selected_entities(s.scene).empty()) << "tapped again: let go";
  s.tap();
  s.aim_at_x(60);
  s.tap();
  s.circle();
  for (int i = 0; i < 500 * test::slowdown() && s.tools.boolean().poll() == BooleanTool::State::Computing; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(s.tools.boolean().state(), BooleanTool::State::Ready);
  s.swipe();
  EXPECT_EQ(s.tools.boolean().state(), BooleanTool::State::Idle) << "cancelled";
  EXPECT_EQ(s.scene.objects().size(), 2u);
}

}  // namespace
}  // namespace airclay
