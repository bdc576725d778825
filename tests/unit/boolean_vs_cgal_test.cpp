// The Boolean volumes against the peer, CGAL's corefinement (a test-only use of CGAL's Booleans):
// within 1e-6 relative for the union, intersection and both differences.
#include <gtest/gtest.h>

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "core/mesh_checks.hpp"
#include "modelling/boolean.hpp"
#include "peer/cgal_mesh.hpp"
#include "unit/test_meshes.hpp"

namespace airclay {
namespace {

using peer::CgalMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

CgalMesh to_cgal(const Mesh& m) { return peer::to_cgal(m, true); }

void expect_volumes_match_cgal(const Mesh& a, const Mesh& b) {
  const BooleanResults ours = boolean_all(a, b);
  const double scale = std::max(mesh_stats(a).volume, mesh_stats(b).volume);
  struct Op {
    BooleanOp op;
    bool (*cgal)(CgalMesh&, CgalMesh&, CgalMesh&);
  };
  const Op ops[] = {
      {BooleanOp::Union, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_union(x, y, o); }},
      {BooleanOp::Intersection, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_intersection(x, y, o); }},
      {BooleanOp::AMinusB, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_difference(x, y, o); }},
      {BooleanOp::BMinusA, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_difference(y, x, o); }},
  };
  for (const Op& op : ops) {
    CgalMesh ca = to_cgal(a), cb = to_cgal(b), out;
    ASSERT_TRUE(op.cgal(ca, cb, out)) << to_string(op.op);
    const double theirs = CGAL::to_double(PMP::volume(out));
    EXPECT_NEAR(mesh_stats(ours.get(op.op)).volume / scale, theirs / scale, 1e-6) << to_string(op.op);
  }
}

TEST(BooleanVsCgal, OffsetUnitCubes) { expect_volumes_match_cgal(test::unit_cube(), test::unit_cube({0.5, 0.5, 0.5})); }

TEST(BooleanVsCgal, TwoCows) {
  const Mesh cow = read_mesh(test::cgal("cow.off"));
  expect_volumes_match_cgal(cow, test::transformed(cow, glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, 0.031, 0.017)) *
                                                            glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.2, 1, 0.1))));
}

TEST(BooleanVsCgal, TouchingSpheres) {
  expect_volumes_match_cgal(read_mesh(test::shared("boolean/cherchi/sphere1.obj")),
                            read_mesh(test::shared("boolean/cherchi/sphere2.obj")));
}

TEST(BooleanVsCgal, BunnyAndArmadillo) {
  expect_volumes_match_cgal(read_mesh(test::shared("boolean/mcut/bunny.off")), read_mesh(test::shared("boolean/mcut/armadillo.off")));
}

// Coplanar contacts (the pure union, a flush pocket, a differently meshed copy).
TEST(BooleanVsCgal, CubesSharingAFace) { expect_volumes_match_cgal(test::unit_cube(), test::unit_cube({1, 0, 0})); }

TEST(BooleanVsCgal, CubeOverlappingACubesTopInACorner) {
  expect_volumes_match_cgal(test::unit_cube(), test::unit_cube({0.5, 0.5, 1.0}));
}

TEST(BooleanVsCgal, FlushPocket) {
  const Mesh big = test::transformed(test::unit_cube(), glm::scale(glm::dmat4(1.0), glm::dvec3(2.0)));
  expect_volumes_match_cgal(big, test::unit_cube({0.5, 0.5, 1.0}));
}

TEST(BooleanVsCgal, MeshedCubeAgainstATriangulatedOne) {
  const glm::dmat4 to_unit = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
  expect_volumes_match_cgal(test::transformed(read_mesh(test::cgal("cube-meshed.off")), to_unit),
                            test::transformed(read_mesh(test::cgal("cube.off")), to_unit));
}

}  // namespace
}  // namespace airclay
