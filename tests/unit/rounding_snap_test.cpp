// Coordinates a rounding apart made one (modelling/rounding_snap.hpp).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/mesh_checks.hpp"
#include "modelling/rounding_snap.hpp"
#include "unit/test_meshes.hpp"

namespace airclay {
namespace {

// A cube turned a quarter turn by a rotation matrix: cos(pi/2) = 6e-17 leaves 1e-16s everywhere.
Mesh turned_cube(glm::dvec3 at) {
  return test::transformed(test::unit_cube(), glm::translate(glm::dmat4(1.0), at + glm::dvec3(0.5, 0.5, 0.0)) *
                                                  glm::rotate(glm::dmat4(1.0), M_PI / 2, glm::dvec3(0, 0, 1)) *
                                                  glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, -0.5, 0.0)));
}

bool has_residue(const Mesh& m) {
  for (auto v : m.vertices())
    for (int k = 0; k < 3; ++k) {
      const double c = m.point(v)[k];
      if (c != 0 && c != 0.5 && c != 1 && c != 1.5 && c != 2) return true;
    }
  return false;
}

TEST(RoundingSnap, AQuarterTurnByAMatrixComesBackToTheGrid) {
  const Mesh a = test::unit_cube(), b = turned_cube({1, 0, 0});
  ASSERT_TRUE(has_residue(b)) << "the matrix is expected to leave residues";
  const std::optional<RoundingSnap> snap = snap_rounding_apart(a, b);
  ASSERT_TRUE(snap);
  EXPECT_FALSE(has_residue(snap->b));
  EXPECT_GT(snap->moved, 0u);
  for (auto v : b.vertices())
    EXPECT_LE((snap->b.point(v) - b.point(v)).max_abs(), snap->tolerance) << "moved by more than the tolerance";
  for (auto v : a.vertices()) EXPECT_EQ(snap->a.point(v), a.point(v)) << "A had nothing to move";
  EXPECT_NEAR(mesh_stats(snap->b).volume, 1.0, 1e-15);
}

TEST(RoundingSnap, ValuesWrittenInFullAndVerticesFarAwayStayAsGiven) {
  // A cube at 0.123456789012345 (no short decimal within a rounding of it) is left alone; so is a
  // second cube far from the other mesh, whatever its residues.
  const Mesh a = test::unit_cube({0.123456789012345, 0.0, 0.0});
  EXPECT_FALSE(snap_rounding_apart(a, test::unit_cube({5.0, 0.0, 0.0})));
  EXPECT_FALSE(snap_rounding_apart(a, turned_cube({5.0, 0.0, 0.0}))) << "B is far from A: nothing near it moves";
}

// The unit cube with its x faces at `low` and `high`.
Mesh box_in_x(double low, double high) {
  Mesh m = test::unit_cube();
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    p[0] = p[0] < 0.5 ? low : high;
    m.set_point(v, p);
  }
  return m;
}

TEST(RoundingSnap, RunsOfValuesARoundingApartBecomeOne) {
  // Two values 2 ulps apart with no short decimal near: one of them, the same in both meshes.
  const double x = 0.123456789012345, y = std::nextafter(std::nextafter(x, 1.0), 1.0);
  const Mesh a = box_in_x(-1.0, x), b = box_in_x(y, 1.0);
  const std::optional<RoundingSnap> snap = snap_rounding_apart(a, b);
  ASSERT_TRUE(snap);
  double a_max = -1e9, b_min = 1e9;
  for (auto v : snap->a.vertices()) a_max = std::max(a_max, snap->a.point(v)[0]);
  for (auto v : snap->b.vertices()) b_min = std::min(b_min, snap->b.point(v)[0]);
  EXPECT_EQ(a_max, b_min) << "A's right face and B's left face are one plane";
  EXPECT_TRUE(a_max == x || a_max == y);
  EXPECT_EQ(snap->moved, 4u) << "the four corners of one face";
}

TEST(RoundingSnap, AMeshWhoseEdgeWouldCollapseIsLeftAsGiven) {
  // A sliver triangle whose two corners are a rounding apart: snapping would join them.
  Mesh sliver;
  const auto p = sliver.add_vertex(Vec3(0, 0, 0)), q = sliver.add_vertex(Vec3(1e-17, 0, 0)), r = sliver.add_vertex(Vec3(0, 1, 0));
  sliver.add_face(p, q, r);
  EXPECT_FALSE(snap_rounding_apart(sliver, test::unit_cube()));
}

TEST(RoundingSnap, PointsARoundingApartAreFound) {
  const double tolerance = 1e-15;
  EXPECT_TRUE(points_a_rounding_apart({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1.2e-16, 1.2e-16, 0)}, tolerance));
  EXPECT_FALSE(points_a_rounding_apart({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1e-16, 0.5, 0)}, tolerance));
  EXPECT_FALSE(points_a_rounding_apart({}, tolerance));
  // A coplanar contact's points all share one coordinate (x = 0 here): found by cells, not by a scan
  // along x (which would compare every pair: 5e9 comparisons for these).
  std::vector<Vec3> plane;
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j) plane.emplace_back(0.0, i * 0.01, j * 0.01);
  EXPECT_FALSE(points_a_rounding_apart(plane, tolerance));
  plane.emplace_back(0.0, 1.0 + 4e-16, 1.0);
  EXPECT_TRUE(points_a_rounding_apart(plane, tolerance));
}

}  // namespace
}  // namespace airclay
