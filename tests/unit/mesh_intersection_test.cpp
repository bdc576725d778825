// The Booleans' first phase: exact predicates, and where two polygon meshes cross, on cubes whose
// crossing is known, CGAL's sample meshes, non-planar and open inputs, and touching contacts.
#include <gtest/gtest.h>

#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/synthetic_mesh.hpp"
#include "core/mesh_io.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/mesh_intersection.hpp"
#include "unit/test_meshes.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

using test::transformed;
using test::unit_cube;

TEST(ExactPredicates, SignsFollowTheNormalAndZeroIsExact) {
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)), 1);
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)), -1);
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.3, 0.7, 0)), 0);
  // A point a hair's breadth (one unit in the last place) off a plane through far-away points: the
  // rounded determinant cannot tell; the exact predicate can.
  const double big = 1e8, hair = std::nextafter(1.0, 2.0) - 1.0;
  EXPECT_EQ(orient3d(Vec3(big, 0, 0), Vec3(0, big, 0), Vec3(0, 0, big), Vec3(big / 2, big / 2, 0)), 0);
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, hair)), 1);
  EXPECT_EQ(orient2d(Vec3(0.1, 0.1, 0), Vec3(0.2, 0.2, 0), Vec3(0.3, 0.3, 0), 0, 1), 0);
  EXPECT_TRUE(collinear(Vec3(1, 2, 3), Vec3(2, 4, 6), Vec3(3, 6, 9)));
}

TEST(MeshIntersection, OffsetUnitCubesCrossInOneLoopOfSixPoints) {
  const MeshIntersection x = intersect_meshes(unit_cube(), unit_cube({0.5, 0.5, 0.5}));
  ASSERT_EQ(x.points.size(), 6u);
  EXPECT_EQ(x.segments.size(), 6u);
  ASSERT_EQ(x.loops.size(), 1u);
  EXPECT_EQ(x.loops[0].size(), 6u);
  EXPECT_TRUE(x.chains.empty());
  std::set<std::array<double, 3>> got, expected = {{1, 1, 0.5}, {1, 0.5, 1}, {0.5, 1, 1},
                                                   {1, 0.5, 0.5}, {0.5, 1, 0.5}, {0.5, 0.5, 1}};
  for (const auto& p : x.points) got.insert({p.position[0], p.position[1], p.position[2]});
  EXPECT_EQ(got, expected);
  // Three points are A's edges through B's faces and three the other way round.
  int from_a = 0;
  for (const auto& p : x.points) from_a += p.edge_mesh == 0;
  EXPECT_EQ(from_a, 3);
}

TEST(MeshIntersection, DisjointMeshesDoNotCross) {
  const MeshIntersection x = intersect_meshes(unit_cube(), unit_cube({2, 0, 0}));
  EXPECT_TRUE(x.points.empty());
  EXPECT_TRUE(x.loops.empty());
}

TEST(MeshIntersection, CoplanarContactsAreReportedNotPerturbed) {
  // A perturbation would turn them into slivers; the Booleans imprint them instead (contact mode).
  EXPECT_THROW(intersect_meshes(unit_cube(), unit_cube()), CoplanarContact) << "a cube against itself";
  EXPECT_THROW(intersect_meshes(unit_cube(), unit_cube({1, 0, 0})), CoplanarContact) << "sharing a face";
  EXPECT_THROW(intersect_meshes(unit_cube(), unit_cube({1, 1, 0})), CoplanarContact) << "sharing an edge";
  EXPECT_THROW(intersect_meshes(unit_cube(), unit_cube({0.5, 0.5, 0})), CoplanarContact) << "coplanar bottoms";
}

TEST(MeshIntersection, ContactModeNamesEveryContactPointOnce) {
  // Without contacts it finds what the default mode finds: six points, six segments.
  const MeshIntersection x = intersect_meshes(unit_cube(), unit_cube({0.5, 0.5, 0.5}), IntersectionMode::Contacts);
  EXPECT_EQ(x.points.size(), 6u);
  EXPECT_EQ(x.segments.size(), 6u);
  // Sharing a face: the face's four corners are each one point, a vertex of both meshes, and the
  // curve runs along the face's four edges (no face is cut).
  const MeshIntersection touching = intersect_meshes(unit_cube(), unit_cube({1, 0, 0}), IntersectionMode::Contacts);
  ASSERT_EQ(touching.points.size(), 4u);
  for (const IntersectionPoint& p : touching.points) {
    EXPECT_GE(p.vertex[0], 0);
    EXPECT_GE(p.vertex[1], 0);
  }
  EXPECT_EQ(touching.segments.size(), 4u);
  for (const IntersectionSegment& s : touching.segments) EXPECT_TRUE(s.face_a < 0 && s.face_b < 0) << "along edges";
  ASSERT_EQ(touching.overlaps.size(), 1u);
  EXPECT_FALSE(touching.overlaps[0].same_orientation);
}

// Every point lies on its edge and in the plane of the face it crosses; every point joins two segments.
void expect_consistent(const MeshIntersection& x, const Mesh& a, const Mesh& b) {
  const Mesh* mesh[2] = {&a, &b};
  for (const auto& p : x.points) {
    const Mesh& other = *mesh[1 - p.edge_mesh];
    const auto f = Mesh::FaceHandle(p.face);
    const Vec3 n = other.calc_face_normal(f);
    const Vec3 on = other.point(*other.cfv_begin(f));
    EXPECT_LT(std::abs(OpenMesh::dot(n, p.position - on)), 1e-9);
  }
  std::vector<int> degree(x.points.size(), 0);
  for (const auto& s : x.segments) {
    ++degree[s.from];
    ++degree[s.to];
  }
  for (int d : degree) EXPECT_EQ(d, 2);
}

TEST(MeshIntersection, TwoCowsCrossInClosedLoops) {
  const Mesh cow = read_mesh(test::cgal("cow.off"));
  const Mesh moved = transformed(cow, glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, 0.031, 0.017)) *
                                          glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.2, 1, 0.1)));
  const MeshIntersection x = intersect_meshes(cow, moved);
  ASSERT_GT(x.points.size(), 100u);
  EXPECT_GE(x.loops.size(), 1u);
  EXPECT_TRUE(x.chains.empty()) << "closed meshes cross in closed loops";
  std::size_t in_loops = 0;
  for (const auto& l : x.loops) in_loops += l.size();
  EXPECT_EQ(in_loops, x.points.size());
  expect_consistent(x, cow, moved);
}

TEST(MeshIntersection, NonPlanarQuadsAreCrossedThroughTheirVirtualTriangles) {
  // A quad cube turned about a skew axis: its quads are no longer exactly planar in doubles.
  const Mesh turned = transformed(unit_cube(), glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 2, 3)));
  const Mesh other = unit_cube({0.45, 0.37, 0.29});
  const MeshIntersection x = intersect_meshes(turned, other);
  bool any_virtual = false;
  for (const auto& p : x.points) any_virtual |= p.edge_mesh == 0 && p.edge >= int(turned.n_edges());
  EXPECT_TRUE(any_virtual) << "the curve crosses a diagonal of a non-planar quad";
  ASSERT_GE(x.loops.size(), 1u);
  EXPECT_TRUE(x.chains.empty());
  std::vector<int> degree(x.points.size(), 0);
  for (const auto& s : x.segments) ++degree[s.from], ++degree[s.to];
  for (int d : degree) EXPECT_EQ(d, 2);
}

TEST(MeshIntersection, AnOpenSheetEndingInsideACubeCrossesItInAnOpenChain) {
  // A 1.2 x 1.2 sheet at y = 0.43 whose edge x = 0.2 is inside the cube: the curve runs over the
  // cube's faces z = 0, x = 1 and z = 1 and ends where the sheet's boundary edges leave it.
  const Mesh sheet = transformed(bench::quad_grid(7, 1.2), glm::translate(glm::dmat4(1.0), glm::dvec3(0.8, 0.43, 0.5)));
  const MeshIntersection x = intersect_meshes(sheet, unit_cube());
  EXPECT_TRUE(x.loops.empty());
  ASSERT_EQ(x.chains.size(), 1u);
  const auto& chain = x.chains[0];
  for (int end : {chain.front(), chain.back()}) {
    EXPECT_NEAR(x.points[end].position[0], 0.2, 1e-12);
    EXPECT_EQ(x.points[end].edge_mesh, 0) << "a boundary edge of the sheet";
  }
}

}  // namespace
}  // namespace airclay
