// The gallery's curve networks (assets/sketch/, written by scripts/make_sketch_assets.py) surfaced
// at level 3 and checked: closed and manifold where the network is closed, the curves met within
// the stated tolerance (1.5 mm at worst, where a tube meets its hole or a rounded box its corners;
// 0.15 mm RMS), creases on sharp curves only, no self-intersections.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/self_intersection.hpp"
#include "modelling/sketch/network_file.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

constexpr double kToleranceMm = 1.5, kRmsToleranceMm = 0.15;
constexpr double kNodeMm = 12;

struct Surfaced {
  CurveNetwork network;
  SketchSurface surface;
  MeshStats stats;
};

Surfaced surfaced(const std::string& name) {
  Surfaced s;
  s.network = read_curve_network(test::asset("sketch/" + name + ".json"));
  s.surface = surface_network(s.network, {3, 4});
  s.stats = mesh_stats(s.surface.surface);
  write_mesh(s.surface.surface, test::output_dir("sketch") / (name + ".obj"));
  return s;
}

double dihedral_deg(const Mesh& mesh, Mesh::EdgeHandle e) {
  const auto h = mesh.halfedge_handle(e, 0);
  const Vec3 a = mesh.calc_face_normal(mesh.face_handle(h)), b = mesh.calc_face_normal(mesh.opposite_face_handle(h));
  return std::acos(std::clamp(OpenMesh::dot(a, b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / M_PI;
}

// The largest bend across the surface's edges on sharp curves, on smooth curves and elsewhere
// (the mean over sharp curves' edges, which bend less where a crease ends at a corner), away from
// the nodes: where three straight curves meet at right angles no smooth surface passes.
struct Bends {
  double sharp_mean = 0, smooth_max = 0, elsewhere_max = 0;
};
Bends bends(const Surfaced& s) {
  const Mesh& mesh = s.surface.surface;
  std::map<std::pair<int, int>, bool> on_curve;  // vertex pair -> sharp
  for (const auto& e : s.surface.curve_edges) on_curve[{std::min(e.a, e.b), std::max(e.a, e.b)}] = s.network.curve(e.curve).sharp;
  Bends out;
  double sum = 0;
  int count = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
    bool near_node = false;
    for (const glm::dvec3& n : s.network.nodes())
      near_node = near_node || glm::length(to_glm(mesh.point(mesh.from_vertex_handle(h))) - n) < kNodeMm;
    if (near_node) continue;
    const double angle = dihedral_deg(mesh, e);
    const auto it = on_curve.find({std::min(a, b), std::max(a, b)});
    if (it == on_curve.end()) out.elsewhere_max = std::max(out.elsewhere_max, angle);
    else if (it->second) sum += angle, ++count;
    else out.smooth_max = std::max(out.smooth_max, angle);
  }
  out.sharp_mean = count ? sum / count : 0;
  return out;
}

void expect_valid(const Surfaced& s, bool closed) {
  EXPECT_TRUE(s.stats.manifold);
  EXPECT_EQ(s.stats.closed, closed);
  EXPECT_LT(s.surface.max_interpolation_error_mm, kToleranceMm);
  EXPECT_LT(s.surface.rms_interpolation_error_mm, kRmsToleranceMm);
  EXPECT_FALSE(find_self_intersection(s.surface.surface));
  std::cout << "  interpolation error " << s.surface.max_interpolation_error_mm << " mm max, "
            << s.surface.rms_interpolation_error_mm << " RMS\n";
}

TEST(SketchAssets, BoxWithSharpEdgesKeepsItsCreases) {
  const Surfaced s = surfaced("box-sharp");
  expect_valid(s, true);
  EXPECT_EQ(s.surface.faces.faces.size(), 6u);
  const Bends b = bends(s);
  std::cout << "  bends: sharp mean " << b.sharp_mean << ", elsewhere max " << b.elsewhere_max << " degrees\n";
  EXPECT_GT(b.sharp_mean, 70);     // a box's edges: 90 degrees
  EXPECT_LT(b.elsewhere_max, 10);  // flat faces
  EXPECT_NEAR(s.stats.volume, 100.0 * 80 * 60, 0.05 * 100 * 80 * 60);
}

TEST(SketchAssets, BoxWithoutSharpMarksIsRounded) {
  const Surfaced s = surfaced("box-round"), sharp = surfaced("box-sharp");
  expect_valid(s, true);
  EXPECT_EQ(s.surface.crease_edges, 0u);
  const Bends b = bends(s);
  std::cout << "  bends: over curves max " << b.smooth_max << ", elsewhere max " << b.elsewhere_max << " degrees\n";
  EXPECT_LT(b.smooth_max, 20);  // no crease where the box's edges were
  EXPECT_GT(s.stats.volume, 1.2 * sharp.stats.volume);  // the faces bulge to meet smoothly
}

TEST(SketchAssets, NoisyStrokesStillMakeAClosedBox) {
  const Surfaced s = surfaced("box-tremor");
  expect_valid(s, true);
  EXPECT_EQ(s.network.nodes().size(), 8u);
  EXPECT_EQ(s.surface.faces.faces.size(), 6u);
  EXPECT_NEAR(s.stats.volume, 100.0 * 80 * 60, 0.06 * 100 * 80 * 60);
  EXPECT_GT(bends(s).sharp_mean, 70);
}

TEST(SketchAssets, TruncatedCubeHasFacesOfThreeToSixSides) {
  const Surfaced s = surfaced("truncated-cube");
  expect_valid(s, true);
  std::map<std::size_t, int> sides;
  for (const NetworkFace& f : s.surface.faces.faces) ++sides[f.sides.size()];
  EXPECT_EQ(sides, (std::map<std::size_t, int>{{3, 2}, {4, 2}, {5, 2}, {6, 2}}));
  // Drawn exactly with sharp edges: flat faces, the solid's exact volume.
  EXPECT_NEAR(s.stats.volume, 1e6 - 2 * 30.0 * 30 * 30 / 6, 1e-6 * 1e6);
  EXPECT_LT(bends(s).elsewhere_max, 1e-4);
}

TEST(SketchAssets, LShapedBlockKeepsItsReflexCornerFlat) {
  const Surfaced s = surfaced("l-block");
  expect_valid(s, true);
  std::map<std::size_t, int> sides;
  for (const NetworkFace& f : s.surface.faces.faces) ++sides[f.sides.size()];
  EXPECT_EQ(sides, (std::map<std::size_t, int>{{4, 6}, {6, 2}}));  // six walls, the L top and bottom
  EXPECT_NEAR(s.stats.volume, (80.0 * 20 + 20.0 * 60) * 30, 0.03 * 84000);  // drawn with 2 mm misses
  const Bends b = bends(s);
  EXPECT_GT(b.sharp_mean, 70);
  EXPECT_LT(b.elsewhere_max, 10);  // flat faces, beside the reflex corner too
}

TEST(SketchAssets, VaseMadeWithTheSymmetryToolIsOpenAtTheTopAndSymmetric) {
  const Surfaced s = surfaced("vase-symmetry");
  expect_valid(s, false);
  EXPECT_EQ(s.stats.boundary_loops, 1u);
  EXPECT_EQ(s.surface.faces.faces.size(), 13u);  // three bands of four and the bottom
  EXPECT_EQ(s.network.curves().size(), 28u);
  EXPECT_NEAR(s.stats.bbox.min[0], -s.stats.bbox.max[0], 0.5);
  const Bends b = bends(s);
  std::cout << "  bends: over curves max " << b.smooth_max << ", elsewhere max " << b.elsewhere_max << " degrees\n";
  // The bottom's rim turns 90 degrees within a few 3 mm faces: that is the most any edge bends
  // (a crease would be 90 degrees at one edge).
  EXPECT_LT(b.smooth_max, 20);
  EXPECT_LT(b.elsewhere_max, 20);
}

TEST(SketchAssets, VaseWithAHandleMadeByHoleCreationAndSkinning) {
  const Surfaced s = surfaced("vase-handle");
  expect_valid(s, false);
  EXPECT_EQ(s.stats.boundary_loops, 1u);  // the top: the handle's holes are joined by the tube
  // The vase's 13 faces, 3 more for each hole (its face becomes four around the loop), the tube's 4.
  EXPECT_EQ(s.surface.faces.faces.size(), 13u + 3 + 3 + 4);
  EXPECT_EQ(s.stats.genus, 1);  // the handle
  // The handle is round: at its apex (the guide's, 35 mm out at 45 degrees, halfway up) its section
  // is about as wide out from the vase as across.
  const glm::dvec3 radial(M_SQRT1_2, 0, -M_SQRT1_2), across(-M_SQRT1_2, 0, -M_SQRT1_2);
  const glm::dvec3 apex = glm::dvec3(26.6, 47.5, -26.6) + 35.0 * radial;
  double lo_r = 1e9, hi_r = -1e9, lo_a = 1e9, hi_a = -1e9;
  for (auto v : s.surface.surface.vertices()) {
    const glm::dvec3 p = to_glm(s.surface.surface.point(v));
    if (std::abs(p.y - apex.y) > 1.5 || glm::length(glm::dvec3(p.x - apex.x, 0, p.z - apex.z)) > 20) continue;
    lo_r = std::min(lo_r, glm::dot(p - apex, radial)), hi_r = std::max(hi_r, glm::dot(p - apex, radial));
    lo_a = std::min(lo_a, glm::dot(p - apex, across)), hi_a = std::max(hi_a, glm::dot(p - apex, across));
  }
  std::cout << "  handle section " << hi_r - lo_r << " x " << hi_a - lo_a << " mm\n";
  EXPECT_GT(hi_r - lo_r, 6);
  EXPECT_GT(hi_a - lo_a, 6);
  EXPECT_GT(std::min(hi_r - lo_r, hi_a - lo_a) / std::max(hi_r - lo_r, hi_a - lo_a), 0.6);
}

TEST(SketchAssets, SubmarineFromABoxAndACylinder) {
  const Surfaced s = surfaced("submarine");
  expect_valid(s, true);
  // The hull's six faces less the top, four around the hole, the tower's four and its cap.
  EXPECT_EQ(s.surface.faces.faces.size(), 6u - 1 + 4 + 4 + 1);
  EXPECT_EQ(s.stats.genus, 0);
  EXPECT_GT(s.stats.bbox.max[1], 80);  // the tower rises to the drawn ring
}

}  // namespace
}  // namespace airclay
