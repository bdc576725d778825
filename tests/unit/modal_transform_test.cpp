// Moving, turning and scaling with mouse and keys (app/modal_transform): typed amounts are exact, the
// mouse moves an object so that it stays under the cursor, a quarter turn of the mouse about the
// pivot turns a quarter, Ctrl snaps, and the axis keys cycle world, own, free.
#include <gtest/gtest.h>

#include "app/modal_transform.hpp"
#include "render/camera.hpp"

namespace airclay::app {
namespace {

// A camera in front of the origin looking along -z, 800 x 600 pixels.
ViewOnScreen front_view() {
  CameraState camera;
  camera.eye = {0, 0, 600};
  camera.target = {0, 0, 0};
  Bounds visible;
  visible.extend(Vec3(-100, -100, -100));
  visible.extend(Vec3(100, 100, 100));
  const CameraView view = make_camera_view(camera, 800.0 / 600.0, visible);
  return {view.view_projection(), 800, 600, camera.forward()};
}

ModalTransform::Objects one_object(const glm::dvec3& at) {
  Transform t;
  t.translation = at;
  return {{Entity(1), t}};
}

ModalTransform start(TransformKind kind, const glm::dvec3& at = glm::dvec3(10, 0, 0)) {
  const ViewOnScreen view = front_view();
  return ModalTransform(kind, one_object(at), at, view.project(at) + glm::dvec2(50, -30), view, 20.0);
}

void type(ModalTransform& m, const std::string& text) {
  for (char c : text) ASSERT_TRUE(m.type(c)) << c;
}

TEST(ModalTransform, TypedAmountsAreExact) {
  ModalTransform move = start(TransformKind::Move);
  move.constrain(0);
  type(move, "20");
  EXPECT_EQ(move.current()[0].second.translation, glm::dvec3(30, 0, 0));
  move.type('-');
  EXPECT_EQ(move.current()[0].second.translation, glm::dvec3(-10, 0, 0)) << "- turns the sign";
  move.erase();
  EXPECT_EQ(move.current()[0].second.translation, glm::dvec3(8, 0, 0)) << "-2 typed";

  ModalTransform turn = start(TransformKind::Rotate, glm::dvec3(0, 0, 0));
  turn.constrain(2);
  type(turn, "90");
  const glm::dquat q = turn.current()[0].second.rotation;
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-15);
  EXPECT_NE(turn.summary().find("90.0 degrees"), std::string::npos) << turn.summary();

  ModalTransform scale = start(TransformKind::Scale);
  type(scale, "2.5");
  EXPECT_EQ(scale.current()[0].second.scale, glm::dvec3(2.5));
  scale.constrain(1);
  EXPECT_EQ(scale.current()[0].second.scale, glm::dvec3(1, 2.5, 1)) << "Y: along one axis";
}

TEST(ModalTransform, TheMouseKeepsTheObjectUnderTheCursor) {
  const ViewOnScreen view = front_view();
  ModalTransform move = start(TransformKind::Move);
  const glm::dvec2 from = view.project(glm::dvec3(10, 0, 0)) + glm::dvec2(50, -30);
  move.set_mouse(from + glm::dvec2(120, 45));
  const glm::dvec3 now = move.current()[0].second.translation;
  EXPECT_NEAR(glm::length(view.project(now) - (view.project(glm::dvec3(10, 0, 0)) + glm::dvec2(120, 45))), 0, 1e-6);
  EXPECT_NEAR(now.z, 0, 1e-9) << "free moves stay in the plane facing the camera";
  // Along X only: the vertical part of the mouse's motion does nothing.
  move.constrain(0);
  const glm::dvec3 along = move.current()[0].second.translation;
  EXPECT_NEAR(along.y, 0, 1e-9);
  EXPECT_NEAR(view.project(along).x, view.project(glm::dvec3(10, 0, 0)).x + 120, 1e-6);
  // Ctrl: the grid's spacing.
  move.set_snap(true);
  const double x = move.current()[0].second.translation.x - 10;
  EXPECT_DOUBLE_EQ(x, std::round(x / 20) * 20);
}

TEST(ModalTransform, AQuarterTurnOfTheMouseTurnsAQuarter) {
  const ViewOnScreen view = front_view();
  ModalTransform turn(TransformKind::Rotate, one_object(glm::dvec3(0.0)), glm::dvec3(0.0), view.project(glm::dvec3(0.0)) + glm::dvec2(100, 0),
                      view, 20.0);
  // From right of the pivot to above it (screen y points down): anticlockwise as seen, +90 about +z.
  turn.set_mouse(view.project(glm::dvec3(0.0)) + glm::dvec2(70, -70));
  turn.set_mouse(view.project(glm::dvec3(0.0)) + glm::dvec2(0, -100));
  const glm::dquat q = turn.current()[0].second.rotation;
  EXPECT_NEAR(glm::degrees(2 * std::acos(q.w)), 90, 1e-9);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-12) << "about the axis towards the viewer";
  // On past a half turn: three quarters, unwrapped (not a quarter back the other way).
  turn.set_mouse(view.project(glm::dvec3(0.0)) + glm::dvec2(-100, 0));
  turn.set_mouse(view.project(glm::dvec3(0.0)) + glm::dvec2(0, 100));
  EXPECT_NEAR(glm::degrees(glm::angle(turn.current()[0].second.rotation)), 270, 1e-9);
  EXPECT_NE(turn.summary().find("270.0 degrees"), std::string::npos) << turn.summary();
  turn.set_snap(true);
  turn.set_mouse(view.project(glm::dvec3(0.0)) + glm::dvec2(0, 100) + glm::dvec2(9, 0));
  const double snapped = glm::degrees(2 * std::acos(std::abs(turn.current()[0].second.rotation.w)));
  EXPECT_NEAR(std::fmod(snapped + 1e-9, 15.0), 0, 1e-6) << snapped;
}

TEST(ModalTransform, AxisKeysCycleWorldOwnFree) {
  Transform turned;
  turned.rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));  // its own x is the world's y
  const ViewOnScreen view = front_view();
  ModalTransform move(TransformKind::Move, {{Entity(1), turned}}, glm::dvec3(0.0), glm::dvec2(400, 300), view, 20.0);
  type(move, "5");
  move.constrain(0);
  EXPECT_NEAR(glm::length(move.current()[0].second.translation - glm::dvec3(5, 0, 0)), 0, 1e-12);
  move.constrain(0);
  EXPECT_NEAR(glm::length(move.current()[0].second.translation - glm::dvec3(0, 5, 0)), 0, 1e-12) << "its own X";
  EXPECT_NE(move.summary().find("its own"), std::string::npos);
  move.constrain(0);
  EXPECT_EQ(move.summary().find("along"), std::string::npos) << "free again: " << move.summary();
}

}  // namespace
}  // namespace airclay::app
