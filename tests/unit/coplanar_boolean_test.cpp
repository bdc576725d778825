// Booleans where faces of the two meshes lie in one plane (thesis figure 4.12, the pure union): cubes
// sharing a face, a cube on a bigger cube's top, a flush pocket, a cube against itself and against a
// differently meshed copy of itself, on CGAL's sample cubes; and the refusal where a crossing meets
// the contact.
#include <gtest/gtest.h>
#include "modelling/rounding_snap.hpp"
#include <thread>
#include <atomic>

#include <array>
#include <iostream>
#include <set>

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

// Whether (x, y) is inside the footprint of l_block(1, ...) turned `quarter` quarter turns about (1, 1)
// and moved by `offset`.
bool in_l_footprint(double x, double y, int quarter, glm::dvec2 offset) {
  glm::dvec2 p(x - offset.x - 1, y - offset.y - 1);
  for (int k = 0; k < quarter; ++k) p = glm::dvec2(p.y, -p.x);  // undo the turns
  p += glm::dvec2(1.0);
  return (p.x > 0 && p.x < 2 && p.y > 0 && p.y < 1) || (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 2);
}

// The area the footprints of l_block(1, ...) and of its copy turned and moved overlap in, counted on
// a quarter-unit grid (the footprints' corners lie on a half-unit grid).
double l_overlap_area(int quarter, glm::dvec2 offset) {
  double area = 0;
  for (double x = -2.25; x < 4; x += 0.5)
    for (double y = -2.25; y < 4; y += 0.5)
      if (in_l_footprint(x, y, 0, {}) && in_l_footprint(x, y, quarter, offset)) area += 0.25;
  return area;
}

std::string l_placement(int quarter, glm::dvec2 offset, double z0) {
  return "quarter " + std::to_string(quarter) + " offset " + std::to_string(offset.x) + " " + std::to_string(offset.y) +
         " z " + std::to_string(z0);
}

// The four results' volumes for two unit-high L-blocks (volume 3 each) sharing `shared`.
std::array<std::pair<BooleanOp, double>, 4> l_volumes(double shared) {
  return {{{BooleanOp::Union, 6.0 - shared},
           {BooleanOp::Intersection, shared},
           {BooleanOp::AMinusB, 3.0 - shared},
           {BooleanOp::BMinusA, 3.0 - shared}}};
}

// No trace of the triangles contact mode cut concave faces into: the L-blocks' results are
// rectilinear (every face has four corners or more), and a vertex with only two neighbours is one of
// the inputs' (an L's inner corner where the other block fills the notch flush), never a new one.
void expect_no_diagonal_left(const Mesh& m, std::initializer_list<const Mesh*> inputs, const std::string& what) {
  for (auto f : m.faces()) EXPECT_GE(m.valence(f), 4u) << what << ": face " << f.idx();
  std::set<std::array<double, 3>> input;
  for (const Mesh* in : inputs)
    for (auto v : in->vertices()) input.insert({in->point(v)[0], in->point(v)[1], in->point(v)[2]});
  for (auto v : m.vertices())
    if (m.valence(v) < 3) {
      EXPECT_TRUE(input.count({m.point(v)[0], m.point(v)[1], m.point(v)[2]})) << what << ": a new vertex at " << m.point(v)
                                                                              << " with two neighbours";
    }
}

// The second L-block of the sweeps, turned about (1, 1) by quarter turns exactly (a rotation matrix
// leaves 1e-16s), moved by the offset and raised by z0.
Mesh l_block_turned_exactly(int quarter, glm::dvec2 offset, double z0) {
  Mesh b = l_block(1.0, z0, 1.0);
  for (auto v : b.vertices()) {
    Vec3 p = b.point(v);
    for (int k = 0; k < quarter; ++k) p = Vec3(2.0 - p[1], p[0], p[2]);
    b.set_point(v, p + Vec3(offset.x, offset.y, 0.0));
  }
  return b;
}

TEST(CoplanarBoolean, LBlocksInEveryPlacementOnAHalfUnitGrid) {
  // A second L-block turned by quarter turns, moved by half units, standing on the first, level with
  // it or half up: contacts coplanar somewhere (tops, bottoms, sides), concave faces on both (contact
  // mode cuts them into triangles and joins the pieces back). Each result is a closed manifold whose
  // volume is the footprints' overlap (counted on a quarter-unit grid) times the heights' overlap,
  // with the inputs' kind of faces; one that would not be a manifold (blocks touching along an edge)
  // is named, as CGAL does. The 2026-12-16 imprint of concave faces passed three hand-made cases and gave
  // wrong volumes here, and was taken back.
  int made = 0, not_manifold = 0;
  for (int quarter = 0; quarter < 4; ++quarter)
    for (double dx : {0.0, 0.5, 1.0})
      for (double dy : {0.0, 0.5, 1.0})
        for (double z0 : {0.0, 0.5, 1.0}) {
          const glm::dvec2 offset(dx, dy);
          const Mesh a = l_block(1.0, 0.0, 1.0);
          const Mesh b = l_block_turned_exactly(quarter, offset, z0);
          const double shared = l_overlap_area(quarter, offset) * std::max(0.0, 1.0 - z0);
          const std::string what = l_placement(quarter, offset, z0);
          const BooleanResults r = boolean_all(a, b);
          ++made;
          for (const auto& [op, volume] : l_volumes(shared)) {
            const std::string which = what + " " + to_string(op);
            const std::string& error = r.errors[int(op)];
            if (!error.empty()) {  // named, not made: only a result that cannot be a manifold
              ++not_manifold;
              EXPECT_NE(error.find("manifold"), std::string::npos) << which << ": " << error;
            } else if (volume > 0) {
              expect_solid(r.get(op), volume, which.c_str());
              expect_no_diagonal_left(r.get(op), {&a, &b}, which);
            } else {
              expect_empty(r.get(op), which.c_str());
            }
          }
        }
  std::cout << made << " placements, " << not_manifold << " results named as not manifolds\n";
  EXPECT_EQ(made, 108);
}

TEST(CoplanarBoolean, LBlocksTurnedByARotationMatrixAreAsTurnedExactly) {
  // The same sweep with the quarter turns made by a rotation matrix, as an application would: cos(pi/2)
  // is 6e-17, not 0, so the "coplanar" faces are a rounding off coplanar and the contacts meet a
  // rounding apart. Every result its twin turned exactly has is made too, a closed manifold with the
  // volume (to 1e-9) and no trace of the triangles concave faces are cut into; where the twin cannot
  // be a manifold (blocks touching along an edge), the turned blocks' edges miss by a rounding and a
  // result may be made: it is checked the same way. Before 2026-12-16 some came out open or with wrong
  // volumes and no error; on 2026-12-16, 15 of the 81 placements were refused and 225 results made;
  // since 2026-12-17 a Boolean the inputs as given leave undecided, or whose curve has points a
  // rounding apart, is tried again with coordinates a rounding apart made one
  // (modelling/rounding_snap.hpp).
  int results = 0, beyond_twin = 0;
  for (int quarter = 1; quarter < 4; ++quarter)
    for (double dx : {0.0, 0.5, 1.0})
      for (double dy : {0.0, 0.5, 1.0})
        for (double z0 : {0.0, 0.5, 1.0}) {
          const glm::dvec2 offset(dx, dy);
          const Mesh a = l_block(1.0, 0.0, 1.0), exact_b = l_block_turned_exactly(quarter, offset, z0);
          const Mesh b = transformed(l_block(1.0, z0, 1.0),
                                     glm::translate(glm::dmat4(1.0), glm::dvec3(offset + glm::dvec2(1.0), 0.0)) *
                                         glm::rotate(glm::dmat4(1.0), quarter * M_PI / 2, glm::dvec3(0, 0, 1)) *
                                         glm::translate(glm::dmat4(1.0), glm::dvec3(-1, -1, 0)));
          const double shared = l_overlap_area(quarter, offset) * std::max(0.0, 1.0 - z0);
          const std::string what = l_placement(quarter, offset, z0);
          const BooleanResults r = boolean_all(a, b), twin = boolean_all(a, exact_b);
          for (const auto& [op, volume] : l_volumes(shared)) {
            const std::string which = what + " " + to_string(op);
            if (twin.made(op)) {
              EXPECT_TRUE(r.made(op)) << which << ": " << r.errors[int(op)];
            }
            if (!r.made(op)) {
              EXPECT_EQ(r.errors[int(op)].find('\n'), std::string::npos) << which;
              continue;
            }
            ++results;
            beyond_twin += !twin.made(op);
            if (volume > 0) {
              expect_solid(r.get(op), volume, which.c_str());
              if (twin.made(op)) expect_no_diagonal_left(r.get(op), {&a, &b, &exact_b}, which);  // made as given or snapped
            } else {
              expect_empty(r.get(op), which.c_str());
            }
          }
        }
  std::cout << results << " results made of 324 (" << beyond_twin << " where the twin turned exactly cannot be a manifold)\n";
}

TEST(CoplanarBoolean, LBlocksStackedFlushGiveThePureUnion) {
  // Both contact faces concave (L-shaped hexagons), identical and facing each other.
  const Mesh a = l_block(1.0, 0.0, 1.0), b = l_block(1.0, 1.0, 0.5);
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 4.5, "union");
  EXPECT_EQ(faces_in_plane(r.union_of, 2, 1.0), 0u) << "no face in the shared plane";
  EXPECT_EQ(r.union_of.n_faces(), 14u) << "the six sides of each and the two far L faces, none added";
  EXPECT_EQ(r.union_of.n_vertices(), 18u);
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 3.0, "A \\ B");
  expect_solid(r.b_minus_a, 1.5, "B \\ A");
  // B \ A is B itself: its faces come out as they went in, the L face with its own corners in order.
  EXPECT_EQ(r.b_minus_a.n_faces(), 8u);
  EXPECT_EQ(mesh_stats(r.b_minus_a).face_degrees, mesh_stats(b).face_degrees);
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
  // Two concave faces overlapping in three rectangles (1.25 of their 3 each): their
  // triangles' diagonals cross each other inside the contact and leave nothing behind.
  const Mesh a = l_block(1.0, 0.0, 1.0), b = l_block(1.0, 1.0, 0.5, {0.5, 0.5});
  const BooleanResults r = boolean_all(a, b);
  expect_solid(r.union_of, 4.5, "union");
  EXPECT_NEAR(area_in_plane_z(r.union_of, 1.0), 2 * (3.0 - 1.25), 1e-12) << "what of each face the other does not cover";
  expect_no_diagonal_left(r.union_of, {&a, &b}, "union");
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
  expect_no_diagonal_left(r.union_of, {&l, &c}, "union");
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 3.0, "L \\ cube");
  expect_solid(r.b_minus_a, 1.0, "cube \\ L");
  // The L's top and the square overlap in three quarters of the square: in the union's plane z = 1
  // what is left is the L's top outside the square and the square's quarter over the notch.
  EXPECT_NEAR(area_in_plane_z(r.union_of, 1.0), 3.0 - 0.75 + 0.25, 1e-12);
}

// The unit cube with its bottom corner (1, 0, 0) lifted to (1, 0, h): the bottom quad is non-planar.
// Its surface (core/polygon) is the fan from its least corner, (0, 0, 0), so the diagonal runs to
// (1, 1, 0): the triangle (0, 0, 0) (1, 1, 0) (0, 1, 0), over y >= x, lies in the plane z = 0 and the
// other, under which z = h (x - y), is tilted. Its volume: 1 - h / 6.
Mesh cube_with_a_lifted_corner(double h) {
  Mesh m;
  const Vec3 at[8] = {{0, 0, 0}, {1, 0, h}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<Mesh::VertexHandle> v;
  for (const Vec3& p : at) v.push_back(m.add_vertex(p));
  const int faces[6][4] = {{3, 2, 1, 0}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  for (const auto& f : faces) m.add_face(std::vector<Mesh::VertexHandle>{v[f[0]], v[f[1]], v[f[2]], v[f[3]]});
  return m;
}

TEST(CoplanarBoolean, ABoxAgainstTheFlatTriangleOfANonPlanarFace) {
  // A box under the cube, its top in z = 0 against the bottom quad's flat virtual triangle: a
  // coplanar contact with a non-planar face (refused until 2026-12-17: "lie in one plane where one of
  // them is not planar"). Contact mode cuts that face into its surface triangles for the contact and
  // joins what the curve did not cut. The solids touch face to face: the pure union, nothing shared.
  const double h = 0.25;
  const Mesh a = cube_with_a_lifted_corner(h), b = test::unit_cube({-0.6, 0.5, -1.0});  // contact [0, 0.4] x [0.5, 1]
  ASSERT_NEAR(mesh_stats(a).volume, 1.0 - h / 6, 1e-15);
  const BooleanResults r = boolean_all(a, b);
  for (BooleanOp op : kBooleanOps) ASSERT_TRUE(r.made(op)) << to_string(op) << ": " << r.errors[int(op)];
  expect_solid(r.union_of, 2.0 - h / 6, "union");
  EXPECT_NEAR(area_in_plane_z(r.union_of, 0.0), 0.5 - 0.2 + 1.0 - 0.2, 1e-12) << "the contact is gone from both";
  expect_empty(r.intersection, "intersection");
  expect_solid(r.a_minus_b, 1.0 - h / 6, "A \\ B");
  expect_solid(r.b_minus_a, 1.0, "B \\ A");
  // A \ B is A, with the contact's outline imprinted in the flat triangle (as for planar faces);
  // the tilted triangle, which the curve does not reach, comes through as it was.
  EXPECT_NEAR(area_in_plane_z(r.a_minus_b, 0.0), 0.5, 1e-12);
  int tilted = 0;
  for (auto f : r.a_minus_b.faces()) {
    std::set<std::array<double, 3>> corners;
    for (auto v : r.a_minus_b.fv_range(f)) corners.insert({r.a_minus_b.point(v)[0], r.a_minus_b.point(v)[1], r.a_minus_b.point(v)[2]});
    tilted += corners == std::set<std::array<double, 3>>{{0, 0, 0}, {1, 0, h}, {1, 1, 0}};
  }
  EXPECT_EQ(tilted, 1);
}

TEST(CoplanarBoolean, ABoxCrossingANonPlanarFaceWhereItIsFlat) {
  // The box raised into the cube through the flat triangle: a crossing, not a contact, of the same
  // non-planar face; with the box's top 0.25 up, the shared part is 0.5 x 0.4 x 0.25 (above the
  // flat triangle, which holds x <= 0.5 < 0.6 <= y).
  const double h = 0.25;
  const Mesh a = cube_with_a_lifted_corner(h), b = test::unit_cube({-0.5, 0.6, -0.75});
  const BooleanResults r = boolean_all(a, b);
  for (BooleanOp op : kBooleanOps) ASSERT_TRUE(r.made(op)) << to_string(op) << ": " << r.errors[int(op)];
  const double shared = 0.5 * 0.4 * 0.25, va = 1.0 - h / 6;
  expect_solid(r.intersection, shared, "intersection");
  expect_solid(r.union_of, va + 1.0 - shared, "union");
  expect_solid(r.a_minus_b, va - shared, "A \\ B");
  expect_solid(r.b_minus_a, 1.0 - shared, "B \\ A");
}

TEST(CoplanarBoolean, ARetryCarriesTheProgressOnAndCanBeCancelled) {
  // L-blocks turned by a matrix, a quarter turn in place: the first try's curve has points a rounding
  // apart, so the Boolean is tried again on snapped inputs. Watched from another thread the fraction
  // never runs back, and it ends at 1; a cancel stops the retry too.
  const Mesh a = l_block(1.0, 0.0, 1.0);
  const Mesh b = transformed(l_block(1.0, 0.0, 1.0), glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 0.0)) *
                                                           glm::rotate(glm::dmat4(1.0), M_PI / 2, glm::dvec3(0, 0, 1)) *
                                                           glm::translate(glm::dmat4(1.0), glm::dvec3(-1, -1, 0)));
  ASSERT_TRUE(snap_rounding_apart(a, b)) << "the matrix is expected to leave residues to snap";
  BooleanProgress progress;
  std::atomic<bool> finished{false}, ran_back{false};
  std::thread watch([&] {
    double last = 0;
    while (!finished) {
      const double now = progress.fraction.load();
      if (now < last) ran_back = true;
      last = now;
    }
  });
  const BooleanResults r = boolean_all(a, b, &progress);
  finished = true;
  watch.join();
  EXPECT_FALSE(ran_back);
  EXPECT_EQ(progress.fraction.load(), 1.0);
  EXPECT_TRUE(r.made(BooleanOp::Union));
  BooleanProgress stop;
  stop.cancel = true;
  EXPECT_THROW(boolean_all(a, b, &stop), BooleanCancelled);
}

}  // namespace
}  // namespace airclay
