// The grab system on the recorded sessions in assets/sessions: capture by the space key with the
// fingertip in the bounding box, a fist moves the object with the palm, release commits one undoable
// move, a lost hand leaves the object where it was.
#include <gtest/gtest.h>

#include <cmath>

#include "input/hand_recording.hpp"
#include "interaction/hand_tools.hpp"
#include "scene/scene_file.hpp"
#include "unit/replay_helpers.hpp"

namespace airclay {
namespace {

using test::named;
using test::Replayed;

void replay(Replayed& r, const std::string& session) { test::replay(r, session, "default_scene.json"); }

TEST(Grab, CaptureMoveReleaseMovesTheCubeByThePalmsPath) {
  Replayed r;
  replay(r, "grab_move_release.jsonl");
  const Entity cube = named(r.scene, "cube");
  EXPECT_NEAR(glm::length(r.scene.registry.get<Transform>(cube)->translation - glm::dvec3(-120 + 50, 20, 10)), 0, 1e-6);
  for (const char* other : {"prism", "vase", "torus"})
    EXPECT_EQ(r.scene.registry.get<Transform>(named(r.scene, other))->translation,
              load_scene(test::asset("default_scene.json")).registry.get<Transform>(named(r.scene, other))->translation);
  ASSERT_EQ(r.tools.events().size(), 2u);
  EXPECT_EQ(r.tools.events()[0].kind, GrabEvent::Kind::Capture);
  EXPECT_EQ(r.tools.events()[1].kind, GrabEvent::Kind::Release);
  EXPECT_EQ(r.commands.size(), 1u) << "one undoable step for the whole move";
  r.commands.undo(r.scene);
  EXPECT_EQ(r.scene.registry.get<Transform>(cube)->translation, glm::dvec3(-120, 0, 10));
  r.commands.redo(r.scene);
  EXPECT_NEAR(r.scene.registry.get<Transform>(cube)->translation.x, -70, 1e-6);
}

TEST(Grab, AHandLostMidGrabLeavesTheObjectWhereItWas) {
  Replayed r;
  replay(r, "grab_hand_lost.jsonl");
  const Entity cube = named(r.scene, "cube");
  // The last frame with the hand is t = 77/60 s; the palm had moved 50 mm * (77/60 - 0.8) by then.
  const double moved = (77.0 / 60.0 - 0.8);
  EXPECT_NEAR(glm::length(r.scene.registry.get<Transform>(cube)->translation -
                          glm::dvec3(-120 + 50 * moved, 20 * moved, 10)),
              0, 1e-3);
  ASSERT_EQ(r.tools.events().size(), 2u);
  EXPECT_EQ(r.tools.events()[1].kind, GrabEvent::Kind::Lost);
  EXPECT_EQ(r.commands.size(), 1u);
  EXPECT_TRUE(r.tools.held().empty());
}

TEST(Grab, SpaceOutsideEveryBoxCapturesNothing) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  CommandStack commands;
  HandTools grabs;
  HandFrame f;
  Hand h;
  h.id = 1;
  Finger index;
  index.type = FingerType::Index;
  index.tip = {0, 600, 0};  // high above everything
  h.fingers.push_back(index);
  f.hands.push_back(h);
  f.keys = {"space"};
  grabs.update(f, scene, commands);
  EXPECT_TRUE(grabs.events().empty());
  EXPECT_TRUE(grabs.held().empty());
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

double yaw_of(const glm::dquat& q) { return 2 * std::atan2(q.y, q.w); }  // for rotations about +y only

TEST(GrabRotate, FourFingersTurnedLeftRotateTheCubeAboutTheVertical) {
  Replayed r;
  replay(r, "rotate_yaw.jsonl");
  const Entity cube = named(r.scene, "cube");
  const Transform& t = *r.scene.registry.get<Transform>(cube);
  const double start = yaw_of(load_scene(test::asset("default_scene.json")).registry.get<Transform>(cube)->rotation);
  // 30 degrees of yaw, 10 beyond... held about 1 s (less the pose's 3-frame hysteresis at each end).
  const double expected = kRotationGain * (30 * M_PI / 180 - kRotationDeadZone) * 1.0;
  EXPECT_NEAR(yaw_of(t.rotation) - start, expected, 0.05);
  EXPECT_NEAR(std::abs(t.rotation.x) + std::abs(t.rotation.z), 0, 1e-9) << "about the vertical only";
  EXPECT_EQ(t.scale, glm::dvec3(1.0));
  EXPECT_EQ(r.commands.size(), 1u);
}

TEST(GrabScale, AClockwiseCircleEnlargesUniformlyAboutTheCentre) {
  Replayed r;
  replay(r, "scale_circle.jsonl");
  const Entity cube = named(r.scene, "cube");
  const Transform& t = *r.scene.registry.get<Transform>(cube);
  EXPECT_NEAR(t.scale.x, 1 + 30 / kScaleRadius, 0.02) << "a 30 mm circle";
  EXPECT_EQ(t.scale.x, t.scale.y);
  EXPECT_EQ(t.scale.x, t.scale.z);
  // The centre (30 mm above the base) stays put: the base moves down.
  EXPECT_NEAR(t.translation.y, 30 - 30 * t.scale.y, 1e-9);
}

TEST(GrabScale, ATwoFingerCircleScalesAlongTheFingers) {
  Replayed r;
  replay(r, "scale_axial.jsonl");
  const Transform& t = *r.scene.registry.get<Transform>(named(r.scene, "cube"));
  EXPECT_NEAR(t.scale.x, 1 + 30 / kScaleRadius, 0.02) << "the cube's local x is nearest the fingers' +x";
  EXPECT_EQ(t.scale.y, 1.0);
  EXPECT_EQ(t.scale.z, 1.0);
}

TEST(PalmTilt, NeutralHandHasNoTilt) {
  Hand h;
  const PalmTilt neutral = palm_tilt(h);
  EXPECT_NEAR(neutral.pitch, 0, 1e-12);
  EXPECT_NEAR(neutral.yaw, 0, 1e-12);
  EXPECT_NEAR(neutral.roll, 0, 1e-12);
  h.direction = {-std::sin(0.4), 0, -std::cos(0.4)};
  EXPECT_NEAR(palm_tilt(h).yaw, 0.4, 1e-12);
  h.direction = {0, std::sin(0.3), -std::cos(0.3)};
  EXPECT_NEAR(palm_tilt(h).pitch, 0.3, 1e-12);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(GrabAlign, TheOpenHandsPlaneBecomesTheObjectsHorizontal) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  const Entity cube = named(scene, "cube");
  CommandStack commands;
  HandTools grabs;
  auto frame = [](double t, bool open, glm::dvec3 normal, std::vector<std::string> keys) {
    HandFrame f;
    f.t = t;
    f.keys = std::move(keys);
    Hand h;
    h.id = 1;
    h.palm_position = {-105, 245, 85};
    h.palm_normal = normal;
    for (int k = 0; k < 5; ++k) {
      Finger finger;
      finger.type = FingerType(k);
      finger.tip = k == 1 ? glm::dvec3(-120, 230, 10) : h.palm_position + glm::dvec3(10 * k - 20, -5, -60);
      finger.extended = open || k == 1;
      h.fingers.push_back(finger);
    }
    f.hands.push_back(h);
    return f;
  };
  grabs.update(frame(0.0, false, {0, -1, 0}, {"space"}), scene, commands);
  ASSERT_EQ(grabs.held().size(), 1u);
  const double tilt = 0.35;
  const glm::dvec3 normal(std::sin(tilt), -std::cos(tilt), 0);  // the palm tilted about z
  const glm::dquat before = scene.registry.get<Transform>(cube)->rotation;
  for (int i = 1; i <= 5; ++i) grabs.update(frame(i / 60.0, true, normal, {}), scene, commands);
  grabs.update(frame(6 / 60.0, true, normal, {"a"}), scene, commands);
  const glm::dquat after = scene.registry.get<Transform>(cube)->rotation;
  const glm::dquat turn = after * glm::inverse(before);
  EXPECT_NEAR(glm::length(turn * (-normal) - glm::dvec3(0, 1, 0)), 0, 1e-9) << "the hand's up is now the world's up";
  grabs.update(frame(7 / 60.0, true, normal, {"space"}), scene, commands);
  EXPECT_EQ(commands.size(), 1u);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(GrabAlign, TheRecordedAlignSessionLevelsTheCubeToTheHandsPlane) {
  const Scene original = load_scene(test::asset("default_scene.json"));
  test::Replayed r;
  test::replay(r, "align.jsonl", "default_scene.json");
  const Entity cube = test::named(r.scene, "cube");
  const glm::dquat before = original.registry.get<Transform>(test::named(original, "cube"))->rotation;
  const glm::dquat turn = r.scene.registry.get<Transform>(cube)->rotation * glm::inverse(before);
  const double a = glm::radians(20.0);
  const glm::dvec3 hand_up = -glm::dvec3(std::sin(a), -std::cos(a), 0);  // the back of the hand
  EXPECT_NEAR(glm::length(turn * hand_up - glm::dvec3(0, 1, 0)), 0, 1e-6) << "the hand's plane became horizontal";
  EXPECT_NEAR(glm::angle(turn), a, 1e-6);
  ASSERT_EQ(r.tools.events().size(), 2u);
  EXPECT_EQ(r.commands.size(), 1u);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// Each hand binds its own object: the left hand holds the cube, the right the prism, and each fist
// moves only its own.
TEST(Grab, TwoHandsHoldAndMoveTwoObjectsAtOnce) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  update_bounds_system(scene, 0);
  CommandStack commands;
  HandTools tools;
  const glm::dvec3 in_cube(-120, 230, 10), in_prism(-20, 225, 50);
  const glm::dvec3 left_move(0, 0, 30), right_move(40, 0, 0);
  for (int i = 0; i <= 60; ++i) {
    HandFrame f;
    f.t = i / 60.0;
    const bool fist = i >= 10;
    const double u = std::clamp((i - 20) / 30.0, 0.0, 1.0);
    f.hands = {test::pointing_hand(1, in_cube + u * left_move, fist), test::pointing_hand(2, in_prism + u * right_move, fist)};
    if (i == 5 || i == 55) f.keys = {"space"};  // both capture, both release
    tools.update(f, scene, commands);
    if (i == 30) {
      EXPECT_EQ(tools.held().size(), 2u);
    }
  }
  const Scene original = load_scene(test::asset("default_scene.json"));
  auto moved = [&](const char* name) {
    return scene.registry.get<Transform>(test::named(scene, name))->translation -
           original.registry.get<Transform>(test::named(original, name))->translation;
  };
  EXPECT_NEAR(glm::length(moved("cube") - left_move), 0, 1e-9);
  EXPECT_NEAR(glm::length(moved("prism") - right_move), 0, 1e-9);
  EXPECT_EQ(glm::length(moved("torus")), 0.0);
  EXPECT_EQ(commands.size(), 2u) << "one undoable move per hand";
}

}  // namespace
}  // namespace airclay
