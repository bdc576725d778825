// The curve network (modelling/sketch): strokes snapped and joined at crossings, oversketching,
// deletion, the faces found from the rotation system, the file read back identically.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/network_faces.hpp"
#include "modelling/sketch/network_file.hpp"
#include "modelling/sketch/network_tools.hpp"
#include "modelling/sketch/polyline.hpp"
#include "modelling/sketch/rotation_system.hpp"
#include "sketch_strokes.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

using test::box_edges;
using test::line_stroke;

CurveNetwork box_network(bool sharp, const test::Tremor& tremor = {}) {
  CurveNetwork network;
  for (const auto& stroke : box_edges({0, 0, 0}, {100, 80, 60}, tremor)) add_stroke(network, stroke, sharp);
  return network;
}

std::map<std::size_t, int> side_counts(const NetworkFaces& faces) {
  std::map<std::size_t, int> out;
  for (const NetworkFace& f : faces.faces) ++out[f.sides.size()];
  return out;
}

TEST(CurveNetwork, TwelveBoxEdgesDrawnPastTheirCornersSnapIntoEightNodesAndSixQuadFaces) {
  const CurveNetwork network = box_network(true);
  EXPECT_EQ(network.nodes().size(), 8u);
  EXPECT_EQ(network.curves().size(), 12u);
  for (const glm::dvec3& n : network.nodes())
    for (int k = 0; k < 3; ++k) {
      const double lo = 0, hi = k == 0 ? 100 : k == 1 ? 80 : 60;
      EXPECT_LT(std::min(std::abs(n[k] - lo), std::abs(n[k] - hi)), 3.01) << "a node strays from its corner";
    }
  const NetworkFaces faces = find_faces(network);
  EXPECT_EQ(faces.faces.size(), 6u);
  EXPECT_EQ(side_counts(faces), (std::map<std::size_t, int>{{4, 6}}));
  EXPECT_TRUE(faces.dangling.empty());
  // Outward normals at the corners.
  for (std::size_t n = 0; n < network.nodes().size(); ++n)
    EXPECT_GT(glm::dot(faces.node_normals[n], network.nodes()[n] - glm::dvec3(50, 40, 30)), 0) << n;
}

TEST(CurveNetwork, CrossingStrokesMeetAtANodeAndAnEndSnapsOntoACurve) {
  CurveNetwork network;
  add_stroke(network, line_stroke({0, 0, 0}, {100, 0, 0}), false);
  add_stroke(network, line_stroke({50, -50, 3}, {50, 50, 3}), false);  // passes 3 mm above
  EXPECT_EQ(network.nodes().size(), 5u);
  EXPECT_EQ(network.curves().size(), 4u);
  // The crossing node is halfway between the two, whichever was drawn first.
  for (bool swapped : {false, true}) {
    CurveNetwork crossing;
    add_stroke(crossing, swapped ? line_stroke({50, -50, 3}, {50, 50, 3}) : line_stroke({0, 0, 0}, {100, 0, 0}), false);
    add_stroke(crossing, swapped ? line_stroke({0, 0, 0}, {100, 0, 0}) : line_stroke({50, -50, 3}, {50, 50, 3}), false);
    bool found = false;
    for (const glm::dvec3& n : crossing.nodes()) found = found || glm::length(n - glm::dvec3(50, 0, 1.5)) < 0.1;
    EXPECT_TRUE(found) << (swapped ? "the second line drawn first" : "the first line drawn first");
  }
  // A T: a stroke ending 5 mm short of the first curve at x = 20.
  add_stroke(network, line_stroke({20, 60, 0}, {20, 5, 0}), false);
  EXPECT_EQ(network.nodes().size(), 7u);
  EXPECT_EQ(network.curves().size(), 6u);
}

TEST(CurveNetwork, OversketchingRedrawsThePartOfACurveBetweenTheStrokesEnds) {
  CurveNetwork network;
  add_stroke(network, line_stroke({0, 0, 0}, {200, 0, 0}), false);
  // Redraw the middle with a 10 mm bump.
  std::vector<glm::dvec3> bump;
  for (int i = 0; i <= 100; ++i) bump.push_back({50 + i, 10 * std::sin(M_PI * i / 100.0), 0});
  const StrokeEdit edit = add_stroke(network, bump, false);
  EXPECT_EQ(edit.redrawn, 0);
  EXPECT_EQ(edit.added, 0);
  ASSERT_EQ(network.curves().size(), 1u);
  const auto& points = network.curve(0).points;
  EXPECT_LT(project_to_polyline(points, {100, 10, 0}).distance, 0.5);
  EXPECT_LT(project_to_polyline(points, {20, 0, 0}).distance, 1e-9);
  EXPECT_LT(glm::length(points.front() - glm::dvec3(0, 0, 0)), 1e-9) << "the start kept (to the fit's rounding)";
}

TEST(CurveNetwork, DeletingACurveDissolvesTheNodesItLeavesBetweenTwoCurves) {
  CurveNetwork network;
  add_stroke(network, line_stroke({0, 0, 0}, {100, 0, 0}), true);
  add_stroke(network, line_stroke({50, -50, 0}, {50, 50, 0}), false);
  ASSERT_EQ(network.curves().size(), 4u);
  // Delete one half of the second stroke: the crossing becomes a T, nothing dissolves.
  int vertical = -1;
  for (std::size_t c = 0; c < network.curves().size(); ++c)
    if (network.curve(int(c)).points.back().y > 40) vertical = int(c);
  ASSERT_GE(vertical, 0);
  delete_curve(network, vertical);
  EXPECT_EQ(network.curves().size(), 3u);
  // Delete the other half: the first stroke is one sharp curve again.
  vertical = -1;
  for (std::size_t c = 0; c < network.curves().size(); ++c)
    if (std::abs(network.curve(int(c)).points.front().x - 50) < 1 && std::abs(network.curve(int(c)).points.back().x - 50) < 1) vertical = int(c);
  ASSERT_GE(vertical, 0);
  delete_curve(network, vertical);
  ASSERT_EQ(network.curves().size(), 1u);
  EXPECT_EQ(network.nodes().size(), 2u);
  EXPECT_TRUE(network.curve(0).sharp);
  EXPECT_NEAR(network.length(0), 100, 0.1);
}

TEST(CurveNetwork, MirroredHalfRingsCloseIntoRingsAndCurvesOnThePlaneAreNotDoubled) {
  CurveNetwork network;
  network.set_symmetry(SymmetryPlane{{0, 0, 0}, {1, 0, 0}});
  // Half a ring on x >= 0, and a line in the plane x = 0.
  add_stroke(network, test::arc_stroke({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 50, 0, M_PI), false);
  EXPECT_EQ(network.curves().size(), 2u);  // the half and its mirror, joined at both ends
  EXPECT_EQ(network.nodes().size(), 2u);
  add_stroke(network, line_stroke({0, -50, 50}, {0, 50, 50}), false);
  EXPECT_EQ(network.nodes().size(), 4u);
}

TEST(CurveNetwork, AClosedStrokeBecomesALoopOfFourCurves) {
  CurveNetwork network;
  add_stroke(network, test::arc_stroke({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 40, 0, 2 * M_PI), false);
  EXPECT_EQ(network.curves().size(), 4u);
  const NetworkFaces faces = find_faces(network);
  ASSERT_EQ(faces.faces.size(), 1u);  // both sides of an open patch are one face
  EXPECT_EQ(faces.faces[0].sides.size(), 4u);
}

TEST(CurveNetwork, TheFileIsReadBackIdentically) {
  CurveNetwork network = box_network(false, {0.5, 0.1, 4});
  network.set_sharp(3, true);
  network.set_symmetry(SymmetryPlane{{50, 0, 0}, {1, 0, 0}});
  network.set_flipped(true);
  network.add_hole(find_faces(network).faces[2].curve_set());
  const std::string text = curve_network_json(network);
  const CurveNetwork back = parse_curve_network(text, "test");
  EXPECT_TRUE(back == network);
  EXPECT_EQ(curve_network_json(back), text);
  EXPECT_EQ(find_faces(back).faces.size(), 5u);
}

TEST(CurveNetwork, MalformedFilesAreRefusedWithTheirPlace) {
  auto message = [](const std::string& text) {
    try {
      parse_curve_network(text, "f.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("{").rfind("f.json: ", 0), 0u);
  EXPECT_NE(message(R"({"curves": [{"points": [[0,0,0]]}]})").find("curves[0]"), std::string::npos);
  EXPECT_NE(message(R"({"curves": [{"points": [[0,0,0],[1,"a",0]]}]})").find("not a number"), std::string::npos);
  EXPECT_NE(message(R"({"strokes": [{"points": [[0,0,0],[0,0,0]]}]})"), "accepted");  // one distinct point
  EXPECT_NE(message(R"({"version": 2})").find("version"), std::string::npos);
  EXPECT_NE(message(R"({"holes": [[5]]})").find("hole"), std::string::npos);
  EXPECT_NE(message(R"({"nodes": [[0,0,0]], "curves": [{"nodes": [0, 3], "points": [[0,0,0],[1,0,0]]}]})").find("node"), std::string::npos);
}

TEST(SketchTools, AHoleDrawnOnABoxFaceBecomesALoopOfFourWithFourQuadsAroundIt) {
  CurveNetwork network = box_network(true);
  const std::size_t curves = network.curves().size();
  const std::vector<int> loop = cut_hole(network, test::arc_stroke({50, 80, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI));
  EXPECT_EQ(loop.size(), 4u);
  EXPECT_EQ(network.curves().size(), curves + 8);  // the loop's arcs and the bridges to the corners
  ASSERT_EQ(network.holes().size(), 1u);
  const NetworkFaces faces = find_faces(network);
  EXPECT_EQ(faces.faces.size(), 5u + 4);
  EXPECT_EQ(faces.holes.size(), 1u);
  // The loop lies on the top face.
  for (int c : loop)
    for (const glm::dvec3& p : network.curve(c).points) EXPECT_NEAR(p.y, 80, 3.5);
  // Laid on a surface the caller holds (level 3, as the window's tool has it): the same hole.
  CurveNetwork again = box_network(true);
  const SketchSurface held = surface_network(again, {3, 4});
  cut_hole(again, test::arc_stroke({50, 80, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI), {}, &held);
  EXPECT_EQ(again.curves().size(), network.curves().size());
  EXPECT_EQ(find_faces(again).faces.size(), 5u + 4);
}

TEST(SketchTools, SkinningAHoleToADrawnRingMakesATowerWithACap) {
  CurveNetwork network = box_network(false);
  cut_hole(network, test::arc_stroke({50, 80, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI));
  add_stroke(network, test::arc_stroke({50, 130, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI), false);
  const std::vector<int> tube = skin_loops(network, cycle_near(network, {50, 82, 30}), cycle_near(network, {50, 130, 30}));
  EXPECT_EQ(tube.size(), 4u);
  const NetworkFaces faces = find_faces(network);
  EXPECT_EQ(faces.faces.size(), 5u + 4 + 4 + 1);
  for (int c : tube) EXPECT_GT(network.length(c), 35.0);  // from the bulging top up to the ring
}

TEST(SketchTools, BadHolesAndSkinsAreRefused) {
  CurveNetwork network = box_network(true);
  EXPECT_THROW(cut_hole(network, test::line_stroke({20, 80, 20}, {80, 80, 20})), InputError);  // not closed
  EXPECT_THROW(cut_hole(network, test::arc_stroke({50, 200, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI)), InputError);  // off
  // Across the top face's border.
  EXPECT_THROW(cut_hole(network, test::arc_stroke({0, 80, 30}, {1, 0, 0}, {0, 0, 1}, 15, 0, 2 * M_PI)), InputError);
  const NetworkFace top = cycle_near(network, {50, 80, 30});
  EXPECT_THROW(skin_loops(network, top, top), InputError);
  const std::string before = curve_network_json(network);
  EXPECT_EQ(curve_network_json(network), before);
}

// A box with two holes in its top and a tube between them, as the sketch tool made it once (the
// surface it laid the second hole on a little different from the usual): the tube's nodes were
// ordered wrong together and the search stopped at 14 faces, two of them eight-sided (genus 2).
// Skinning's axes at the loops' nodes look outwards and are now trusted with their sign.
TEST(SketchTools, SkinnedLoopsKeepTheirOrderWhateverTheSurfaceTheHolesWereLaidOn) {
  const CurveNetwork network = read_curve_network(test::test_data("sketch_two_holes_skinned.json"));
  ASSERT_EQ(network.holes().size(), 2u);
  const NetworkFaces faces = find_faces(network);
  EXPECT_EQ(faces.faces.size(), 16u);
  for (const NetworkFace& f : faces.faces) EXPECT_EQ(f.sides.size(), 4u);
  const MeshStats stats = mesh_stats(surface_network(network, {2, 4}).surface);
  EXPECT_TRUE(stats.closed);
  EXPECT_EQ(stats.genus, 1);
}

// The face search scores a trial by the faces through the nodes it changes: their score moves by
// exactly as much as the whole embedding's, whatever order is tried.
TEST(FaceSearch, TheFacesThroughChangedNodesScoreTheChangeOfTheWhole) {
  CurveNetwork network;
  for (const auto& stroke : test::globe_strokes(80, 6, 4)) add_stroke(network, stroke, false);
  add_stroke(network, line_stroke({-100, 10, 30}, {100, 10, 30}), false);  // through the globe: faces change shape
  RotationSystem rotation(network, std::vector<char>(network.curves().size(), 1));
  std::mt19937 rng(5);
  int tried = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<int> nodes{int(rng() % rotation.ends().size()), int(rng() % rotation.ends().size())};
    const long whole_before = embedding_score(rotation.trace()), local_before = embedding_score(rotation.trace_through(nodes));
    for (int n : nodes) std::shuffle(rotation.ends()[std::size_t(n)].begin(), rotation.ends()[std::size_t(n)].end(), rng);
    const long whole_after = embedding_score(rotation.trace()), local_after = embedding_score(rotation.trace_through(nodes));
    EXPECT_EQ(whole_after - whole_before, local_after - local_before) << "trial " << trial;
    tried += whole_after != whole_before;
  }
  EXPECT_GT(tried, 50);  // most shuffles change the score: the check is not of zero against zero
}

// A thousand scribbled strokes make thousands of curves whose faces cannot be untangled: the
// search stops at its work limit (about a second) and says so, where it once ran for minutes.
TEST(FaceSearch, AThousandScribblesAreRefusedAtTheWorkLimit) {
  CurveNetwork network;
  for (const auto& stroke : test::scribble_strokes(1000, 3)) add_stroke(network, stroke, false);
  ASSERT_GT(network.curves().size(), 1000u);
  RotationSystem rotation(network, std::vector<char>(network.curves().size(), 1));
  rotation.set_step_limit(1'000'000);
  bool stopped = false;
  search_embedding(rotation, &stopped);
  EXPECT_TRUE(stopped);
  EXPECT_LT(rotation.steps(), 1'000'000 + 4 * long(network.curves().size()) * 10);  // a few whole traces past it at most
  try {
    find_faces(network);
    ADD_FAILURE() << "the scribble's faces were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cross too often"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// What a drawing order may not change: the nodes (each within 2 mm of its place in the first order:
// a node is the mean of the ends and crossings that made it, the ends drawn up to 3 mm off), the
// curves between them and the faces' sides.
struct NetworkShape {
  std::vector<glm::dvec3> nodes;
  std::map<std::size_t, int> face_sides;
  std::size_t curves = 0;
};

NetworkShape drawn_in_order(const std::vector<std::vector<glm::dvec3>>& strokes) {
  CurveNetwork network;
  for (const auto& s : strokes) add_stroke(network, s, false);
  return {network.nodes(), side_counts(find_faces(network)), network.curves().size()};
}

void expect_same_shape(const NetworkShape& a, const NetworkShape& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.curves, b.curves);
  EXPECT_EQ(a.face_sides, b.face_sides);
  for (const glm::dvec3& p : a.nodes) {
    double nearest = 1e9;
    for (const glm::dvec3& q : b.nodes) nearest = std::min(nearest, glm::length(p - q));
    EXPECT_LT(nearest, 2.0) << "no node near (" << p.x << ", " << p.y << ", " << p.z << ")";
  }
}

// Each order also draws some strokes backwards.
std::vector<std::vector<glm::dvec3>> shuffled(std::vector<std::vector<glm::dvec3>> strokes, std::mt19937& rng) {
  std::shuffle(strokes.begin(), strokes.end(), rng);
  for (auto& s : strokes)
    if (rng() % 2) std::reverse(s.begin(), s.end());
  return strokes;
}

TEST(DrawingOrder, ARectangleSplitTwiceGivesOneNetworkInEveryOrder) {
  // The outline and two splits, one ending short of the outline and one past it: all 720 orders,
  // some strokes drawn backwards.
  const test::Tremor hand{0.6, 0.15, 3};
  std::vector<std::vector<glm::dvec3>> strokes = {
      line_stroke({0, 0, 0}, {100, 0, 0}, hand),    line_stroke({100, 0, 0}, {100, 60, 0}, hand),
      line_stroke({100, 60, 0}, {0, 60, 0}, hand),  line_stroke({0, 60, 0}, {0, 0, 0}, hand),
      line_stroke({35, 2, 0}, {35, 62, 0}, hand), line_stroke({-3, 30, 0}, {35, 30, 0}, hand)};
  std::vector<int> order = {0, 1, 2, 3, 4, 5};
  const NetworkShape first = drawn_in_order(strokes);
  EXPECT_EQ(first.nodes.size(), 8u);
  EXPECT_EQ(first.face_sides, (std::map<std::size_t, int>{{4, 2}, {5, 1}}));
  int orders = 0;
  while (std::next_permutation(order.begin(), order.end())) {
    std::vector<std::vector<glm::dvec3>> reordered;
    ++orders;
    for (int i : order) reordered.push_back(strokes[std::size_t(i)]);
    for (std::size_t i = 0; i < reordered.size(); ++i)  // some backwards too
      if ((orders >> i) & 1) std::reverse(reordered[i].begin(), reordered[i].end());
    SCOPED_TRACE("order " + std::to_string(orders));
    expect_same_shape(first, drawn_in_order(reordered));
    if (HasFailure()) break;
  }
}

// Loops drawn before the curves that cross them, or after: the nodes are where curves meet them.
TEST(DrawingOrder, LoopsGetNodesOnlyWhereCurvesMeetThemInAnyOrder) {
  const test::Tremor hand{0.6, 0.15, 3};
  // A box with a section round its middle drawn as one closed stroke with corners.
  std::vector<std::vector<glm::dvec3>> box = box_edges({0, 0, 0}, {100, 80, 60}, hand);
  std::vector<glm::dvec3> section;
  for (const auto& [a, b] : std::vector<std::pair<glm::dvec3, glm::dvec3>>{
           {{50, 0, 0}, {50, 80, 0}}, {{50, 80, 0}, {50, 80, 60}}, {{50, 80, 60}, {50, 0, 60}}, {{50, 0, 60}, {50, 0, 3}}}) {
    const auto side = line_stroke(a, b, hand);
    section.insert(section.end(), side.begin(), side.end());
  }
  box.push_back(section);
  const struct {
    const char* name;
    std::vector<std::vector<glm::dvec3>> strokes;
    std::size_t nodes;
    std::map<std::size_t, int> face_sides;
  } shapes[] = {
      {"box with a section", box, 12, {{4, 10}}},
      {"box with a section and a ring beside it", [&] {
         auto strokes = box;  // the ring first: its free nodes are the network's first
         strokes.insert(strokes.begin(), test::arc_stroke({250, 40, 30}, {1, 0, 0}, {0, 1, 0}, 30, 0, 2 * M_PI, hand));
         return strokes;
       }(), 16, {{4, 11}}},
      {"torus, 8 by 4", test::torus_strokes(60, 20, 8, 4, hand), 32, {{4, 32}}},
      {"globe, 6 by 4", [&] {
         auto strokes = test::globe_strokes(80, 6, 4);
         for (auto& s : strokes) s = test::drawn(s, hand);
         return strokes;
       }(), 26, {{3, 12}, {4, 18}}},
  };
  std::mt19937 rng(11);
  for (const auto& shape : shapes) {
    SCOPED_TRACE(shape.name);
    const NetworkShape first = drawn_in_order(shape.strokes);
    EXPECT_EQ(first.nodes.size(), shape.nodes);
    EXPECT_EQ(first.face_sides, shape.face_sides);
    for (int k = 0; k < 12; ++k) {
      SCOPED_TRACE("random order " + std::to_string(k));
      expect_same_shape(first, drawn_in_order(shuffled(shape.strokes, rng)));
    }
  }
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// The same network with its nodes and curves numbered otherwise (holes and node axes following).
CurveNetwork renumbered(const CurveNetwork& network, std::mt19937& rng) {
  std::vector<int> nodes(network.nodes().size()), curves(network.curves().size());
  std::iota(nodes.begin(), nodes.end(), 0);
  std::iota(curves.begin(), curves.end(), 0);
  std::shuffle(nodes.begin(), nodes.end(), rng);
  std::shuffle(curves.begin(), curves.end(), rng);
  std::vector<int> node_to(nodes.size()), curve_to(curves.size());
  CurveNetwork out;
  for (int old : nodes) {
    node_to[std::size_t(old)] = out.add_node(network.nodes()[std::size_t(old)]);
    out.set_node_axis(node_to[std::size_t(old)], network.node_axis(old));
  }
  for (int old : curves) {
    const NetworkCurve& c = network.curve(old);
    curve_to[std::size_t(old)] = out.add_curve(node_to[std::size_t(c.from)], node_to[std::size_t(c.to)], c.points, c.sharp);
  }
  for (std::vector<int> hole : network.holes()) {
    for (int& c : hole) c = curve_to[std::size_t(c)];
    std::sort(hole.begin(), hole.end());
    out.add_hole(hole);
  }
  out.set_symmetry(network.symmetry());
  out.set_flipped(network.flipped());
  return out;
}

// The faces are a function of the network, not of the order its nodes and curves were made in:
// the gallery's networks and a box with three holes, two of them skinned, each renumbered 20 times.
TEST(FaceSearch, TheFacesDoNotDependOnHowNodesAndCurvesAreNumbered) {
  std::vector<std::pair<std::string, CurveNetwork>> networks;
  for (const char* name : {"box-round", "l-block", "submarine", "truncated-cube", "vase-handle", "vase-symmetry"})
    networks.emplace_back(name, read_curve_network(test::asset(std::string("sketch/") + name + ".json")));
  CurveNetwork holes = box_network(false);
  for (double x : {20.0, 50.0, 80.0}) cut_hole(holes, test::arc_stroke({x, 80, 30}, {1, 0, 0}, {0, 0, 1}, 7, 0, 2 * M_PI));
  skin_loops(holes, cycle_near(holes, {20, 80, 30}), cycle_near(holes, {80, 80, 30}), {});
  networks.emplace_back("box with three holes, two skinned", holes);
  std::mt19937 rng(21);
  for (const auto& [name, network] : networks) {
    SCOPED_TRACE(name);
    const NetworkFaces first = find_faces(network);
    // Each face by its corners' places, sorted.
    auto places = [](const CurveNetwork& n, const NetworkFaces& faces) {
      std::multiset<std::vector<std::array<double, 3>>> out;
      for (const NetworkFace& f : faces.faces) {
        std::vector<std::array<double, 3>> p;
        for (int c : f.corners) p.push_back({n.nodes()[std::size_t(c)].x, n.nodes()[std::size_t(c)].y, n.nodes()[std::size_t(c)].z});
        std::sort(p.begin(), p.end());
        out.insert(p);
      }
      return out;
    };
    const auto expected = places(network, first);
    for (int k = 0; k < 20; ++k) {
      const CurveNetwork other = renumbered(network, rng);
      const NetworkFaces faces = find_faces(other);
      EXPECT_EQ(faces.holes.size(), first.holes.size());
      EXPECT_TRUE(places(other, faces) == expected) << "renumbering " << k << " found other faces";
    }
  }
}

}  // namespace
}  // namespace airclay
