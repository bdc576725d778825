// The Boolean volumes against the peer, CGAL's corefinement (a test-only use of CGAL's Booleans):
// within 1e-6 relative for the union, intersection and both differences.
#include <gtest/gtest.h>

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/boolean.hpp"
#include "modelling/rounding_snap.hpp"
#include "modelling/self_intersection.hpp"
#include "peer/cgal_mesh.hpp"
#include "unit/faces_within_inputs.hpp"
#include "unit/test_meshes.hpp"
#include "unit/volume_identities.hpp"

namespace airclay {
namespace {

using peer::CgalMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

CgalMesh to_cgal(const Mesh& m) { return peer::to_cgal(m, true); }

struct CgalOp {
  BooleanOp op;
  bool (*cgal)(CgalMesh&, CgalMesh&, CgalMesh&);
};
const CgalOp kOps[] = {
    {BooleanOp::Union, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_union(x, y, o); }},
    {BooleanOp::Intersection, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_intersection(x, y, o); }},
    {BooleanOp::AMinusB, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_difference(x, y, o); }},
    {BooleanOp::BMinusA, [](CgalMesh& x, CgalMesh& y, CgalMesh& o) { return PMP::corefine_and_compute_difference(y, x, o); }},
};

// CGAL's volume of one result, or none where CGAL reports that it cannot be a manifold.
std::optional<double> cgal_volume(const Mesh& a, const Mesh& b, const CgalOp& op) {
  CgalMesh ca = to_cgal(a), cb = to_cgal(b), out;
  if (!op.cgal(ca, cb, out)) return std::nullopt;
  return CGAL::to_double(PMP::volume(out));
}

// Our result, or none with the refusal's message.
std::optional<Mesh> boolean_or_refusal(const Mesh& a, const Mesh& b, BooleanOp op, std::string& refusal) {
  try {
    return boolean(a, b, op);
  } catch (const DegenerateContact& e) {
    refusal = e.what();
    return std::nullopt;
  }
}

// All four results, or the one refusal of them all.
struct AllFourOrRefusal {
  BooleanResults results;
  std::string thrown;
  std::string error(BooleanOp op) const { return thrown.empty() ? results.errors[int(op)] : thrown; }
};

AllFourOrRefusal all_four_or_refusal(const Mesh& a, const Mesh& b) {
  AllFourOrRefusal out;
  try {
    out.results = boolean_all(a, b);
  } catch (const DegenerateContact& e) {
    out.thrown = e.what();
  }
  return out;
}

void expect_volumes_match_cgal(const Mesh& a, const Mesh& b) {
  const BooleanResults ours = boolean_all(a, b);
  const double scale = std::max(mesh_stats(a).volume, mesh_stats(b).volume);
  for (const CgalOp& op : kOps) {
    const std::optional<double> theirs = cgal_volume(a, b, op);
    ASSERT_TRUE(theirs) << to_string(op.op);
    EXPECT_TRUE(ours.made(op.op)) << to_string(op.op) << ": " << ours.errors[int(op.op)];
    EXPECT_NEAR(mesh_stats(ours.get(op.op)).volume / scale, *theirs / scale, 1e-6) << to_string(op.op);
    EXPECT_EQ(test::faces_outside_every_input_face(ours.get(op.op), a, b, test::in_face_tolerance(a, b)), 0)
        << to_string(op.op) << ": result faces in no one input face";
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

// libigl's Boolean pair (its tutorial's cheburashka and knight).
TEST(BooleanVsCgal, CheburashkaAndKnight) {
  expect_volumes_match_cgal(read_mesh(test::shared("boolean/libigl/cheburashka.off")),
                            read_mesh(test::shared("boolean/libigl/decimated-knight.off")));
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

TEST(BooleanVsCgal, CubesOnOneFloorOverlappingInACorner) {
  expect_volumes_match_cgal(test::unit_cube(), test::unit_cube({0.5, 0.5, 0.0}));
}

// Results compared with CGAL's one by one, over a sweep of placements.
struct SweepTally {
  int matched = 0, both_refused = 0, overlapping = 0;
};

// One result against CGAL's: both refuse it (it could not be a manifold), or ours is a closed manifold
// (or empty) with CGAL's volume and every face inside one input face.
void expect_result_matches_cgal(const Mesh& a, const Mesh& b, const CgalOp& op, double scale, SweepTally& tally) {
  const std::optional<double> theirs = cgal_volume(a, b, op);
  std::string refusal;
  const std::optional<Mesh> ours = boolean_or_refusal(a, b, op.op, refusal);
  ASSERT_EQ(bool(ours), bool(theirs)) << (ours ? "CGAL refused, we did not" : "we refused: " + refusal);
  if (!ours) {
    ++tally.both_refused;
    return;
  }
  const MeshStats st = mesh_stats(*ours);
  EXPECT_NEAR(st.volume / scale, *theirs / scale, 1e-9);
  EXPECT_TRUE(ours->n_faces() == 0 || (st.closed && st.manifold && st.isolated_vertices == 0));
  const int outside = test::faces_outside_every_input_face(*ours, a, b, test::in_face_tolerance(a, b));
  EXPECT_EQ(outside, 0) << "result faces in no one input face";
  tally.overlapping += op.op == BooleanOp::Intersection && st.volume > 0;
  ++tally.matched;
}

// Boxes on a half-unit grid, quads against CGAL's triangulated cube: coplanar overlaps, edges on
// edges and vertices on vertices everywhere. Each result either matches CGAL's volume and is a closed
// manifold, or both refuse it (it could not be a manifold: boxes sharing only an edge).
TEST(BooleanVsCgal, BoxesOnAHalfUnitGrid) {
  const Mesh quad = test::unit_cube();
  const Mesh tri = test::transformed(read_mesh(test::cgal("cube.off")),
                                     glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)));
  std::uint32_t seed = 12345;
  auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
  auto box = [&](const Mesh& unit, unsigned spread) {
    glm::dvec3 size, at;
    for (int k = 0; k < 3; ++k) size[k] = 0.5 * double(1 + next() % 4), at[k] = 0.5 * double(next() % spread);
    return test::transformed(unit, glm::translate(glm::dmat4(1.0), at) * glm::scale(glm::dmat4(1.0), size));
  };
  SweepTally tally;
  for (int pair = 0; pair < 200; ++pair) {
    const unsigned spread = pair < 100 ? 4 : 5;  // the first half overlap, the second also touch
    const Mesh a = box(quad, spread), b = box(pair % 2 ? tri : quad, spread);
    const double scale = std::max(mesh_stats(a).volume, mesh_stats(b).volume);
    for (const CgalOp& op : kOps) {
      SCOPED_TRACE("pair " + std::to_string(pair) + " " + to_string(op.op));
      expect_result_matches_cgal(a, b, op, scale, tally);
    }
  }
  std::cout << tally.matched << " box results matched CGAL (" << tally.overlapping << " pairs overlapping), "
            << tally.both_refused << " refused by both as not manifold\n";
  EXPECT_GE(tally.overlapping, 100);
  EXPECT_GE(tally.both_refused, 1);
}

// CGAL's corner_poly.off (an L-shaped prism: two concave hexagons, six quads) against itself turned
// by quarter turns and moved by half units, level, half up and stacked: coplanar contacts of concave
// faces (contact mode cuts them into triangles and joins the pieces back), against CGAL, which
// triangulates. Each result matches CGAL's volume as a closed manifold, or both refuse it.
TEST(BooleanVsCgal, CornerPolyAgainstItselfOnAHalfUnitGrid) {
  const Mesh a = read_mesh(test::cgal("corner_poly.off"));
  SweepTally tally;
  for (int quarter = 0; quarter < 4; ++quarter)
    for (double dx : {0.0, 0.5, 1.0})
      for (double dy : {0.0, 0.5, 1.0})
        for (double dz : {0.0, 1.0, 2.0}) {
          Mesh b = a;
          for (auto v : b.vertices()) {  // turned about (1, 1) exactly
            Vec3 p = b.point(v);
            for (int k = 0; k < quarter; ++k) p = Vec3(2.0 - p[1], p[0], p[2]);
            b.set_point(v, p + Vec3(dx, dy, dz));
          }
          for (const CgalOp& op : kOps) {
            SCOPED_TRACE("quarter " + std::to_string(quarter) + " offset " + std::to_string(dx) + " " + std::to_string(dy) +
                         " " + std::to_string(dz) + " " + to_string(op.op));
            expect_result_matches_cgal(a, b, op, 6.0, tally);
          }
        }
  std::cout << tally.matched << " corner_poly results matched CGAL (" << tally.overlapping << " placements overlapping), "
            << tally.both_refused << " refused by both as not manifold\n";
  EXPECT_GE(tally.overlapping, 60);
  EXPECT_GE(tally.both_refused, 1);
}

// Nearly coplanar: the same kind of placements with B turned by a rotation matrix (quarter turns
// about z leave 1e-16 residues), against CGAL, whose exact predicates see general position there.
// Each of our results is refused or named in one line, or matches CGAL's volume as a closed manifold
// with every face inside one input face.
TEST(BooleanVsCgal, NearlyCoplanarPlacementsAreRightOrRefused) {
  const Mesh quad = test::unit_cube();
  const Mesh l = read_mesh(test::cgal("corner_poly.off"));
  std::uint32_t seed = 777;
  auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
  int matched = 0, refused = 0, both_refused = 0, cgal_refused = 0, made_from_snapped = 0;
  for (int pair = 0; pair < 160; ++pair) {
    const bool boxes = pair < 80;
    glm::dvec3 size(1.0), at, at_b;
    for (int k = 0; k < 3; ++k) {
      if (boxes) size[k] = 0.5 * double(1 + next() % 4);
      at[k] = 0.5 * double(next() % 3);
      at_b[k] = 0.5 * double(next() % 3);
    }
    const Mesh& unit = boxes ? quad : l;
    const Mesh a = test::transformed(unit, glm::scale(glm::dmat4(1.0), size));
    const int quarter = 1 + int(next() % 3);
    const Mesh b = test::transformed(unit, glm::translate(glm::dmat4(1.0), at_b) *
                                               glm::rotate(glm::dmat4(1.0), quarter * M_PI / 2, glm::dvec3(0, 0, 1)) *
                                               glm::translate(glm::dmat4(1.0), -at) * glm::scale(glm::dmat4(1.0), size));
    const double scale = std::max(mesh_stats(a).volume, mesh_stats(b).volume);
    for (const CgalOp& op : kOps) {
      SCOPED_TRACE("pair " + std::to_string(pair) + " " + to_string(op.op));
      std::string refusal;
      const std::optional<Mesh> ours = boolean_or_refusal(a, b, op.op, refusal);
      const std::optional<double> theirs = cgal_volume(a, b, op);
      if (!ours) {
        ++refused;
        // Refused where CGAL makes it: CGAL may still refuse the inputs snapped (their rounding off
        // moves a contact that cannot be a manifold a rounding apart, and CGAL makes a sliver).
        const std::optional<RoundingSnap> snap = snap_rounding_apart(a, b);
        const bool cgal_refuses = !theirs || (snap && !cgal_volume(snap->a, snap->b, op));
        both_refused += cgal_refuses;
        EXPECT_EQ(refusal.find('\n'), std::string::npos);
        if (std::getenv("AIRCLAY_VERBOSE"))
          std::cout << "pair " << pair << " " << to_string(op.op) << ": " << (!theirs ? "(CGAL too) " : cgal_refuses ? "(CGAL too, snapped) " : "") << refusal << "\n";
        continue;
      }
      const MeshStats st = mesh_stats(*ours);
      EXPECT_TRUE(ours->n_faces() == 0 || (st.closed && st.manifold && st.isolated_vertices == 0));
      std::optional<double> expected = theirs;
      if (!theirs) {
        // Made where CGAL refuses the inputs as given: only from the inputs snapped (the retry of a
        // refused result), and then CGAL must make it from those too, with our volume.
        const std::optional<RoundingSnap> snap = snap_rounding_apart(a, b);
        if (snap) expected = cgal_volume(snap->a, snap->b, op);
        if (!expected) {
          ++cgal_refused;
          continue;
        }
        ++made_from_snapped;
      }
      EXPECT_NEAR(st.volume / scale, *expected / scale, 1e-9);
      const int outside = test::faces_outside_every_input_face(*ours, a, b, test::in_face_tolerance(a, b));
      EXPECT_EQ(outside, 0) << "result faces in no one input face";
      ++matched;
    }
  }
  std::cout << matched << " nearly coplanar results matched CGAL (" << made_from_snapped
            << " on the inputs snapped, which CGAL refuses as given), " << refused << " refused by us (" << both_refused
            << " by CGAL too), " << cgal_refused
            << " made by us where CGAL refused\n";
  EXPECT_GE(matched, 520) << "fewer than were made on 2026-12-16 (542 of 640)";
  EXPECT_EQ(cgal_refused, 0) << "results that would touch themselves along a line are refused, as CGAL does";
}

// The in-face check the sweeps below run sees what it is for: a union of offset cubes passes, the
// same with one vertex where the curve crosses moved a millionth off its faces fails there, and the
// union turned a little about the vertical fails everywhere.
TEST(BooleanVsCgal, TheInFaceCheckFindsAFaceOffItsInputFace) {
  const Mesh a = test::unit_cube(), b = test::unit_cube({0.5, 0.5, 0.5});
  const Mesh u = boolean(a, b, BooleanOp::Union);
  const double tolerance = test::in_face_tolerance(a, b);
  EXPECT_EQ(test::faces_outside_every_input_face(u, a, b, tolerance), 0);
  Mesh moved = u;
  for (auto v : moved.vertices())
    if (moved.point(v) == Vec3(1, 1, 0.5)) moved.set_point(v, Vec3(1, 1, 0.5) + Vec3(1e-6, 0, 0));
  EXPECT_EQ(test::faces_outside_every_input_face(moved, a, b, tolerance), 2) << "the two faces at (1, 1, 0.5) on x = 1";
  const Mesh turned = test::transformed(u, glm::translate(glm::dmat4(1.0), glm::dvec3(0.75)) *
                                               glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 0, 1)) *
                                               glm::translate(glm::dmat4(1.0), glm::dvec3(-0.75)));
  EXPECT_EQ(test::faces_outside_every_input_face(turned, a, b, tolerance), int(u.n_faces()))
      << "the top and bottom too: in their planes, but their corners out of the input faces";
}

// CGAL's own corefinement suite (shared/data/boolean/cgal-coref/pairs.txt) with CGAL's expected
// success flags: where CGAL succeeds we do, every face inside one input face, with CGAL's volume for
// closed inputs and a closed manifold;
// where CGAL reports that a result cannot be a manifold we refuse it too: all 56. (Until 2026-12-16,
// edge_tangent_to_cube's A \\ B was the one difference: B touches A's top from inside along an edge,
// and we made a mesh that touches itself there, combinatorially manifold since the touching line is
// no edge of A's face; now a result that would touch itself along such a line is refused, as CGAL
// refuses it.)
TEST(BooleanVsCgal, CgalCorefinementSuiteWithItsExpectedFlags) {
  const auto folder = test::shared("boolean/cgal-coref");
  std::ifstream list(folder / "pairs.txt");
  ASSERT_TRUE(list) << "missing " << (folder / "pairs.txt");
  std::string line;
  int pairs = 0, agreed = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string a_name, b_name;
    int flags[4];
    fields >> a_name >> b_name >> flags[0] >> flags[1] >> flags[2] >> flags[3];
    const Mesh a = read_mesh(folder / a_name), b = read_mesh(folder / b_name);
    const bool closed = mesh_stats(a).closed && mesh_stats(b).closed;
    const double scale = std::max(std::abs(mesh_stats(a).volume), std::abs(mesh_stats(b).volume));
    ++pairs;
    for (int k = 0; k < 4; ++k) {
      const CgalOp& op = kOps[k];
      SCOPED_TRACE(a_name + " " + b_name + " " + to_string(op.op));
      std::string refusal;
      const std::optional<Mesh> ours = boolean_or_refusal(a, b, op.op, refusal);
      ASSERT_EQ(bool(ours), flags[k] == 1) << (ours ? "CGAL expects a refusal" : "we refused: " + refusal);
      ++agreed;
      if (!ours || !closed) continue;
      const MeshStats st = mesh_stats(*ours);
      EXPECT_TRUE(ours->n_faces() == 0 || (st.closed && st.manifold && st.isolated_vertices == 0));
      const int outside = test::faces_outside_every_input_face(*ours, a, b, test::in_face_tolerance(a, b));
      EXPECT_EQ(outside, 0) << "result faces in no one input face";
      const std::optional<double> theirs = cgal_volume(a, b, op);
      ASSERT_TRUE(theirs);
      EXPECT_NEAR(st.volume / scale, *theirs / scale, 1e-6);
    }
  }
  EXPECT_EQ(pairs, 14);
  EXPECT_EQ(agreed, 56);
  std::cout << agreed << " of " << 4 * pairs << " results agree with CGAL's expected flags\n";
}


// mcut's 64 benchmark pairs (many touching, coplanar, open or crossing themselves) against CGAL: every
// result we refuse, CGAL refuses too (as not a manifold, or its inputs cross themselves: CGAL's
// corefinement then returns false or throws), every face of ours lies inside one input face (the
// float32 boxes' non-planar faces included, read as the intersection reads them), and where both make
// one of two closed inputs the volumes agree. (Measured 2026-12-17: 23 results refused by us, all 23 by CGAL.)
TEST(BooleanVsCgal, McutPairsWeRefuseCgalRefusesToo) {
  int ours_refused = 0, compared = 0;
  for (int i = 0; i < 64; ++i) {
    const auto paths = test::mcut_pair(i);
    if (!paths) continue;
    const Mesh a = read_mesh((*paths)[0]), b = read_mesh((*paths)[1]);
    const MeshStats sa = mesh_stats(a), sb = mesh_stats(b);
    const AllFourOrRefusal r = all_four_or_refusal(a, b);
    for (const CgalOp& op : kOps) {
      SCOPED_TRACE("mcut pair " + std::to_string(i) + " " + to_string(op.op));
      std::optional<double> theirs;
      try {
        theirs = cgal_volume(a, b, op);
      } catch (const std::exception&) {  // CGAL's preconditions (inputs that cross themselves)
      }
      const std::string error = r.error(op.op);
      if (!error.empty()) {
        ++ours_refused;
        EXPECT_FALSE(theirs) << "we refused what CGAL makes: " << error;
        continue;
      }
      const int outside = test::faces_outside_every_input_face(r.results.get(op.op), a, b, test::in_face_tolerance(a, b));
      EXPECT_EQ(outside, 0) << "result faces in no one input face";
      if (!theirs || !sa.closed || !sb.closed) continue;
      const double scale = std::max(std::abs(sa.volume), std::abs(sb.volume));
      EXPECT_NEAR(mesh_stats(r.results.get(op.op)).volume / scale, *theirs / scale, 1e-6);
      ++compared;
    }
  }
  std::cout << ours_refused << " mcut results refused by us (and by CGAL), " << compared << " closed results compared with CGAL\n";
  EXPECT_GE(compared, 40);
}

// Found by the sweep below (an earlier mesh list): a loop wholly inside one of corner_poly's concave
// faces, whose vertex opposite the first bridge sees no corner of the face; the second bridge now
// comes from the next vertex round that sees one ("no second bridge" before).
TEST(BooleanVsCgal, ALoopInAConcaveFaceIsBridgedFromAVertexThatSeesItsOutline) {
  const glm::dmat4 placed(glm::dvec4(0.19313924105279084, 0.13897243012920477, -0.23808263534045335, 0),
                          glm::dvec4(-0.23788981639770726, 0.23091391230639141, -0.058194882753910195, 0),
                          glm::dvec4(0.13930223559202892, 0.20165533166385538, 0.23071510221856609, 0),
                          glm::dvec4(0.11257300177676835, -0.24561232625139603, -0.024928411457262711, 1));
  expect_volumes_match_cgal(read_mesh(test::cgal("anchor.off")), test::transformed(read_mesh(test::cgal("corner_poly.off")), placed));
}

// Found by the sweep below: the femur crosses a face of corner.off in loops one inside another (a
// bowl cut flat). Bridged smallest first, the outer loop crossed the inner one's bridges (edges used
// twice alike: "faces meet at a touching contact"); now the largest goes first and bridges keep
// clear of the loops still to come.
TEST(BooleanVsCgal, LoopsOneInsideAnotherInOneFaceAreBridgedOutsideIn) {
  const glm::dmat4 placed(glm::dvec4(1.8933530101309386, 0.62222219715544691, 0.74346836463289601, 0),
                          glm::dvec4(-0.33036121793500101, 1.9476786379343001, -0.78873359370172835, 0),
                          glm::dvec4(-0.91146428209083841, 0.58658226491787879, 1.8302582882673131, 0),
                          glm::dvec4(1.4645262840827951, 0.76292496266768794, 0.8981308184393022, 1));
  expect_volumes_match_cgal(read_mesh(test::cgal("corner.off")), test::transformed(read_mesh(test::cgal("femur.off")), placed));
}

// Found by a sweep over all the closed samples (by hand): the curve crosses a diagonal of one of
// mpi.off's concave non-planar 9-gons at two points and runs a rounding beside it between them. The
// stretch of diagonal between the two was cut into the region on the curve's far side (its middle
// fell there): a piece of no area along the diagonal in A \ B, and the near region left spanning two
// virtual triangles, the identities off by 1.03e-9. Now the region whose corner at the stretch's
// first end opens towards the other end is cut.
TEST(BooleanVsCgal, ADiagonalStretchBesideTheCurveCutsTheRegionItRunsThrough) {
  const glm::dmat4 placed(glm::dvec4(2.6664217245453483, -1.8661576825490234, -5.329156941823852, 0),
                          glm::dvec4(-5.4743180283697654, 0.58972379331898395, -2.9455612354376077, 0),
                          glm::dvec4(1.383582426526107, 5.9297507849242876, -1.3842031344970296, 0),
                          glm::dvec4(-5.4916284631246608, -6.3482577636845168, 0.043693108002051562, 1));
  const Mesh a = read_mesh(test::cgal("mpi.off")), b = test::transformed(read_mesh(test::cgal("3torus.off")), placed);
  expect_volumes_match_cgal(a, b);
  const BooleanResults r = boolean_all(a, b);
  test::expect_volume_identities(r, a, b);
  const Bounds box = mesh_bounds(a);
  const double size = (box.max - box.min).norm();
  for (const CgalOp& op : kOps) {
    int flat = 0;
    for (auto f : r.get(op.op).faces()) flat += newell_normal(r.get(op.op), f).norm() <= 1e-12 * size * size;
    EXPECT_EQ(flat, 0) << to_string(op.op) << ": faces of no area";
  }
}

// CGAL's sample meshes that are closed, one piece, free of self-crossings, at most 20k faces, and
// planar-faced or not as asked.
std::vector<std::pair<std::string, Mesh>> closed_samples(bool non_planar) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(test::cgal(""))) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());  // the draw does not depend on the directory's order
  for (const auto& path : paths) {
    if (path.extension() != ".off" || std::filesystem::file_size(path) > 2'000'000) continue;
    Mesh m;
    try {
      m = read_mesh(path);
    } catch (const std::exception&) {
      continue;  // the sample set holds files our reader refuses (non-manifold, empty)
    }
    const MeshStats st = mesh_stats(m);
    if (!st.closed || st.components != 1 || st.faces > 20000 || st.volume <= 0 || find_self_intersection(m)) continue;
    const double size = (st.bbox.max - st.bbox.min).norm();
    bool planar = true;
    for (auto f : m.faces())
      planar = planar && (m.valence(f) == 3 || test::detail::non_planarity(test::detail::corners_of(m, f)) <= 1e-12 * size);
    if (planar != non_planar) meshes.emplace_back(path.filename().string(), std::move(m));
  }
  return meshes;
}

// Pairs of the meshes drawn at random, B scaled to A's size, turned about a random axis and put near
// A's centre. Wherever CGAL makes a result we make it too, closed, with CGAL's volume and every face
// inside one input face; where CGAL refuses one, so may we. Where all four are made, the volume
// identities hold within 1e-9.
void expect_random_pairs_match_cgal(const std::vector<std::pair<std::string, Mesh>>& meshes, int pairs, unsigned seed) {
  std::mt19937 draw(seed);
  auto uniform = [&] { return std::uniform_real_distribution<double>(-1, 1)(draw); };
  int made = 0, both_refused = 0;
  for (int trial = 0; trial < pairs; ++trial) {
    const auto& [name_a, a] = meshes[draw() % meshes.size()];
    const auto& [name_b, b0] = meshes[draw() % meshes.size()];
    const Bounds ba = mesh_bounds(a), bb = mesh_bounds(b0);
    const double size_a = (ba.max - ba.min).norm(), size_b = (bb.max - bb.min).norm();
    const Vec3 ca = (ba.max + ba.min) * 0.5, cb = (bb.max + bb.min) * 0.5;
    glm::dvec3 axis(uniform(), uniform(), uniform());
    if (glm::length(axis) < 1e-3) axis = {0, 0, 1};
    const glm::dvec3 offset = glm::dvec3(uniform(), uniform(), uniform()) * (0.25 * size_a);
    const double angle = uniform() * 3.14159;
    const glm::dmat4 placed = glm::translate(glm::dmat4(1.0), glm::dvec3(ca[0], ca[1], ca[2]) + offset) *
                              glm::rotate(glm::dmat4(1.0), angle, axis) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.8 * size_a / size_b)) *
                              glm::translate(glm::dmat4(1.0), glm::dvec3(-cb[0], -cb[1], -cb[2]));
    const Mesh b = test::transformed(b0, placed);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + name_a + " and " + name_b);
    const AllFourOrRefusal ours = all_four_or_refusal(a, b);
    const double scale = std::max(mesh_stats(a).volume, mesh_stats(b).volume);
    for (const CgalOp& op : kOps) {
      const std::optional<double> theirs = cgal_volume(a, b, op);
      const std::string error = ours.error(op.op);
      if (!error.empty()) {
        EXPECT_FALSE(theirs) << to_string(op.op) << ": we refused what CGAL makes: " << error;
        both_refused += !theirs;
        continue;
      }
      const Mesh& result = ours.results.get(op.op);
      ++made;
      EXPECT_TRUE(result.n_faces() == 0 || mesh_stats(result).closed) << to_string(op.op);
      if (theirs) {
        EXPECT_NEAR(mesh_stats(result).volume / scale, *theirs / scale, 1e-6) << to_string(op.op);
      }
      EXPECT_EQ(test::faces_outside_every_input_face(result, a, b, test::in_face_tolerance(a, b)), 0) << to_string(op.op);
    }
    if (ours.thrown.empty() && std::all_of(std::begin(kOps), std::end(kOps), [&](const CgalOp& op) { return ours.results.made(op.op); }))
      test::expect_volume_identities(ours.results, a, b);
  }
  std::cout << meshes.size() << " sample meshes, " << pairs << " pairs: " << made << " results made, " << both_refused
            << " refused by both\n";
}

TEST(BooleanVsCgal, CgalSamplesPairedUnderRandomRigidMotions) {
  const auto meshes = closed_samples(false);
  ASSERT_GE(meshes.size(), 50u);
  expect_random_pairs_match_cgal(meshes, 120, 1);
}

// The samples with non-planar faces (mpi.off's concave n-gons, whose fans fold, 3torus', the
// double torus'), among themselves. CGAL gets each face as its surface triangles (peer/cgal_mesh.hpp),
// the solid we read. The identities broke here (by up to 2.4e-6) while the intersection read a face
// whose fan folds by ear clipping and volumes counted the fan, and while a face turned round by a
// difference was ear-clipped otherwise.
TEST(BooleanVsCgal, CgalNonPlanarSamplesPairedUnderRandomRigidMotions) {
  const auto meshes = closed_samples(true);
  ASSERT_GE(meshes.size(), 4u);
  expect_random_pairs_match_cgal(meshes, 60, 1);
}

// Boxes that only touch: every vertex of a result is a corner of one of them or lies on an edge of
// each (where their edges cross in the contact plane). A crossing point a rounding off where it
// belongs, or a point inside a face, keeps the volume and closedness right but fails this.
int vertices_off_the_edges(const Mesh& result, const Mesh& a, const Mesh& b, double tolerance) {
  auto on_an_edge = [tolerance](const Mesh& m, const Vec3& p) {
    for (auto e : m.edges()) {
      const auto h = m.halfedge_handle(e, 0);
      const Vec3 u = m.point(m.from_vertex_handle(h)), v = m.point(m.to_vertex_handle(h));
      const double t = std::clamp(OpenMesh::dot(p - u, v - u) / (v - u).sqrnorm(), 0.0, 1.0);
      if ((u + (v - u) * t - p).norm() <= tolerance) return true;
    }
    return false;
  };
  auto is_corner = [tolerance](const Mesh& m, const Vec3& p) {
    for (auto v : m.vertices())
      if ((m.point(v) - p).norm() <= tolerance) return true;
    return false;
  };
  int off = 0;
  for (auto v : result.vertices()) {
    const Vec3& p = result.point(v);
    off += !(is_corner(a, p) || is_corner(b, p) || (on_an_edge(a, p) && on_an_edge(b, p)));
  }
  return off;
}

// Two unit boxes side by side (a face against a face, half-unit offsets) turned together by a general
// rotation: no face is axis-aligned, so the contact is a rounding off coplanar everywhere and the
// coordinates lie on no grid the snap could restore in the world's axes. Tried again in A's face frame
// (modelling/face_frame.hpp), where the shared faces are axis planes to a rounding and the snap makes
// them one. Every result made is closed with CGAL's volume, every face inside one input face; the
// others are refused in one line, and only where the placement unturned is refused too.
// (Measured 2026-12-17: before the face frame 189 of 240 right, 35 refused where CGAL makes them with
// slivers; with it 221 right, 3 refused (boxes sharing an edge); 16 refused by CGAL.)
TEST(BooleanVsCgal, BoxesSideBySideTurnedTogetherAreRightOrRefused) {
  int right = 0, refused = 0, cgal_refused = 0, sliver = 0;
  const auto placements = test::flush_turned_placements(60, 1.0);
  for (int pair = 0; pair < 60; ++pair) {
    const auto& [offset, angle, axis] = placements[std::size_t(pair)];
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), angle, axis);
    const Mesh a = test::transformed(test::unit_cube(), turn), b = test::transformed(test::unit_cube(offset), turn);
    for (const CgalOp& op : kOps) {
      SCOPED_TRACE("pair " + std::to_string(pair) + " " + to_string(op.op));
      std::string refusal;
      const std::optional<Mesh> ours = boolean_or_refusal(a, b, op.op, refusal);
      const std::optional<double> theirs = cgal_volume(a, b, op);
      if (!theirs) {
        ++cgal_refused;
        continue;
      }
      if (!ours) {
        ++refused;
        EXPECT_EQ(refusal.find('\n'), std::string::npos);
        // Only what cannot be a manifold: the same placement unturned is refused too (boxes that
        // share only an edge), where CGAL sees the turned boxes a rounding apart or overlapping.
        std::string unturned_refusal;
        EXPECT_FALSE(boolean_or_refusal(test::unit_cube(), test::unit_cube(offset), op.op, unturned_refusal))
            << "refused turned, made unturned: " << refusal;
        continue;
      }
      const MeshStats st = mesh_stats(*ours);
      EXPECT_TRUE(ours->n_faces() == 0 || (st.closed && st.manifold && st.isolated_vertices == 0));
      EXPECT_NEAR(st.volume, *theirs, 1e-9);
      sliver += vertices_off_the_edges(*ours, a, b, 1e-9) > 0;
      const int outside = test::faces_outside_every_input_face(*ours, a, b, test::in_face_tolerance(a, b));
      EXPECT_EQ(outside, 0) << "result faces in no one input face";
      ++right;
    }
  }
  std::cout << right << " turned side-by-side results match CGAL, " << refused << " refused by us, " << cgal_refused
            << " refused by CGAL; " << sliver << " of ours keep vertices neither corners nor where edges cross\n";
  // 189 and 35 before the retry in A's face frame (2026-12-17); 221 and 3 with it, the 3 unions of
  // boxes that share only an edge (refused unturned too, as CGAL refuses them there). Until 2026-12-17
  // the four of one placement (pair 12: a face against half a face, B a rounding into A) kept a sliver
  // (the intersection 6 faces of volume 4e-17): the faces that cross there are at right angles, so the
  // near-parallel test did not send them to the frame; now a crossing a rounding from its edge's end
  // does, and the frame gives the pure union. Since 2026-12-17 (faces' surface triangles from their
  // least corner; CGAL given them too) 226 right, 1 refused, 13 refused by CGAL: pair 55's B \ A kept
  // a cut along A's diagonal (A's face bent by a rounding, crossed by B's along it) until such a
  // crossing asked for the snap.
  EXPECT_GE(right, 218);
  EXPECT_LE(refused, 3);
  EXPECT_EQ(sliver, 0);
}

}  // namespace
}  // namespace airclay
