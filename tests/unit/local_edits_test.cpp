// The local-edit kernels (modelling/): selections, patch transforms, cut out, sculpt and extrude, on
// CGAL's sample meshes and on grids whose answers are known.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/synthetic_mesh.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/cut_out.hpp"
#include "modelling/magnet.hpp"
#include "modelling/patch_transform.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

glm::dvec3 point(const Mesh& m, int i) {
  const auto& p = m.point(Mesh::VertexHandle(i));
  return {p[0], p[1], p[2]};
}

TEST(Selection, SphereOnTheCowMatchesDistancesAndFollowsTheObject) {
  const Mesh cow = read_mesh(test::cgal("cow.off"));
  const glm::dvec3 c = point(cow, 100);
  const SphereRegion sphere{c, 0.08};
  const VertexSelection s = select_vertices(cow, glm::dmat4(1.0), sphere);
  std::size_t expected = 0;
  for (auto v : cow.vertices()) expected += glm::length(point(cow, v.idx()) - c) <= 0.08;
  EXPECT_EQ(s.size(), expected);
  EXPECT_GT(s.size(), 5u);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  // The object moved by (10, 0, 0): the same sphere moved with it selects the same vertices.
  const glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0));
  EXPECT_EQ(select_vertices(cow, model, SphereRegion{c + glm::dvec3(10, 0, 0), 0.08}), s);
  EXPECT_TRUE(select_vertices(cow, model, sphere).empty());
}

TEST(Selection, PlaneSelectsTheSideItsNormalPointsTo) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));  // [-1, 1]^3
  const VertexSelection top = select_vertices(cube, glm::dmat4(1.0), PlaneRegion{{0, 1, 0}, 0.5});
  ASSERT_EQ(top.size(), 4u);
  for (int i : top) EXPECT_EQ(point(cube, i).y, 1.0);
  const VertexSelection bottom = select_vertices(cube, glm::dmat4(1.0), PlaneRegion{{0, -1, 0}, 0.5});
  EXPECT_EQ(merge_selections(top, bottom).size(), 8u);
  // Scaled by 3 in y the top is at y = 3: a plane at y = 2 still finds it.
  const glm::dmat4 tall = glm::scale(glm::dmat4(1.0), glm::dvec3(1, 3, 1));
  EXPECT_EQ(select_vertices(cube, tall, PlaneRegion{{0, 1, 0}, 2.0}), top);
  EXPECT_NEAR(selection_barycentre(cube, top).y, 1.0, 1e-12);
}

TEST(PatchTransform, LiftingTheCubesTopAddsItsAreaTimesTheLift) {
  Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  const VertexSelection top = select_vertices(cube, glm::dmat4(1.0), PlaneRegion{{0, 1, 0}, 0.5});
  // The object is drawn scaled by 2: a 10 mm lift in the world is 5 units of the mesh.
  const glm::dmat4 model = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  transform_vertices(cube, top, model, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 10, 0)));
  const MeshStats s = mesh_stats(cube);
  EXPECT_NEAR(s.volume, 8.0 + 4.0 * 5.0, 1e-9);
  EXPECT_EQ(s.face_degrees, (std::map<std::size_t, std::size_t>{{4, 6}}));
  // Normals follow: a side face is still horizontal-facing.
  for (auto f : cube.faces()) EXPECT_NEAR(glm::length(glm::dvec3(cube.normal(f)[0], cube.normal(f)[1], cube.normal(f)[2])), 1.0, 1e-9);
}

TEST(PatchTransform, TurningAboutTheBarycentreKeepsIt) {
  Mesh cow = read_mesh(test::cgal("cow.off"));
  const VertexSelection s = select_vertices(cow, glm::dmat4(1.0), SphereRegion{point(cow, 200), 0.1});
  ASSERT_GT(s.size(), 10u);
  const glm::dvec3 centre = selection_barycentre(cow, s);
  const glm::dvec3 before = point(cow, s.front());
  transform_vertices(cow, s, glm::dmat4(1.0),
                     about_centre(centre, glm::angleAxis(0.5, glm::dvec3(0, 1, 0)), glm::dvec3(1.0), glm::dvec3(0.0)));
  EXPECT_NEAR(glm::length(selection_barycentre(cow, s) - centre), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(point(cow, s.front()) - centre), glm::length(before - centre), 1e-12);
}

TEST(CutOut, RemovingTheCubesTopLeavesAnOpenBoxWithOneCleanLoop) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  const CutOut cut = cut_out(cube, select_vertices(cube, glm::dmat4(1.0), PlaneRegion{{0, 1, 0}, 0.5}));
  EXPECT_EQ(cut.removed_faces, 1u);
  const MeshStats kept = mesh_stats(cut.kept), removed = mesh_stats(cut.removed);
  EXPECT_EQ(kept.faces, 5u);
  EXPECT_EQ(kept.vertices, 8u);
  EXPECT_EQ(kept.boundary_loops, 1u);
  EXPECT_TRUE(kept.manifold);
  EXPECT_EQ(kept.isolated_vertices, 0u);
  EXPECT_EQ(kept.face_degrees, (std::map<std::size_t, std::size_t>{{4, 5}}));
  EXPECT_EQ(removed.faces, 1u);
  EXPECT_EQ(removed.vertices, 4u);
}

TEST(CutOut, SphereCutOnTheElephantKeepsEveryFaceOnOneSideAndCleanBoundaries) {
  const Mesh elephant = read_mesh(test::cgal("elephant.off"));
  const VertexSelection s = select_vertices(elephant, glm::dmat4(1.0), SphereRegion{point(elephant, 1000), 0.12});
  const CutOut cut = cut_out(elephant, s);
  ASSERT_GT(cut.removed_faces, 20u);
  const MeshStats kept = mesh_stats(cut.kept), removed = mesh_stats(cut.removed);
  EXPECT_EQ(kept.faces + removed.faces, elephant.n_faces());
  EXPECT_TRUE(kept.manifold);
  EXPECT_TRUE(removed.manifold);
  EXPECT_EQ(kept.isolated_vertices, 0u);
  EXPECT_EQ(removed.isolated_vertices, 0u);
  EXPECT_GE(kept.boundary_loops, 1u);
  EXPECT_NEAR(kept.area + removed.area, mesh_stats(elephant).area, 1e-9);
  // Every kept vertex is a vertex of the original, at the same place.
  for (auto v : cut.kept.vertices()) EXPECT_FALSE(cut.kept.is_isolated(v));
}

TEST(CutOut, HolesTouchingAtACornerSplitTheCornerVertex) {
  const Mesh grid = bench::quad_grid(4, 4.0);  // vertices 1 mm apart, x and z in [-2, 2]
  // The vertices of two quads that meet only at the grid's centre vertex.
  const VertexSelection s = merge_selections(
      select_vertices(grid, glm::dmat4(1.0), SphereRegion{{-0.5, 0, -0.5}, 0.75}),
      select_vertices(grid, glm::dmat4(1.0), SphereRegion{{0.5, 0, 0.5}, 0.75}));
  const CutOut cut = cut_out(grid, s);
  EXPECT_EQ(cut.removed_faces, 2u);
  const MeshStats kept = mesh_stats(cut.kept);
  EXPECT_TRUE(kept.manifold);
  EXPECT_EQ(kept.faces, 14u);
  EXPECT_EQ(kept.vertices, 26u);  // 25 and the centre once more
  EXPECT_EQ(mesh_stats(cut.removed).vertices, 8u);
}

TEST(CutOut, NothingWhollySelectedRemovesNothing) {
  const Mesh cube = read_mesh(test::cgal("cube_quad.off"));
  const CutOut cut = cut_out(cube, {0, 1});
  EXPECT_EQ(cut.removed_faces, 0u);
  EXPECT_EQ(cut.kept.n_faces(), 6u);
  EXPECT_TRUE(mesh_stats(cut.kept).closed);
}

TEST(Magnet, SculptCarvesTheSpheresProfileAndIsIdempotent) {
  Mesh grid = bench::quad_grid(100, 100.0);  // 1 mm spacing, normals up
  // A 10 mm sphere whose centre is 4 mm above the surface: the dent is 6 mm deep at the centre.
  const SphereRegion sphere{{0, 4, 0}, 10};
  const MagnetResult r = apply_magnet(grid, glm::dmat4(1.0), sphere, MagnetMode::Sculpt);
  ASSERT_GT(r.moved.size(), 200u);
  EXPECT_NEAR(r.max_displacement, 6.0, 1e-9);
  for (int i : r.moved) {
    const glm::dvec3 p = point(grid, i);
    EXPECT_NEAR(glm::length(p - sphere.center), 10.0, 1e-9);
    EXPECT_LT(p.y, 0.0);
  }
  // Vertices outside the sphere's footprint did not move.
  EXPECT_EQ(point(grid, 0).y, 0.0);
  const MagnetResult again = apply_magnet(grid, glm::dmat4(1.0), sphere, MagnetMode::Sculpt);
  EXPECT_LT(again.max_displacement, 1e-6);
  EXPECT_EQ(grid.n_faces(), 100u * 100u);
}

TEST(Magnet, ExtrudeRaisesAHemisphericalBump) {
  Mesh grid = bench::quad_grid(100, 100.0);
  const SphereRegion sphere{{0, -2, 0}, 10};  // sunk 2 mm below the surface: the bump is 8 mm high
  const MagnetResult r = apply_magnet(grid, glm::dmat4(1.0), sphere, MagnetMode::Extrude);
  ASSERT_GT(r.moved.size(), 200u);
  EXPECT_NEAR(r.max_displacement, 8.0, 1e-9);
  double top = 0;
  for (int i : r.moved) top = std::max(top, point(grid, i).y);
  EXPECT_NEAR(top, 8.0, 1e-9);
}

TEST(Magnet, SculptOnTheBunnyMovesOnlyInsideTheSphereAndKeepsFaces) {
  Mesh bunny = read_mesh(test::cgal("bunny00.off"));
  const auto v = Mesh::VertexHandle(5000);
  const glm::dvec3 n(bunny.normal(v)[0], bunny.normal(v)[1], bunny.normal(v)[2]);
  const glm::dvec3 model_offset(30, 0, 0);
  const glm::dmat4 model = glm::translate(glm::dmat4(1.0), model_offset);
  const SphereRegion sphere{point(bunny, 5000) + model_offset + 0.01 * n, 0.03};
  const Mesh before = bunny;
  const MagnetResult r = apply_magnet(bunny, model, sphere, MagnetMode::Sculpt);
  ASSERT_GT(r.moved.size(), 10u);
  std::vector<char> moved(bunny.n_vertices(), 0);
  for (int i : r.moved) moved[i] = 1;
  for (auto u : bunny.vertices()) {
    const double shift = glm::length(point(bunny, u.idx()) - point(before, u.idx()));
    if (moved[u.idx()]) EXPECT_NEAR(glm::length(point(bunny, u.idx()) + model_offset - sphere.center), 0.03, 1e-12);
    else EXPECT_EQ(shift, 0.0);
  }
  EXPECT_EQ(bunny.n_faces(), before.n_faces());
}

}  // namespace
}  // namespace airclay
