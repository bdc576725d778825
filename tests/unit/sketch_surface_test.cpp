// Curve networks to surfaces (modelling/sketch/network_surface): a box's edges with and without
// sharp marks, faces of five and six sides, an open patch; closed and manifold where the network
// is, the curves interpolated, creases on sharp curves only.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "core/bvh.hpp"
#include "modelling/self_intersection.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/network_faces.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/surface_defects.hpp"
#include "sketch_strokes.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

CurveNetwork box_network(bool sharp) {
  CurveNetwork network;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) add_stroke(network, stroke, sharp);
  return network;
}

TEST(SketchSurface, ASharpBoxKeepsItsCreasesAndFlatFaces) {
  const SketchSurface s = surface_network(box_network(true), {3, 4});
  write_mesh(s.surface, test::output_dir("box") / "sharp.obj");
  const MeshStats stats = mesh_stats(s.surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_TRUE(stats.manifold);
  EXPECT_EQ(stats.faces, 6u * 16 * 64);
  EXPECT_EQ(s.crease_edges, 12u * 4 * 8);
  EXPECT_LT(s.max_interpolation_error_mm, 1.0);
  // Flat faces: the volume is the box's (the nodes stray up to 3 mm).
  EXPECT_NEAR(stats.volume, 100.0 * 80 * 60, 0.08 * 100 * 80 * 60);
  EXPECT_FALSE(find_self_intersection(s.surface));
}

TEST(SketchSurface, ABoxWithoutSharpMarksIsRoundedButStillThroughItsEdges) {
  const SketchSurface sharp = surface_network(box_network(true), {3, 4});
  const SketchSurface round = surface_network(box_network(false), {3, 4});
  write_mesh(round.surface, test::output_dir("box") / "round.obj");
  const MeshStats stats = mesh_stats(round.surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_EQ(round.crease_edges, 0u);
  EXPECT_LT(round.max_interpolation_error_mm, 1.0);
  // The faces bulge out to meet smoothly over the edges: more volume than the flat box.
  EXPECT_GT(stats.volume, 1.05 * mesh_stats(sharp.surface).volume);
  EXPECT_FALSE(find_self_intersection(round.surface));
}

TEST(SketchSurface, AnOpenPatchHasABorderOnItsCurves) {
  CurveNetwork network;
  add_stroke(network, test::arc_stroke({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 40, 0, 2 * M_PI), false);
  const SketchSurface s = surface_network(network, {2, 4});
  const MeshStats stats = mesh_stats(s.surface);
  EXPECT_TRUE(stats.manifold);
  EXPECT_FALSE(stats.closed);
  EXPECT_EQ(stats.boundary_loops, 1u);
  EXPECT_LT(s.max_interpolation_error_mm, 1.0);
}

TEST(SketchSurface, BadOptionsAndFacelessNetworksAreRefused) {
  CurveNetwork network;
  add_stroke(network, test::line_stroke({0, 0, 0}, {100, 0, 0}), false);
  EXPECT_THROW(surface_network(network), InputError);  // no faces
  EXPECT_THROW(surface_network(box_network(false), {7, 4}), InputError);
  // Two squares touching at a corner: some face must run through that node twice.
  CurveNetwork bow;
  for (const auto& [a, b] : std::vector<std::pair<glm::dvec3, glm::dvec3>>{
           {{0, 0, 0}, {50, 0, 0}}, {{50, 0, 0}, {50, 50, 0}}, {{50, 50, 0}, {0, 50, 0}}, {{0, 50, 0}, {0, 0, 0}},
           {{50, 50, 0}, {100, 50, 0}}, {{100, 50, 0}, {100, 100, 0}}, {{100, 100, 0}, {50, 100, 0}}, {{50, 100, 0}, {50, 50, 0}}})
    add_stroke(bow, test::line_stroke(a, b), false);
  ASSERT_EQ(bow.nodes().size(), 7u);
  try {
    surface_network(bow);
    ADD_FAILURE() << "a bow tie surfaced";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(surface_network(box_network(false), {2, 3}), InputError);
}

TEST(SketchSurface, AddingACurveRebuildsOnlyTheFacesAroundIt) {
  CurveNetwork network;
  for (const auto& stroke : test::globe_strokes(80, 6, 4)) add_stroke(network, stroke, false);
  SurfaceBuilder builder;
  const SketchSurface before = builder.update(network, {2, 4});
  EXPECT_EQ(builder.faces_rebuilt(), 30u);
  EXPECT_TRUE(mesh_stats(before.surface).closed);
  // The same network again: nothing to rebuild.
  builder.update(network, {2, 4});
  EXPECT_EQ(builder.faces_rebuilt(), 0u);
  // A curve across one face (between two of its corners): its two halves and their neighbours.
  const NetworkFace face = find_faces(network).faces[10];
  ASSERT_EQ(face.corners.size(), 4u);
  const glm::dvec3 a = network.nodes()[std::size_t(face.corners[0])], b = network.nodes()[std::size_t(face.corners[2])];
  std::vector<glm::dvec3> across;
  for (int i = 0; i <= 60; ++i) across.push_back(glm::normalize(a + (b - a) * (i / 60.0)) * 80.0);
  add_stroke(network, across, false);
  const SketchSurface after = builder.update(network, {2, 4});
  EXPECT_EQ(after.faces.faces.size(), 31u);
  EXPECT_GE(builder.faces_rebuilt(), 2u);
  EXPECT_LE(builder.faces_rebuilt(), 8u);  // the two halves and the faces beside them
  const MeshStats stats = mesh_stats(after.surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_LT(after.max_interpolation_error_mm, 1.5);
  // Near what a rebuild from nothing gives (the far faces did not relax again).
  EXPECT_NEAR(stats.volume, mesh_stats(surface_network(network, {2, 4}).surface).volume, 0.005 * stats.volume);
  // Beyond the faces the change reached and their neighbours (faces here are some 60 mm across) the
  // surface stays as it was: every point of the old one more than 120 mm from the new curve lies
  // within a nanometre of the new one (the curves' fit carries the control net a few rings beyond
  // the faces it refits, by less than that there; fitting afresh everywhere would move them by a
  // few tenths of a micrometre).
  const FaceBvh new_surface(after.surface);
  double far_moved = 0, near_moved = 0;
  for (auto v : before.surface.vertices()) {
    const glm::dvec3 p = to_glm(before.surface.point(v));
    const double moved = new_surface.closest_point(to_vec3(p))->distance;
    double& m = project_to_polyline(across, p).distance > 120 ? far_moved : near_moved;
    m = std::max(m, moved);
  }
  EXPECT_LT(far_moved, 1e-6);
  EXPECT_GT(near_moved, 0.5);  // and near it, it did change
}

// An L-shaped block: its top and bottom are hexagons with a reflex corner, and the mean of their
// sides' midpoints lies outside them, so one quad per side around a centre would fold over.
// Triquadrified (two quads each, cut from the reflex corner) the faces stay flat and the block
// keeps its drawn volume.
TEST(SketchSurface, NonConvexFacesAreTriquadrifiedWithoutFolding) {
  CurveNetwork network;
  const std::vector<glm::dvec2> outline{{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 80}, {0, 80}};
  const double height = 30;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const glm::dvec2 a = outline[i], b = outline[(i + 1) % outline.size()];
    for (double y : {0.0, height}) add_stroke(network, test::line_stroke({a.x, y, a.y}, {b.x, y, b.y}), true);
    add_stroke(network, test::line_stroke({a.x, 0, a.y}, {a.x, height, a.y}), true);
  }
  const SketchSurface s = surface_network(network, {3, 4});
  write_mesh(s.surface, test::output_dir("l_block") / "surface.obj");
  write_mesh(s.base, test::output_dir("l_block") / "base.obj");
  ASSERT_EQ(s.faces.faces.size(), 8u);
  const MeshStats stats = mesh_stats(s.surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_TRUE(stats.manifold);
  EXPECT_NEAR(stats.volume, (80.0 * 20 + 20.0 * 60) * height, 1e-6 * 80 * 80 * height);
  if (const auto crossing = find_self_intersection(s.surface)) {
    const auto centre = [&](int f) { return s.surface.calc_face_centroid(Mesh::FaceHandle(f)); };
    ADD_FAILURE() << "the surface crosses itself at " << centre(crossing->first) << " and " << centre(crossing->second);
  }
  // Every base face of the top and bottom faces the way its hexagon does.
  Mesh base = s.base;
  base.request_face_normals();
  base.update_face_normals();
  for (auto f : base.faces()) {
    Vec3 centre(0, 0, 0);
    int corners = 0;
    for (auto v : base.fv_range(f)) centre += base.point(v), ++corners;
    centre /= double(corners);
    const bool top = centre[1] > height - 1e-6, bottom = centre[1] < 1e-6;
    if (!top && !bottom) continue;
    EXPECT_GT(base.normal(f)[1] * (top ? 1 : -1), 0.99) << "a folded quad at " << centre;
  }
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// A rectangle of four strokes split by a fifth whose ends meet the long sides as a hand draws them:
// exactly, 2 mm past, 2 mm short; with tremor; the split drawn last or first.
TEST(SketchTJunctions, AStrokeEndingOnACurveSplitsItInOneNodeInAnyOrder) {
  const test::Tremor hand{0.6, 0.15, 3};
  const std::vector<std::pair<glm::dvec3, glm::dvec3>> splits = {
      {{50, 0, 0}, {50, 60, 0}}, {{50, -2, 0}, {50, 62, 0}}, {{50, 2, 0}, {50, 58, 0}}, {{48, -3, 0}, {53, 63, 0}}};
  for (std::size_t k = 0; k < splits.size(); ++k)
    for (bool split_first : {false, true}) {
      SCOPED_TRACE("split " + std::to_string(k) + (split_first ? ", drawn first" : ", drawn last"));
      std::vector<std::vector<glm::dvec3>> strokes = {
          test::line_stroke({0, 0, 0}, {100, 0, 0}, hand), test::line_stroke({100, 0, 0}, {100, 60, 0}, hand),
          test::line_stroke({100, 60, 0}, {0, 60, 0}, hand), test::line_stroke({0, 60, 0}, {0, 0, 0}, hand)};
      const auto split = test::line_stroke(splits[k].first, splits[k].second, hand);
      strokes.insert(split_first ? strokes.begin() : strokes.end(), split);
      CurveNetwork network;
      for (const auto& s : strokes) add_stroke(network, s, false);
      EXPECT_EQ(network.nodes().size(), 6u) << "four corners and the two T-junctions";
      EXPECT_EQ(network.curves().size(), 7u);
      const SketchSurface surface = surface_network(network);
      ASSERT_EQ(surface.faces.faces.size(), 2u) << "the two halves; the border is no face";
      for (const NetworkFace& f : surface.faces.faces) EXPECT_EQ(f.sides.size(), 4u);
      const MeshStats stats = mesh_stats(surface.surface);
      EXPECT_TRUE(stats.manifold);
      EXPECT_FALSE(stats.closed) << "an open sheet keeps its border";
      EXPECT_EQ(stats.boundary_loops, 1u);
      EXPECT_FALSE(find_self_intersection(surface.surface).has_value());
      EXPECT_LT(surface.max_interpolation_error_mm, 1.5);
    }
}

TEST(SketchTJunctions, AGridOfStrokesIsAnOpenSheetOfItsCells) {
  // Three by two cells: the outline's four strokes and three crossing lines, each ending on the outline.
  CurveNetwork network;
  const test::Tremor hand{0.5, 0.1, 9};
  for (const auto& [a, b] : std::vector<std::pair<glm::dvec3, glm::dvec3>>{
           {{0, 0, 0}, {150, 0, 0}}, {{150, 0, 0}, {150, 80, 0}}, {{150, 80, 0}, {0, 80, 0}}, {{0, 80, 0}, {0, 0, 0}},
           {{50, -2, 0}, {50, 82, 0}}, {{100, 82, 0}, {100, -2, 0}}, {{-2, 40, 0}, {152, 40, 0}}})
    add_stroke(network, test::line_stroke(a, b, hand), false);
  EXPECT_EQ(network.nodes().size(), 12u);
  const SketchSurface surface = surface_network(network);
  EXPECT_EQ(surface.faces.faces.size(), 6u);
  const MeshStats stats = mesh_stats(surface.surface);
  EXPECT_FALSE(stats.closed);
  EXPECT_EQ(stats.boundary_loops, 1u);
  EXPECT_FALSE(find_self_intersection(surface.surface).has_value());
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

TEST(SurfaceDefects, TwoSidedFacesCrossingsAndMissedCurvesAreNamedWithTheirPlace) {
  // A lens: two arcs between the same two nodes, one face of two sides.
  CurveNetwork lens;
  std::vector<glm::dvec3> upper, lower;
  for (int i = 0; i <= 50; ++i) {
    const double x = 2.0 * i, bulge = 20 * std::sin(M_PI * i / 50);
    upper.push_back({x, bulge, 0});
    lower.push_back({x, -bulge, 0});
  }
  add_exact_curve(lens, upper, false, 8);
  add_exact_curve(lens, lower, false, 8);
  const SketchSurface surface = surface_network(lens);
  std::vector<SurfaceDefect> defects = surface_defects(lens, surface);
  ASSERT_FALSE(defects.empty());
  EXPECT_EQ(defects.front().what, "2-sided face");
  EXPECT_NEAR(std::min(glm::length(defects.front().where), glm::length(defects.front().where - glm::dvec3(100, 0, 0))), 0, 1e-9)
      << "at one of its corners";
  EXPECT_NE(describe_defects(defects).find("2-sided face at ("), std::string::npos) << describe_defects(defects);
  // The box is sound; asked to meet its curves to a micrometre it is not.
  CurveNetwork box;
  for (const auto& stroke : test::box_edges({0, 0, 0}, {100, 80, 60})) add_stroke(box, stroke, true);
  const SketchSurface box_surface = surface_network(box);
  EXPECT_TRUE(surface_defects(box, box_surface).empty()) << describe_defects(surface_defects(box, box_surface));
  defects = surface_defects(box, box_surface, 0.001);
  ASSERT_EQ(defects.size(), 1u);
  EXPECT_EQ(defects.front().what.rfind("curve missed by", 0), 0u) << defects.front().what;
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// A globe drawn as a hand closes loops: every ring starts on a meridian and runs 4 mm past its
// start, so its seam lies on a crossing and overlaps itself. Twelve meridians are 21 mm apart at
// the first ring and meet within 3 mm near the poles, closer than the snap: each crossing is still
// one node, and a meridian drawn pole to pole beside the last is a curve of its own.
TEST(SketchGlobes, MeridiansAndRingsCloserThanTheSnapKeepANodeAtEveryCrossing) {
  for (const auto& [meridians, rings] : {std::pair{6, 4}, std::pair{12, 10}}) {
    SCOPED_TRACE(std::to_string(meridians) + " meridians, " + std::to_string(rings) + " rings");
    const double r = 80;
    CurveNetwork network;
    for (int m = 0; m < meridians; ++m) {
      const double a = 2 * M_PI * m / meridians;
      add_stroke(network, test::arc_stroke({0, 0, 0}, {0, -1, 0}, {std::cos(a), 0, std::sin(a)}, r, 0, M_PI), false);
    }
    for (int k = 1; k <= rings; ++k) {
      const double lat = -M_PI / 2 + M_PI * k / (rings + 1), ring = r * std::cos(lat);
      add_stroke(network, test::arc_stroke({0, r * std::sin(lat), 0}, {1, 0, 0}, {0, 0, 1}, ring, 0, 2 * M_PI + 4 / ring), false);
    }
    EXPECT_EQ(network.nodes().size(), std::size_t(meridians * rings + 2));
    EXPECT_EQ(network.curves().size(), std::size_t(meridians * (rings + 1) + rings * meridians));
    const SketchSurface surface = surface_network(network);
    const auto sides = [&] {
      std::map<std::size_t, int> out;
      for (const NetworkFace& f : surface.faces.faces) ++out[f.sides.size()];
      return out;
    }();
    EXPECT_EQ(sides, (std::map<std::size_t, int>{{3, 2 * meridians}, {4, meridians * (rings - 1)}}));
    const MeshStats stats = mesh_stats(surface.surface);
    EXPECT_TRUE(stats.closed);
    EXPECT_TRUE(stats.manifold);
    EXPECT_GT(signed_volume(surface.surface), 0.9 * 4.0 / 3.0 * M_PI * r * r * r) << "the outside out, and round";
    EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));
  }
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// A soap bar (|x/60|^4 + |y/40|^4 + |z/25|^4 = 1) drawn as its sections in the three axis planes and
// two rings at z = -16 and 16: a smooth shape whose faces 0.6 mm apart turn by a degree or two.
// Across its smooth curves the surface must not ridge: moving only the curves' control points gave
// 35 degrees at level 3 (along the equator, where the bar is widest); carrying the control net
// beside them, fading from the curve, 18; carried in full beside the curve and fading beyond (by
// half near the nodes), 7.3. Issue 30 asks for a few degrees: this holds the ground gained.
TEST(SketchSmoothness, ASoapBarRidgesLessAlongItsSmoothCurves) {
  auto on_bar = [](const glm::dvec3& d) {
    return d * std::pow(std::pow(std::abs(d.x / 60), 4) + std::pow(std::abs(d.y / 40), 4) + std::pow(std::abs(d.z / 25), 4), -0.25);
  };
  auto loop = [&](const glm::dvec3& u, const glm::dvec3& v, double scale, double z) {
    std::vector<glm::dvec3> out;
    for (int i = 0; i <= 400; ++i) {
      const double t = 2 * M_PI * i / 400 + 0.05;
      const glm::dvec3 p = on_bar(std::cos(t) * u + std::sin(t) * v);
      out.push_back(scale == 1 ? p : glm::dvec3(p.x * scale, p.y * scale, z));
    }
    return out;
  };
  CurveNetwork network;
  add_stroke(network, loop({1, 0, 0}, {0, 0, 1}, 1, 0), false);
  add_stroke(network, loop({0, 1, 0}, {0, 0, 1}, 1, 0), false);
  add_stroke(network, loop({1, 0, 0}, {0, 1, 0}, 1, 0), false);
  for (const double z : {-16.0, 16.0}) add_stroke(network, loop({1, 0, 0}, {0, 1, 0}, std::pow(1 - std::pow(16.0 / 25, 4), 0.25), z), false);
  const SketchSurface surface = surface_network(network);
  ASSERT_EQ(surface.faces.faces.size(), 16u);
  std::map<std::pair<int, int>, bool> on_curve;
  for (const auto& e : surface.curve_edges) on_curve[{std::min(e.a, e.b), std::max(e.a, e.b)}] = true;
  const Mesh& mesh = surface.surface;
  double across_curves = 0;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
    if (!on_curve.count({std::min(a, b), std::max(a, b)})) continue;
    bool near_node = false;  // where three or four curves meet no smooth surface passes all at once
    for (const glm::dvec3& n : network.nodes()) near_node = near_node || glm::length(to_glm(mesh.point(mesh.from_vertex_handle(h))) - n) < 6;
    if (near_node) continue;
    const Vec3 na = mesh.calc_face_normal(mesh.face_handle(h)), nb = mesh.calc_face_normal(mesh.opposite_face_handle(h));
    across_curves = std::max(across_curves, std::acos(std::clamp(OpenMesh::dot(na, nb) / (na.norm() * nb.norm()), -1.0, 1.0)) * 180 / M_PI);
  }
  std::cout << "  largest bend across a smooth curve: " << across_curves << " degrees\n";
  EXPECT_LT(across_curves, 10);
  EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// A stroke that crosses itself meets itself in a node: a five-pointed star drawn in one go is a
// pentagon and five triangles (each tip gets a node of its own, so no face has two sides); a figure
// eight, two sheets that touch at one point, is refused in one line.
TEST(SketchSelfCrossing, AStarDrawnInOneGoIsAPentagonAndFiveTriangles) {
  std::vector<glm::dvec3> star;
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 30; ++i) {
      const double a = 4 * M_PI * k / 5, b = 4 * M_PI * (k + 1) / 5, t = i / 30.0;
      star.push_back(60.0 * glm::dvec3((1 - t) * std::cos(a) + t * std::cos(b), (1 - t) * std::sin(a) + t * std::sin(b), 0));
    }
  star.push_back(star.front());
  CurveNetwork network;
  add_stroke(network, test::drawn(star, {0.4, 0.1, 5}), false);
  EXPECT_EQ(network.nodes().size(), 10u) << "five crossings and five tips";
  const SketchSurface surface = surface_network(network);
  std::map<std::size_t, int> sides;
  for (const NetworkFace& f : surface.faces.faces) ++sides[f.sides.size()];
  EXPECT_EQ(sides, (std::map<std::size_t, int>{{3, 5}, {5, 1}}));
  const MeshStats stats = mesh_stats(surface.surface);
  EXPECT_EQ(stats.boundary_loops, 1u);
  EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));

  CurveNetwork eight;
  std::vector<glm::dvec3> lemniscate;
  for (int i = 0; i <= 300; ++i) {
    const double t = 2 * M_PI * i / 300, d = 1 + std::sin(t) * std::sin(t);
    lemniscate.push_back({60 * std::cos(t) / d, 60 * std::sin(t) * std::cos(t) / d, 0});
  }
  add_stroke(eight, lemniscate, false);
  EXPECT_THROW(surface_network(eight), InputError);
}

}  // namespace
}  // namespace airclay
