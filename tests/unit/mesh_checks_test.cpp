// Mesh measures on shapes whose answers are known in closed form.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(MeshStats, QuadCubeOfSide2) {
  const MeshStats s = mesh_stats(read_mesh(test::cgal("cube_quad.off")));
  EXPECT_EQ(s.vertices, 8u);
  EXPECT_EQ(s.edges, 12u);
  EXPECT_EQ(s.faces, 6u);
  EXPECT_EQ(s.euler_characteristic, 2);
  EXPECT_EQ(s.genus, 0);
  EXPECT_TRUE(s.closed);
  EXPECT_DOUBLE_EQ(s.volume, 8.0);
  EXPECT_DOUBLE_EQ(s.area, 24.0);
  EXPECT_EQ(s.bbox.min, Vec3(-1, -1, -1));
  EXPECT_EQ(s.bbox.max, Vec3(1, 1, 1));
}

TEST(MeshStats, SampleTorusHasGenusOne) {
  const MeshStats s = mesh_stats(read_mesh(test::asset("torus.obj")));
  EXPECT_EQ(s.euler_characteristic, 0);
  EXPECT_EQ(s.genus, 1);
  EXPECT_TRUE(s.closed);
  // A torus of radii 45 and 14 has volume 2 pi^2 R r^2. The sample's 12-gon cross-section has area
  // 3 r^2 (95.5 % of the circle's) and its 32-gon ring loses 0.6 % more: expect 94.9 % within 0.5 %.
  const double exact = 2 * M_PI * M_PI * 45.0 * 14.0 * 14.0;
  EXPECT_NEAR(s.volume / exact, 0.949, 0.005);
}

TEST(MeshStats, OpenMeshReportsBoundaryAndIsNotClosed) {
  const MeshStats s = mesh_stats(read_mesh(test::cgal("elephant-with-holes.off")));
  EXPECT_FALSE(s.closed);
  EXPECT_GT(s.boundary_loops, 0u);
}

TEST(MeshStats, InvertedOrientationGivesNegativeVolume) {
  Mesh mesh = read_mesh(test::cgal("cube_quad.off"));
  Mesh flipped;
  for (auto v : mesh.vertices()) flipped.add_vertex(mesh.point(v));
  for (auto f : mesh.faces()) {
    std::vector<Mesh::VertexHandle> vs;
    for (auto v : mesh.fv_range(f)) vs.insert(vs.begin(), Mesh::VertexHandle(v.idx()));
    flipped.add_face(vs);
  }
  EXPECT_DOUBLE_EQ(mesh_stats(flipped).volume, -8.0);
}

// mpi.off's faces are non-planar n-gons, 22 of them concave so that a fan folds: its volume depends
// on which triangles are its surface (core/polygon's rule), and these must not change when the faces
// are listed from other corners or turned round, or a Boolean's difference (which turns faces round)
// breaks the volume identities (by 2.8e-7 of mpi's volume when they changed).
TEST(MeshStats, NonPlanarFacesListedOtherwiseOrTurnedRoundKeepTheVolume) {
  const Mesh mesh = read_mesh(test::cgal("mpi.off"));
  Mesh shifted, turned;
  for (auto v : mesh.vertices()) shifted.add_vertex(mesh.point(v)), turned.add_vertex(mesh.point(v));
  for (auto f : mesh.faces()) {
    std::vector<Mesh::VertexHandle> vs;
    for (auto v : mesh.fv_range(f)) vs.push_back(v);
    std::rotate(vs.begin(), vs.begin() + long(vs.size() / 2), vs.end());
    shifted.add_face(vs);
    std::reverse(vs.begin() + 1, vs.end());  // about the first corner, as the Boolean turns faces round
    turned.add_face(vs);
  }
  const double volume = mesh_stats(mesh).volume;
  EXPECT_NEAR(mesh_stats(shifted).volume / volume, 1.0, 1e-14);
  EXPECT_NEAR(mesh_stats(turned).volume / volume, -1.0, 1e-14);
  EXPECT_NEAR(mesh_stats(shifted).area / mesh_stats(mesh).area, 1.0, 1e-14);
}

TEST(MeshStats, BowTieVertexIsNotManifold) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v;
  for (auto p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)}) v.push_back(mesh.add_vertex(p));
  mesh.add_face(v[0], v[1], v[2]);
  mesh.add_face(v[0], v[3], v[4]);
  const MeshStats s = mesh_stats(mesh);
  EXPECT_FALSE(s.manifold);
  EXPECT_EQ(s.components, 2u);
}

TEST(MeshStats, EmptyMesh) {
  const MeshStats s = mesh_stats(Mesh{});
  EXPECT_EQ(s.faces, 0u);
  EXPECT_FALSE(s.closed);
  EXPECT_TRUE(s.bbox.empty);
}

}  // namespace
}  // namespace airclay
