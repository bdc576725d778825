// The hand tools on the recorded sessions in assets/sessions against assets/local_scene.json (a 50 mm
// quad ball on the origin, the 60 mm cube at x = -120, a camera looking along -z): navigation, plane
// and sphere selection, cut out and split, patch transforms, sculpt and extrude; then the faults a live
// source can produce (NaN hands, absurd values, time going backwards).
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh_checks.hpp"
#include "input/hand_recording.hpp"
#include "interaction/hand_tools.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"
#include "unit/replay_helpers.hpp"

namespace airclay {
namespace {

using test::named;
using test::Replayed;

void replay(Replayed& r, const std::string& session) { test::replay(r, session, "local_scene.json"); }

const Mesh& mesh(const Scene& scene, const std::string& name) {
  return scene.registry.get<MeshComponent>(named(scene, name))->asset->mesh;
}

double max_y(const Mesh& m) {
  double y = -1e300;
  for (auto v : m.vertices()) y = std::max(y, m.point(v)[1]);
  return y;
}

TEST(Navigate, APointingFingerFliesTheCameraAndTurnsIt) {
  Replayed r;
  replay(r, "navigate_fly.jsonl");
  EXPECT_EQ(r.tools.tool(), Tool::Navigate);
  ASSERT_TRUE(r.scene.camera);
  // 60 mm of fingertip is 120 mm of camera; the finger turned 20 degrees left, so did the view.
  EXPECT_NEAR(glm::length(r.scene.camera->eye - glm::dvec3(120, 150, 600)), 0, 1e-6);
  const glm::dvec3 forward0 = glm::normalize(glm::dvec3(0, -100, -600));
  const glm::dvec3 expected = glm::angleAxis(glm::radians(20.0), glm::dvec3(0, 1, 0)) * forward0;
  EXPECT_NEAR(glm::length(r.scene.camera->forward() - expected), 0, 1e-6);
  EXPECT_NEAR(glm::length(r.scene.camera->target - r.scene.camera->eye), std::sqrt(100.0 * 100 + 600.0 * 600), 1e-6);
  EXPECT_EQ(r.scene.camera->fov_deg, 50.0);
  EXPECT_EQ(r.commands.size(), 1u) << "one flight, one undoable step";
  r.commands.undo(r.scene);
  EXPECT_EQ(r.scene.camera->eye, glm::dvec3(0, 150, 600));
}

TEST(Navigate, AnOpenHandRisingZoomsOutKeepingTheViewAngle) {
  Replayed r;
  replay(r, "navigate_zoom.jsonl");
  const double d0 = std::sqrt(100.0 * 100 + 600.0 * 600);
  EXPECT_NEAR(glm::length(r.scene.camera->eye - r.scene.camera->target), d0 * std::exp(100.0 / kZoomHeight), 1e-6);
  EXPECT_EQ(r.scene.camera->target, glm::dvec3(0, 50, 0));
  EXPECT_NEAR(glm::length(r.scene.camera->forward() - glm::normalize(glm::dvec3(0, -100, -600))), 0, 1e-9);
  EXPECT_EQ(r.scene.camera->fov_deg, 50.0);
}

TEST(SelectPlane, ThePalmUpInsideTheCubeSelectsItsTopAndKCutsTheTopFaceOut) {
  Replayed r;
  replay(r, "select_plane_cut.jsonl");
  const MeshStats cube = mesh_stats(mesh(r.scene, "cube"));
  EXPECT_EQ(cube.faces, 5u);
  EXPECT_EQ(cube.vertices, 8u);
  EXPECT_EQ(cube.boundary_loops, 1u);
  EXPECT_TRUE(cube.manifold);
  EXPECT_EQ(cube.isolated_vertices, 0u);
  EXPECT_EQ(mesh(r.scene, "ball").n_faces(), 1536u) << "the ball was not touched";
  ASSERT_EQ(r.commands.size(), 2u);  // select, cut
  EXPECT_EQ(r.commands.undo_name(), "cut out");
  r.commands.undo(r.scene);
  EXPECT_EQ(mesh(r.scene, "cube").n_faces(), 6u);
  ASSERT_NE(selected_vertices(r.scene.registry, named(r.scene, "cube")), nullptr) << "undo brings the selection back";
  EXPECT_EQ(selected_vertices(r.scene.registry, named(r.scene, "cube"))->size(), 4u);
}

TEST(SelectSphere, ACircleGrowsTheSphereAndDSplitsThePaintedPatchOff) {
  Replayed r;
  replay(r, "select_sphere_split.jsonl");
  // One clockwise circle of about 30 mm: 20 mm * (1 + 30/100).
  EXPECT_NEAR(r.tools.sphere_radius(), 26.0, 1.0);
  const Entity part = named(r.scene, "ball part");
  ASSERT_NE(part, kNoEntity);
  const MeshStats ball = mesh_stats(mesh(r.scene, "ball")), piece = mesh_stats(mesh(r.scene, "ball part"));
  EXPECT_EQ(ball.faces + piece.faces, 1536u);
  EXPECT_GT(piece.faces, 30u);
  EXPECT_EQ(ball.boundary_loops, 1u);
  EXPECT_EQ(piece.boundary_loops, 1u);
  EXPECT_TRUE(ball.manifold && piece.manifold);
  // Every vertex of the piece was inside the sphere somewhere along the 10 mm stroke over the top.
  const Mesh& m = mesh(r.scene, "ball part");
  for (auto v : m.vertices()) {
    const glm::dvec3 p(m.point(v)[0], m.point(v)[1], m.point(v)[2]);
    const double along = std::clamp(p.x, 0.0, 10.0);
    EXPECT_LE(glm::length(p - glm::dvec3(along, 100, 0)), r.tools.sphere_radius() + 1e-9);
  }
  EXPECT_EQ(r.scene.registry.get<Transform>(part)->translation, r.scene.registry.get<Transform>(named(r.scene, "ball"))->translation);
  EXPECT_EQ(r.commands.size(), 2u);  // the painted selection, the split
  r.commands.undo(r.scene);
  EXPECT_EQ(named(r.scene, "ball part"), kNoEntity);
  EXPECT_EQ(mesh(r.scene, "ball").n_faces(), 1536u);
}

TEST(PatchTransform, AFistLiftsTheSelectedUpperHalfBy30mm) {
  const Scene original = load_scene(test::asset("local_scene.json"));
  Replayed r;
  replay(r, "patch_move.jsonl");
  const Mesh& before = mesh(original, "ball");
  const Mesh& after = mesh(r.scene, "ball");
  ASSERT_EQ(before.n_vertices(), after.n_vertices());
  std::size_t lifted = 0;
  for (auto v : before.vertices()) {
    const double dy = after.point(v)[1] - before.point(v)[1];
    if (before.point(v)[1] >= 50.0) {
      EXPECT_NEAR(dy, 30.0, 1e-9);
      ++lifted;
    } else {
      EXPECT_EQ(dy, 0.0);
    }
    EXPECT_EQ(after.point(v)[0], before.point(v)[0]);
  }
  EXPECT_GT(lifted, 700u);
  EXPECT_NEAR(max_y(after), 130.0, 1e-9);
  EXPECT_EQ(r.commands.size(), 2u);  // select, move
  EXPECT_EQ(r.commands.undo_name(), "move vertices");
  r.commands.undo(r.scene);
  EXPECT_NEAR(max_y(mesh(r.scene, "ball")), 100.0, 1e-9);
}

TEST(Sculpt, TheFingertipSphereCarvesADentWithItsProfile) {
  Replayed r;
  replay(r, "sculpt.jsonl");
  const Mesh& ball = mesh(r.scene, "ball");
  // The sphere (20 mm) went down to 10 mm above the top: the pole is now at 110 - 20 = 90.
  const glm::dvec3 deepest(0, 110, 0);
  double pole = 1e300;
  std::size_t on_sphere = 0;
  for (auto v : ball.vertices()) {
    const glm::dvec3 p(ball.point(v)[0], ball.point(v)[1], ball.point(v)[2]);
    EXPECT_GE(glm::length(p - deepest), 20.0 - 1e-9) << "nothing is left inside the sphere";
    if (std::abs(p.x) < 1e-9 && std::abs(p.z) < 1e-9 && p.y > 50) pole = p.y;
    on_sphere += std::abs(glm::length(p - deepest) - 20.0) < 1e-9;
  }
  EXPECT_NEAR(pole, 90.0, 1e-9);
  EXPECT_GT(on_sphere, 20u);
  EXPECT_EQ(ball.n_faces(), 1536u);
  EXPECT_EQ(r.commands.size(), 1u);
  EXPECT_EQ(r.commands.undo_name(), "sculpt");
}

TEST(Extrude, TheSphereRisingFromInsideDrawsTheSurfaceOut) {
  Replayed r;
  replay(r, "extrude.jsonl");
  const Mesh& ball = mesh(r.scene, "ball");
  // Sunk 5 mm below the top, then raised 30 mm: the pole rides on the sphere's far side, 125 + 20.
  EXPECT_NEAR(max_y(ball), 145.0, 1e-9);
  EXPECT_TRUE(mesh_stats(ball).closed);
  EXPECT_EQ(r.commands.size(), 1u);
  EXPECT_EQ(r.commands.undo_name(), "extrude");
}

// A hand for the fault tests, pointing into the cube of the default scene.
HandFrame frame_at(double t, glm::dvec3 palm, bool fist, std::vector<std::string> keys = {}) {
  HandFrame f;
  f.t = t;
  f.keys = std::move(keys);
  f.hands.push_back(test::pointing_hand(7, palm - glm::dvec3(15, 15, 75), fist));
  return f;
}

TEST(HandFaults, NanAndAbsurdValuesMidGrabLetGoWhereTheObjectIsAndSayWhy) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  update_bounds_system(scene, 0);
  CommandStack commands;
  HandTools tools;
  const glm::dvec3 palm(-105, 245, 85);  // index tip at (-120, 230, 10): inside the cube
  double t = 0;
  tools.update(frame_at(t, palm, false, {"space"}), scene, commands);
  ASSERT_EQ(tools.held().size(), 1u);
  for (int i = 1; i <= 10; ++i) tools.update(frame_at(t += 1 / 60.0, palm, true), scene, commands);
  for (int i = 1; i <= 10; ++i) tools.update(frame_at(t += 1 / 60.0, palm + glm::dvec3(2.0 * i, 0, 0), true), scene, commands);
  const glm::dvec3 held_at = scene.registry.get<Transform>(named(scene, "cube"))->translation;
  EXPECT_GT(held_at.x, -120 + 15);
  HandFrame bad = frame_at(t += 1 / 60.0, palm, true);
  bad.hands[0].palm_position.y = std::nan("");
  tools.update(bad, scene, commands);
  EXPECT_TRUE(tools.held().empty()) << "a NaN hand counts as lost";
  EXPECT_EQ(scene.registry.get<Transform>(named(scene, "cube"))->translation, held_at) << "no teleport";
  HandFrame absurd = frame_at(t += 1 / 60.0, palm, true);
  absurd.hands[0].fingers[1].tip.x = 1e12;
  tools.update(absurd, scene, commands);
  EXPECT_EQ(scene.registry.get<Transform>(named(scene, "cube"))->translation, held_at);
  const std::vector<std::string> notices = tools.take_notices();
  ASSERT_EQ(notices.size(), 1u) << "said once";
  EXPECT_NE(notices[0].find("NaN or out-of-range"), std::string::npos) << notices[0];
  EXPECT_EQ(commands.size(), 1u);
}

TEST(HandFaults, AFrameFromThePastIsSkippedAndReportedOnce) {
  Scene scene = load_scene(test::asset("default_scene.json"));
  update_bounds_system(scene, 0);
  CommandStack commands;
  HandTools tools;
  const glm::dvec3 palm(-105, 245, 85);
  tools.update(frame_at(1.0, palm, false, {"space"}), scene, commands);
  ASSERT_EQ(tools.held().size(), 1u);
  tools.update(frame_at(0.5, palm, false, {"space"}), scene, commands);  // would release if it counted
  tools.update(frame_at(0.4, palm, false), scene, commands);
  EXPECT_EQ(tools.held().size(), 1u);
  const auto notices = tools.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("time went backwards"), std::string::npos);
  tools.update(frame_at(1.1, palm, false), scene, commands);
  EXPECT_EQ(tools.held().size(), 1u);
}

TEST(HandFaults, CuttingWithNothingSelectedSaysSoAndChangesNothing) {
  Scene scene = load_scene(test::asset("local_scene.json"));
  update_bounds_system(scene, 0);
  CommandStack commands;
  HandTools tools;
  tools.update(frame_at(0, {0, 300, 80}, false, {"k"}), scene, commands);
  EXPECT_EQ(commands.size(), 0u);
  const auto notices = tools.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("no vertices are selected"), std::string::npos);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// The first design: thumb, index and middle tips close together inside the cube grasp it, the object
// follows their barycentre and turns with their plane, opening the fingers lets go.
HandFrame three_fingers(double t, glm::dvec3 centre, double spread, double turn, std::vector<std::string> keys = {}) {
  HandFrame f;
  f.t = t;
  f.keys = std::move(keys);
  Hand h;
  h.id = 4;
  h.palm_position = centre + glm::dvec3(0, 40, 60);
  const glm::dquat q = glm::angleAxis(turn, glm::dvec3(0, 1, 0));
  const glm::dvec3 offsets[3] = {{-1, 0, 0}, {1, 0, 0}, {0, 0, -1}};  // thumb, index, middle
  for (int k = 0; k < 5; ++k) {
    Finger finger;
    finger.type = FingerType(k);
    finger.tip = k < 3 ? centre + q * (spread * offsets[k]) : h.palm_position;
    h.fingers.push_back(finger);
  }
  f.hands.push_back(h);
  return f;
}

TEST(Grasp, ThreeFingersGraspMoveTurnAndReleaseTheCube) {
  Scene scene = load_scene(test::asset("local_scene.json"));
  update_bounds_system(scene, 0);
  CommandStack commands;
  HandTools tools;
  const Entity cube = named(scene, "cube");
  const glm::dvec3 inside(-120, 230, 10);  // device: the cube's centre is at scene (-120, 30, 10)
  tools.update(three_fingers(0, inside, 50, 0, {"f8"}), scene, commands);
  EXPECT_EQ(tools.grasped(), 0u) << "fingers 50 mm apart (D = 241 mm) do not grasp";
  tools.update(three_fingers(0.1, inside, 12, 0), scene, commands);
  ASSERT_EQ(tools.grasped(), 1u);
  for (int i = 1; i <= 10; ++i)
    tools.update(three_fingers(0.1 + i / 60.0, inside + glm::dvec3(3.0 * i, 0, 0), 12, 0.05 * i), scene, commands);
  const Transform* t = scene.registry.get<Transform>(cube);
  EXPECT_NEAR(glm::angle(t->rotation), 0.5, 1e-9) << "turned with the tips' plane";
  // It followed the tips' barycentre, which sits 4 mm in front of `inside` and turned with the tips.
  const glm::dvec3 b0(0, 0, -4), b1 = glm::angleAxis(0.5, glm::dvec3(0, 1, 0)) * b0;
  EXPECT_NEAR(glm::length(world_center(scene.registry, cube) - (glm::dvec3(-90, 30, 10) + b1 - b0)), 0, 1e-9);
  tools.update(three_fingers(0.4, inside + glm::dvec3(30, 0, 0), 50, 0.5), scene, commands);
  EXPECT_EQ(tools.grasped(), 0u) << "opened: released";
  EXPECT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands.undo_name(), "grasp");
}

}  // namespace
}  // namespace airclay
