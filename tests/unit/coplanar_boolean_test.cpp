// Booleans where faces of the two meshes lie in one plane (thesis figure 4.12, the pure union): cubes
// sharing a face, a cube on a bigger cube's top, a flush pocket, a cube against itself and against a
// differently meshed copy of itself, on CGAL's sample cubes; and the refusal where a crossing meets
// the contact.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"
#include "core/mesh_io.hpp"
#include "modelling/boolean.hpp"
#include "unit/test_meshes.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

using test::transformed;
using test::unit_cube;

// A CGAL sample cube ([-1, 1]^3) as [0, size]^3 moved by offset.
Mesh cube(const char* file, double size, glm::dvec3 offset) {
  return transformed(read_mesh(test::cgal(file)), glm::translate(glm::dmat4(1.0), offset + glm::dvec3(size / 2)) *
                                                      glm::scale(glm::dmat4(1.0), glm::dvec3(size / 2)));
}

void expect_solid(const Mesh& m, double volume, const char* what) {
  const MeshStats s = mesh_stats(m);
  EXPECT_TRUE(s.closed) << what;
  EXPECT_TRUE(s.manifold) << what;
  EXPECT_EQ(s.isolated_vertices, 0u) << what;
  EXPECT_NEAR(s.volume, volume, 1e-12) << what;
}

void expect_empty(const Mesh& m, const char* what) { EXPECT_EQ(m.n_faces(), 0u) << what; }

// Faces of m lying wholly in the plane coordinate[axis] = value.
std::size_t faces_in_plane(const Mesh& m, int axis, double value) {
  std::size_t n = 0;
  for (auto f : m.faces()) {
    bool all = true;
    for (auto v : m.fv_range(f)) all = all && m.point(v)[axis] == value;
    n += all;
  }
  return n;
}

TEST(CoplanarBoolean, CubesSharingAFaceGiveThePureUnion) {
  const Mesh a = unit_cube(), b = unit_cube({1, 0, 0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 2.0, "union");
  EXPECT_EQ(r.union_of.n_vertices(), 12u);
  EXPECT_EQ(r.union_of.n_faces(), 10u) << "five faces of each cube, none added";
  EXPECT_EQ(faces_in_plane(r.union_of, 0, 1.0), 0u) << "no face in the shared plane";
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 1.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
  EXPECT_EQ(r.a_minus_b.n_faces(), 6u);
}

TEST(CoplanarBoolean, ACubeOnABiggerCubesTopFace) {
  const Mesh a = cube("cube_quad.off", 2.0, {0, 0, 0}), b = unit_cube({0.5, 0.5, 2.0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 9.0, "union");
  EXPECT_EQ(r.union_of.n_vertices(), 16u) << "nothing added";
  // The big top face loses the small square: it cannot have a hole, so it becomes two polygons.
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 2.0), 2u);
  EXPECT_EQ(r.union_of.n_faces(), 12u);
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 8.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
}

TEST(CoplanarBoolean, ACubeOverlappingAnotherCubesTopFaceInACorner) {
  const Mesh a = unit_cube(), b = unit_cube({0.5, 0.5, 1.0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 2.0, "union");
  // Both tops become an L-shaped hexagon; the two crossings of their edges are the only new vertices.
  EXPECT_EQ(r.union_of.n_vertices(), 18u);
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 1.0), 2u);
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 1.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
}

TEST(CoplanarBoolean, AFlushPocket) {
  // B's top lies in A's top face: A \ B is a pocket open at the top.
  const Mesh a = cube("cube_quad.off", 2.0, {0, 0, 0}), b = unit_cube({0.5, 0.5, 1.0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 8.0, "union");
  expect_solid(r.intersection, 1.0, "intersection");
  expect_solid(r.a_minus_b, 7.0, "A \\ B");
  EXPECT_EQ(r.a_minus_b.n_vertices(), 16u);
  expect_empty(r.b_minus_a, "B \\ A");
}

TEST(CoplanarBoolean, ACubeAgainstItself) {
  const Mesh a = unit_cube();
  const BooleanResults r = boolean_all(a, a);
  expect_solid(r.union_of, 1.0, "union");
  EXPECT_EQ(r.union_of.n_faces(), 6u);
  expect_solid(r.intersection, 1.0, "intersection");
  expect_empty(r.a_minus_b, "A \\ B");
  expect_empty(r.b_minus_a, "B \\ A");
}

TEST(CoplanarBoolean, AMeshedCubeAgainstATriangulatedOne) {
  // The same cube, 1728 triangles against 12: every face overlaps many others partly.
  const Mesh a = cube("cube-meshed.off", 1.0, {0, 0, 0}), b = cube("cube.off", 1.0, {0, 0, 0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 1.0, "union");
  expect_solid(r.intersection, 1.0, "intersection");
  expect_empty(r.a_minus_b, "A \\ B");
  expect_empty(r.b_minus_a, "B \\ A");
}

TEST(CoplanarBoolean, AMeshedCubeOnAQuadCube) {
  // Triangles of B's bottom lie on A's top quad: they are one contact, and the union drops both.
  const Mesh a = unit_cube(), b = cube("cube-meshed.off", 1.0, {0, 0, 1});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 2.0, "union");
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 1.0), 0u);
  expect_empty(r.intersection, "intersection");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
}

TEST(CoplanarBoolean, CubesOnOneFloorOverlappingInACorner) {
  // Offset in x and y only: tops and bottoms overlap in a quarter, and the side faces cross exactly
  // through the corners of those overlaps.
  const Mesh a = unit_cube(), b = unit_cube({0.5, 0.5, 0.0});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 1.75, "union");
  expect_solid(r.intersection, 0.25, "intersection");
  expect_solid(r.a_minus_b, 0.75, "A \\ B");
  expect_solid(r.b_minus_a, 0.75, "B \\ A");
  // The union's top: two L-shaped hexagons and the shared quarter once; the intersection is a cube.
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 1.0), 3u);
  EXPECT_EQ(r.intersection.n_faces(), 6u);
  EXPECT_EQ(r.intersection.n_vertices(), 8u);
}

TEST(CoplanarBoolean, BoxesAlignedOnTwoPlanes) {
  // Aligned on the floor and on the back wall, crossing in the middle: coplanar overlaps on two
  // planes meeting at an edge, and crossings along a coplanar edge.
  const Mesh a = transformed(unit_cube(), glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.0, 1.0)));
  const Mesh b = transformed(unit_cube({0.5, 0.0, 0.0}), glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 2.0)));
  const BooleanResults r = boolean_all(a, b);
  // A = [0,2]x[0,1]x[0,1], B = [0.5,1.5]x[0,1]x[0,2]
  expect_solid(r.union_of, 3.0, "union");
  expect_solid(r.intersection, 1.0, "intersection");
  expect_solid(r.a_minus_b, 1.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
}

TEST(CoplanarBoolean, CubesTouchingAtAVertexKeepAVertexEach) {
  // As CGAL does: the union is two solids meeting at a point, each with its own vertex there.
  const Mesh a = unit_cube(), b = unit_cube({1, 1, 1});
  const Mesh u = boolean(a, b, BooleanOp::Union);
  expect_solid(u, 2.0, "union");
  EXPECT_EQ(u.n_vertices(), 16u);
  expect_empty(boolean(a, b, BooleanOp::Intersection), "intersection");
}

TEST(CoplanarBoolean, CubesSharingOnlyAnEdgeAreReportedAsNoManifold) {
  // Their union would have four faces at one edge: reported, as CGAL does, not made.
  const Mesh a = unit_cube(), b = unit_cube({1, 1, 0});
  try {
    boolean(a, b, BooleanOp::Union);
    FAIL() << "expected a DegenerateContact";
  } catch (const DegenerateContact& e) {
    EXPECT_NE(std::string(e.what()).find("manifold"), std::string::npos) << e.what();
  }
  expect_empty(boolean(a, b, BooleanOp::Intersection), "intersection");
  expect_solid(boolean(a, b, BooleanOp::AMinusB), 1.0, "A \\ B");
}

// An L-shaped prism: the footprint (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) scaled by `size`, from z0 to
// z0 + height; two concave hexagons and six quads, outward.
Mesh l_block(double size, double z0, double height, glm::dvec2 offset = glm::dvec2(0.0)) {
  const glm::dvec2 foot[6] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  Mesh m;
  std::vector<Mesh::VertexHandle> bottom, top;
  for (const glm::dvec2& f : foot) bottom.push_back(m.add_vertex(Vec3(offset.x + size * f.x, offset.y + size * f.y, z0)));
  for (const glm::dvec2& f : foot) top.push_back(m.add_vertex(Vec3(offset.x + size * f.x, offset.y + size * f.y, z0 + height)));
  m.add_face(std::vector<Mesh::VertexHandle>(bottom.rbegin(), bottom.rend()));
  m.add_face(top);
  for (int k = 0; k < 6; ++k) m.add_face({bottom[k], bottom[(k + 1) % 6], top[(k + 1) % 6], top[k]});
  m.update_normals();
  return m;
}

TEST(CoplanarBoolean, LBlocksStackedFlushGiveThePureUnion) {
  // Both contact faces concave (L-shaped hexagons): the imprint cuts them into convex pieces for the
  // overlap only; the pieces' shared diagonals are inside the contact and never become curve.
  const Mesh a = l_block(1.0, 0.0, 1.0), b = l_block(1.0, 1.0, 0.5);
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 4.5, "union");
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 1.0), 0u) << "no face in the shared plane";
  EXPECT_EQ(r.union_of.n_faces(), 14u) << "the six sides of each and the two far L faces, none added";
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 3.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.5, "B \\ A");
}

// The area of m's faces lying wholly in the plane z = value.
double area_in_plane_z(const Mesh& m, double value) {
  double area = 0;
  for (auto f : m.faces()) {
    std::vector<Vec3> corners;
    bool in_plane = true;
    for (auto v : m.fv_range(f)) in_plane = in_plane && m.point(v)[2] == value, corners.push_back(m.point(v));
    if (in_plane) area += OpenMesh::norm(newell_normal(corners)) / 2;
  }
  return area;
}

TEST(CoplanarBoolean, LBlocksOverlappingOffsetInAPlane) {
  // Two concave faces overlapping in three rectangles (1.25 of their 3 each): their convex pieces'
  // diagonals cross each other inside the contact and are never curve.
  const Mesh a = l_block(1.0, 0.0, 1.0), b = l_block(1.0, 1.0, 0.5, {0.5, 0.5});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 4.5, "union");
  EXPECT_NEAR(area_in_plane_z(r.union_of, 1.0), 2 * (3.0 - 1.25), 1e-12) << "what of each face the other does not cover";
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 3.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.5, "B \\ A");
}

TEST(CoplanarBoolean, ConcaveAndConvexFacesOverlappingInAPlane) {
  // A unit cube standing on an L-block's top, across the inner corner, half on it and half over
  // the notch: the cube's bottom square is cut by the L's outline, the L's top by the square.
  const Mesh l = l_block(1.0, 0.0, 1.0), c = unit_cube({0.5, 0.5, 1.0});
  const BooleanResults r = boolean_all(l, c);
  expect_solid(r.union_of, 4.0, "union");
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 3.0, "L \\ cube");
  expect_solid(r.b_minus_a, 1.0, "cube \\ L");
  // The L's top and the square overlap in three quarters of the square: in the union's plane z = 1
  // what is left is the L's top outside the square and the square's quarter over the notch.
  EXPECT_NEAR(area_in_plane_z(r.union_of, 1.0), 3.0 - 0.75 + 0.25, 1e-12);
}

}  // namespace
}  // namespace airclay
