// Booleans on polygon meshes: the structure the issue states for two offset unit cubes, the volume
// identities on CGAL's sample meshes and on non-planar faces, and the winding number.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/boolean.hpp"
#include "modelling/exact_predicates.hpp"
#include "modelling/self_intersection.hpp"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "unit/faces_within_inputs.hpp"
#include "unit/test_meshes.hpp"
#include "unit/test_paths.hpp"
#include "unit/volume_identities.hpp"

namespace airclay {
namespace {

using test::transformed;
using test::unit_cube;

void expect_closed_manifold(const Mesh& m, const char* what) {
  const MeshStats s = mesh_stats(m);
  EXPECT_TRUE(s.closed) << what;
  EXPECT_TRUE(s.manifold) << what;
  EXPECT_EQ(s.isolated_vertices, 0u) << what;
}

TEST(WindingNumber, OneInsideZeroOutsideAHalfOnTheSurfaceNearby) {
  const Mesh cube = unit_cube();
  EXPECT_NEAR(winding_number(cube, Vec3(0.5, 0.5, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(winding_number(cube, Vec3(1.5, 0.5, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(winding_number(cube, Vec3(0.5, 0.5, 1.0 - 1e-9)), 1.0, 1e-6);
}

TEST(Boolean, OffsetUnitCubesGiveTheFacesTheIssueStates) {
  const Mesh a = unit_cube(), b = unit_cube({0.5, 0.5, 0.5});
  const BooleanResults r = boolean_all(a, b);
  const MeshStats u = mesh_stats(r.union_of);
  EXPECT_EQ(u.vertices, 20u);
  EXPECT_EQ(u.faces, 12u);
  EXPECT_EQ(u.face_degrees, (std::map<std::size_t, std::size_t>{{4, 6}, {6, 6}})) << "three quads and three L-shaped hexagons from each";
  EXPECT_NEAR(u.volume, 1.875, 1e-12);
  const MeshStats i = mesh_stats(r.intersection);
  EXPECT_EQ(i.vertices, 8u);
  EXPECT_EQ(i.face_degrees, (std::map<std::size_t, std::size_t>{{4, 6}}));
  EXPECT_NEAR(i.volume, 0.125, 1e-12);
  EXPECT_NEAR(mesh_stats(r.a_minus_b).volume, 0.875, 1e-12);
  EXPECT_NEAR(mesh_stats(r.b_minus_a).volume, 0.875, 1e-12);
  for (const Mesh* m : {&r.union_of, &r.intersection, &r.a_minus_b, &r.b_minus_a}) expect_closed_manifold(*m, "result");
  // A's faces the curve does not touch (x = 0, y = 0, z = 0) come out unchanged.
  std::size_t untouched = 0;
  for (auto f : r.union_of.faces()) {
    bool all_zero_plane = false;
    for (int axis = 0; axis < 3; ++axis) {
      bool on = true;
      for (auto v : r.union_of.fv_range(f)) on = on && r.union_of.point(v)[axis] == 0.0;
      all_zero_plane = all_zero_plane || on;
    }
    untouched += all_zero_plane && r.union_of.valence(f) == 4;
  }
  EXPECT_EQ(untouched, 3u);
}

void expect_volume_identities(const Mesh& a, const Mesh& b) {
  const BooleanResults r = boolean_all(a, b);
  for (const std::string& e : r.errors) EXPECT_TRUE(e.empty()) << e;
  EXPECT_GT(mesh_stats(r.intersection).volume, 0.0);
  test::expect_volume_identities(r, a, b);
  for (const Mesh* m : {&r.union_of, &r.intersection, &r.a_minus_b, &r.b_minus_a}) {
    expect_closed_manifold(*m, "result");
    EXPECT_EQ(test::faces_outside_every_input_face(*m, a, b, test::in_face_tolerance(a, b)), 0) << "result faces in no one input face";
  }
}

// A closed mesh turned inside out bounds no solid: refused before any work, naming which input; the
// same tetrahedron with its faces reversed gives its four results.
TEST(Boolean, AnInputTurnedInsideOutIsRefused) {
  const Mesh inverted = read_mesh(test::cgal("tetrahedron.off"));
  ASSERT_LT(mesh_stats(inverted).volume, 0);
  const Mesh cube = test::unit_cube({0.2, 0.2, 0.2});
  for (int side = 0; side < 2; ++side) {
    try {
      side == 0 ? boolean_all(inverted, cube) : boolean_all(cube, inverted);
      ADD_FAILURE() << "an inside-out input was taken";
    } catch (const InsideOutInput& e) {
      EXPECT_EQ(e.mesh, side);
      EXPECT_NE(std::string(e.what()).find("inside out"), std::string::npos);
    }
    EXPECT_THROW(boolean(side == 0 ? inverted : cube, side == 0 ? cube : inverted, BooleanOp::Union), InsideOutInput);
  }
  Mesh outward;
  for (auto v : inverted.vertices()) outward.add_vertex(inverted.point(v));
  for (auto f : inverted.faces()) {
    std::vector<Mesh::VertexHandle> corners(inverted.cfv_begin(f), inverted.cfv_end(f));
    std::reverse(corners.begin(), corners.end());
    outward.add_face(corners);
  }
  const BooleanResults r = boolean_all(outward, cube);
  for (BooleanOp op : kBooleanOps) EXPECT_TRUE(r.made(op)) << to_string(op) << ": " << r.errors[int(op)];
  EXPECT_NEAR(mesh_stats(r.union_of).volume + mesh_stats(r.intersection).volume, 1.0 / 6 + 1.0, 1e-9);
}

TEST(Boolean, TwoCowsKeepTheVolumeIdentities) {
  const Mesh cow = read_mesh(test::cgal("cow.off"));
  expect_volume_identities(cow, transformed(cow, glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, 0.031, 0.017)) *
                                                     glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.2, 1, 0.1))));
}

TEST(Boolean, NonPlanarQuadsKeepTheVolumeIdentities) {
  const Mesh turned = transformed(unit_cube(), glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 2, 3)));
  expect_volume_identities(turned, unit_cube({0.45, 0.37, 0.29}));
  // Its quads are planar but for a rounding: the faces the curve cuts are not split at a diagonal
  // (only visibly non-planar ones are). No edge of the union runs inside a diagonal of a turned quad.
  const Mesh u = boolean(turned, unit_cube({0.45, 0.37, 0.29}), BooleanOp::Union);
  auto inside_segment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double t = OpenMesh::dot(p - a, d) / OpenMesh::dot(d, d);
    return t > 1e-9 && t < 1 - 1e-9 && (a + d * t - p).norm() < 1e-9;
  };
  for (auto f : turned.faces()) {
    std::vector<Vec3> c;
    for (auto v : turned.fv_range(f)) c.push_back(turned.point(v));
    for (int k = 0; k < 2; ++k)
      for (auto e : u.edges()) {
        const auto h = u.halfedge_handle(e, 0);
        const Vec3 p = u.point(u.from_vertex_handle(h)), q = u.point(u.to_vertex_handle(h));
        const bool along = (inside_segment(p, c[k], c[k + 2]) || (p - c[k]).norm() < 1e-12) &&
                           (inside_segment(q, c[k], c[k + 2]) || (q - c[k + 2]).norm() < 1e-12);
        EXPECT_FALSE(along) << "an edge along face " << f.idx() << "'s diagonal";
      }
  }
}

// Touching contacts the symbolic perturbation resolves (vertices on faces, edges through edges), on
// the Boolean test data in ../shared/data/boolean: two triangulated spheres (Cherchi et al.) and
// mcut's bunny against its armadillo.
TEST(Boolean, SpheresThatTouchAtEdgesKeepTheVolumeIdentities) {
  const Mesh a = read_mesh(test::shared("boolean/cherchi/sphere1.obj")), b = read_mesh(test::shared("boolean/cherchi/sphere2.obj"));
  expect_volume_identities(a, b);
  // The contact points the perturbation produced are single vertices: no two vertices share a place.
  const BooleanResults r = boolean_all(a, b);
  for (const Mesh* m : {&r.union_of, &r.intersection, &r.a_minus_b, &r.b_minus_a}) {
    std::set<std::array<double, 3>> at;
    for (auto v : m->vertices()) at.insert({m->point(v)[0], m->point(v)[1], m->point(v)[2]});
    EXPECT_EQ(at.size(), m->n_vertices());
  }
}

// Inputs that cross themselves: found (the CLI refuses them), and clean meshes pass.
TEST(SelfIntersection, TwoCubesInOneMeshCrossEachOtherCleanMeshesDoNot) {
  EXPECT_FALSE(find_self_intersection(unit_cube()));
  EXPECT_FALSE(find_self_intersection(read_mesh(test::cgal("elephant.off"))));
  EXPECT_FALSE(find_self_intersection(read_mesh(test::shared("boolean/libigl/horse_quad.obj"))));
  Mesh both = unit_cube();
  const Mesh other = unit_cube({0.5, 0.5, 0.5});
  std::vector<Mesh::VertexHandle> v;
  for (auto h : other.vertices()) v.push_back(both.add_vertex(other.point(h)));
  for (auto f : other.faces()) {
    std::vector<Mesh::VertexHandle> c;
    for (auto h : other.fv_range(f)) c.push_back(v[h.idx()]);
    both.add_face(c);
  }
  const auto crossing = find_self_intersection(both);
  ASSERT_TRUE(crossing);
  EXPECT_NE(crossing->first < 6, crossing->second < 6) << "one face of each cube";
}

// libigl's quad horse against itself turned and moved. Its quads are far from planar; a non-planar
// face counts by the fan from its first vertex, and the Boolean cuts such a face along that fan's
// diagonals where the curve crosses it, so the identities hold to rounding on the quads as on the
// same horse triangulated (before 2026-12-16 the cut pieces spanned another surface: 2.3e-3 off).
// The results are closed manifolds and still mostly quads.
TEST(Boolean, TheQuadHorseAgainstItselfMovedGivesClosedResults) {
  const Mesh quads = read_mesh(test::shared("boolean/libigl/horse_quad.obj"));  // about 0.18 long
  Mesh triangles;
  for (auto v : quads.vertices()) triangles.add_vertex(quads.point(v));
  for (auto f : quads.faces()) {
    std::vector<Mesh::VertexHandle> c;
    for (auto v : quads.fv_range(f)) c.push_back(Mesh::VertexHandle(v.idx()));
    for (std::size_t k = 1; k + 1 < c.size(); ++k) triangles.add_face(c[0], c[k], c[k + 1]);
  }
  const glm::dmat4 move = glm::translate(glm::dmat4(1.0), glm::dvec3(0.013, 0.021, -0.017)) *
                          glm::rotate(glm::dmat4(1.0), 0.2, glm::dvec3(0.3, 1, 0.2));
  for (const Mesh* horse : {static_cast<const Mesh*>(&quads), static_cast<const Mesh*>(&triangles)}) {
    const bool planar = horse == &triangles;
    SCOPED_TRACE(planar ? "triangles" : "quads");
    const Mesh moved = transformed(*horse, move);
    const BooleanResults r = boolean_all(*horse, moved);
    for (const std::string& e : r.errors) EXPECT_TRUE(e.empty()) << e;
    const double va = mesh_stats(*horse).volume, vb = mesh_stats(moved).volume;
    const double vu = mesh_stats(r.union_of).volume, vi = mesh_stats(r.intersection).volume;
    EXPECT_GT(vi, 0.2 * va);
    const double tolerance = 1e-12;
    EXPECT_NEAR((vu + vi) / va, (va + vb) / va, tolerance);
    EXPECT_NEAR(mesh_stats(r.a_minus_b).volume / va, (va - vi) / va, tolerance);
    for (const Mesh* m : {&r.union_of, &r.intersection, &r.a_minus_b, &r.b_minus_a}) {
      expect_closed_manifold(*m, "result");
      EXPECT_EQ(test::faces_outside_every_input_face(*m, *horse, moved, test::in_face_tolerance(*horse, moved)), 0)
          << "result faces in no one input face";
    }
    if (!planar) {
      EXPECT_GT(mesh_stats(r.union_of).face_degrees.at(4), mesh_stats(r.union_of).faces / 2) << "mostly quads still";
    }
    std::cout << (planar ? "triangles" : "quads") << ": union identity off by " << std::abs((vu + vi) - (va + vb)) / va
              << " relative; union faces by degree";
    for (const auto& [degree, count] : mesh_stats(r.union_of).face_degrees) std::cout << " " << degree << ":" << count;
    std::cout << "\n";
  }
}

TEST(Boolean, BunnyAndArmadilloKeepTheVolumeIdentities) {
  expect_volume_identities(read_mesh(test::shared("boolean/mcut/bunny.off")),
                           read_mesh(test::shared("boolean/mcut/armadillo.off")));
}

TEST(Boolean, ALoopInsideOneNGonSplitsItIntoSimplePolygons) {
  // A 20 mm cube poking up through the vase's 16-gon lip cap: the crossing is one loop inside that
  // single face, which becomes the loop's polygon and two bridged polygons instead of a face with a hole.
  const Mesh vase = read_mesh(test::asset("vase.obj"));
  const Mesh cube = transformed(read_mesh(test::cgal("cube_quad.off")),
                                glm::translate(glm::dmat4(1.0), glm::dvec3(3.1, 86.3, 2.7)) * glm::scale(glm::dmat4(1.0), glm::dvec3(10.0)));
  const MeshIntersection x = intersect_meshes(vase, cube);
  ASSERT_EQ(x.loops.size(), 1u);
  std::set<int> vase_faces;
  for (const auto& s : x.segments) vase_faces.insert(s.face_a);
  ASSERT_EQ(vase_faces.size(), 1u) << "the whole loop lies in the cap";
  EXPECT_EQ(vase.valence(Mesh::FaceHandle(*vase_faces.begin())), 16u);
  expect_volume_identities(vase, cube);
  const MeshStats u = mesh_stats(boolean_all(vase, cube).union_of);
  // The cap in two bridged polygons; of the cube, its top and the upper parts of its four sides.
  EXPECT_EQ(u.faces, vase.n_faces() - 1 + 2 + 5);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// Figure 4.15: an open surface cuts a closed one. CGAL's elephant cut by the three planes of its
// corefinement suite: A \\ B and A ∩ B are the two closed halves, and their volumes add up to A's.
TEST(Boolean, AnOpenPlaneCutsTheElephantIntoTwoClosedParts) {
  const Mesh elephant = read_mesh(test::cgal("elephant.off"));
  const double v = mesh_stats(elephant).volume;
  for (const char* plane : {"plane_1.off", "plane_2.off", "plane_3.off"}) {
    SCOPED_TRACE(plane);
    const BooleanResults r = boolean_all(elephant, read_mesh(test::shared(std::string("boolean/cgal-coref/elephant_plane/") + plane)));
    expect_closed_manifold(r.a_minus_b, "A \\ B");
    expect_closed_manifold(r.intersection, "A ∩ B");
    const double front = mesh_stats(r.a_minus_b).volume, back = mesh_stats(r.intersection).volume;
    EXPECT_GT(front, 0.05 * v);
    EXPECT_GT(back, 0.05 * v);
    EXPECT_NEAR((front + back) / v, 1.0, 1e-9);
  }
}

// Found by the CGAL sample sweep (boolean_vs_cgal_test) run over the non-planar samples too: a loop
// inside one of 3torus.off's quads (3e-7 of their size off planar) was bridged across the quad's
// diagonal, leaving a piece that spans both of its virtual triangles; the identities were off by
// 1.7e-8. Bridges now keep clear of a non-planar face's diagonals.
TEST(Boolean, ABridgeInANonPlanarQuadKeepsClearOfItsDiagonal) {
  const glm::dmat4 placed(glm::dvec4(1.1529936981655984, 0.28110850158977502, -0.051186950613046733, 0),
                          glm::dvec4(-0.27628336689481559, 1.1511036977375559, 0.098307374193820851, 0),
                          glm::dvec4(0.072866966153228546, -0.083515561289921547, 1.1826885126079256, 0),
                          glm::dvec4(-1.1377114317404771, -0.069080706292675487, -0.76331496027371482, 1));
  expect_volume_identities(read_mesh(test::cgal("3torus.off")), test::transformed(read_mesh(test::cgal("corner.off")), placed));
}

// mcut's 64 benchmark pairs (many touching, coplanar or open): every pair either gives four results
// or a DegenerateContact naming the contact — never a crash, another exception or a hang — and every
// result from two closed inputs keeps the volume identities.
TEST(Boolean, McutBenchmarkPairsGiveResultsOrAClearRefusal) {
  int results = 0, refused = 0, identities_checked = 0;
  for (int i = 0; i < 64; ++i) {
    const auto paths = test::mcut_pair(i);
    if (!paths) continue;
    const Mesh a = read_mesh((*paths)[0]), b = read_mesh((*paths)[1]);
    try {
      const BooleanResults r = boolean_all(a, b);
      if (!r.made(BooleanOp::Union) || !r.made(BooleanOp::Intersection) || !r.made(BooleanOp::AMinusB) ||
          !r.made(BooleanOp::BMinusA)) {  // some result would not be a manifold: named, not made
        for (const std::string& e : r.errors) EXPECT_TRUE(e.empty() || e.size() > 20u) << i;
        ++refused;
        continue;
      }
      ++results;
      if (!mesh_stats(a).closed || !mesh_stats(b).closed) continue;
      SCOPED_TRACE("pair " + std::to_string(i));
      test::expect_volume_identities(r, a, b);  // non-planar faces too: one surface rule (core/polygon)
      ++identities_checked;
    } catch (const DegenerateContact& e) {
      ++refused;
      EXPECT_GT(std::string(e.what()).size(), 20u) << i;
      if (std::getenv("AIRCLAY_VERBOSE")) std::cout << i << ": " << e.what() << "\n";
    }
  }
  EXPECT_EQ(results + refused, 64);
  EXPECT_GE(results, 54) << "fewer pairs than this version handled on 2026-12-14 (54, with contact mode): " << results;
  std::cout << results << " pairs with results (" << identities_checked << " closed pairs with identities checked), "
            << refused << " refused\n";
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// One result reports its progress as the four do (the CLI shows it) and stops when asked.
TEST(Boolean, OneResultReportsProgressAndStopsWhenAsked) {
  const Mesh a = read_mesh(test::cgal("cow.off"));
  const Mesh b = transformed(a, glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, 0.031, 0.017)) *
                                   glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.2, 1, 0.1)));
  BooleanProgress progress;
  const Mesh u = boolean(a, b, BooleanOp::Union, &progress);
  EXPECT_EQ(progress.fraction.load(), 1.0);
  EXPECT_GT(u.n_faces(), a.n_faces());
  BooleanProgress stop;
  stop.cancel = true;
  EXPECT_THROW(boolean(a, b, BooleanOp::Union, &stop), BooleanCancelled);
}

}  // namespace
}  // namespace airclay
