// Catmull-Clark through OpenSubdiv: counts on the quad cube, shrinking towards the limit surface,
// creases kept sharp, and a Boolean's polygon union subdivided.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/boolean.hpp"
#include "modelling/subdivision.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(Subdivision, QuadCubeCountsAndShrinksTowardsItsLimit) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));  // [-1, 1]^3, volume 8
  const MeshStats one = mesh_stats(subdivide_catmull_clark(cube, {1}));
  EXPECT_EQ(one.vertices, 26u);
  EXPECT_EQ(one.faces, 24u);
  EXPECT_EQ(one.face_degrees, (std::map<std::size_t, std::size_t>{{4, 24}}));
  EXPECT_TRUE(one.closed);
  const MeshStats two = mesh_stats(subdivide_catmull_clark(cube, {2}));
  EXPECT_EQ(two.faces, 96u);
  const MeshStats four = mesh_stats(subdivide_catmull_clark(cube, {4}));
  EXPECT_LT(one.volume, 8.0);
  EXPECT_LT(two.volume, one.volume);
  EXPECT_LT(four.volume, two.volume);
  EXPECT_LT(two.volume - four.volume, one.volume - two.volume) << "converging";
}

TEST(Subdivision, EdgesBentMoreThanTheCreaseAngleStaySharp) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  const MeshStats s = mesh_stats(subdivide_catmull_clark(cube, {3, 45.0}));
  EXPECT_EQ(s.faces, 6u * 64u);
  EXPECT_NEAR(s.volume, 8.0, 1e-12) << "every edge of the cube is a crease: the cube stays a cube";
  EXPECT_NEAR(s.bbox.max[0], 1.0, 1e-12);
}

TEST(Subdivision, ABooleanUnionOfQuadCubesSubdividesClosed) {
  const Mesh a = read_mesh(test::cgal("cube_quad.off"));
  Mesh b = a;
  for (auto v : b.vertices()) b.set_point(v, b.point(v) + Vec3(1, 1, 1));
  const Mesh smooth = subdivide_catmull_clark(boolean_all(a, b).union_of, {3});
  const MeshStats s = mesh_stats(smooth);
  EXPECT_TRUE(s.closed);
  EXPECT_TRUE(s.manifold);
  EXPECT_EQ(s.face_degrees.size(), 1u) << "all quads after one step, whatever the polygons before";
}

TEST(Subdivision, LevelsOutOfRangeAreRefused) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  EXPECT_THROW(subdivide_catmull_clark(cube, {0}), std::invalid_argument);
  EXPECT_THROW(subdivide_catmull_clark(cube, {kMaxSubdivisionLevels + 1}), std::invalid_argument);
}

}  // namespace
}  // namespace airclay

#include "modelling/curvature.hpp"

namespace airclay {
namespace {

TEST(Curvature, AngleDefectsObeyGaussBonnet) {
  double sphere = 0, torus = 0;
  for (double d : angle_defects(read_mesh(test::asset("ball.obj")))) sphere += d;
  for (double d : angle_defects(read_mesh(test::asset("torus.obj")))) torus += d;
  EXPECT_NEAR(sphere, 4 * M_PI, 1e-9) << "genus 0: 2 pi chi = 4 pi";
  EXPECT_NEAR(torus, 0.0, 1e-9) << "genus 1";
}

TEST(Curvature, TheBallIsCurvedLikeItsSphereTheTorusBothWays) {
  const std::vector<double> k = gaussian_curvature(read_mesh(test::asset("ball.obj")));  // radius 50 mm
  double mean = 0;
  for (double x : k) mean += x / double(k.size());
  EXPECT_NEAR(mean, 1.0 / 2500.0, 0.15 / 2500.0);
  const std::vector<double> t = gaussian_curvature(read_mesh(test::asset("torus.obj")));
  EXPECT_LT(*std::min_element(t.begin(), t.end()), 0.0) << "saddles on the inside";
  EXPECT_GT(*std::max_element(t.begin(), t.end()), 0.0);
}

}  // namespace
}  // namespace airclay
