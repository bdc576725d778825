// Networks drawn as a hand draws them, from shapes whose truth is known: a globe, a torus, a box
// with sections drawn as closed strokes, a house with gables, a curved open sheet of T-junctions,
// and a car's body drawn in half with the symmetry plane on.
// Every stroke wobbles (0.6 mm) and is noisy (0.15 mm a sample); straight edges end up to 3 mm
// short of or past their corners; each network is drawn in three orders (as listed, backwards with
// every stroke reversed, shuffled). Each must come out as the faces meant, closed (or open with
// one border) with the genus meant, not crossing itself, and near the shape drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <random>

#include "core/bvh.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/self_intersection.hpp"
#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/network_tools.hpp"
#include "modelling/sketch/surface_defects.hpp"
#include "sketch_strokes.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

using Strokes = std::vector<std::vector<glm::dvec3>>;

struct HandDrawn {
  std::string name;
  Strokes strokes;
  bool sharp = false;
  std::map<std::size_t, int> face_sides;  // sides -> faces
  bool closed = true;
  long genus = 0;
  // Distance of a point from the shape drawn, and how far the surface may stray from it (none for
  // a shape known only by its curves: its box is held to the drawn strokes' instead).
  std::function<double(const glm::dvec3&)> distance;
  double within_mm;
  std::optional<SymmetryPlane> symmetry = std::nullopt;
};

// A straight edge from p to q drawn as a hand does: each end up to 3 mm short or past.
std::vector<glm::dvec3> edge(const glm::dvec3& p, const glm::dvec3& q, std::mt19937& rng, const test::Tremor& tremor) {
  std::uniform_real_distribution<double> miss(-3.0, 3.0);
  const glm::dvec3 d = glm::normalize(q - p);
  return test::line_stroke(p - d * miss(rng), q + d * miss(rng), tremor);
}

test::Tremor hand(unsigned seed) { return {0.6, 0.15, seed}; }

HandDrawn globe() {
  Strokes strokes;
  unsigned seed = 100;
  for (const auto& s : test::globe_strokes(80, 8, 7)) strokes.push_back(test::drawn(s, hand(++seed)));
  return {"globe, 8 meridians and 7 rings", strokes, false, {{3, 16}, {4, 48}}, true, 0,
          [](const glm::dvec3& p) { return std::abs(glm::length(p) - 80); }, 2.5};
}

HandDrawn torus() {
  return {"torus, 8 by 4", test::torus_strokes(60, 20, 8, 4, hand(7)), false, {{4, 32}}, true, 1,
          [](const glm::dvec3& p) { return std::abs(glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.z)) - 60, p.y)) - 20); }, 2.0};
}

Mesh polyhedron(const std::vector<glm::dvec3>& corners, const std::vector<std::vector<int>>& faces) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v;
  for (const glm::dvec3& p : corners) v.push_back(mesh.add_vertex(to_vec3(p)));
  for (const auto& face : faces) {
    std::vector<Mesh::VertexHandle> f;
    for (int i : face) f.push_back(v[std::size_t(i)]);
    mesh.add_face(f);
  }
  return mesh;
}

std::function<double(const glm::dvec3&)> distance_from(Mesh mesh) {
  auto bvh = std::make_shared<FaceBvh>(mesh);
  auto kept = std::make_shared<Mesh>(std::move(mesh));  // the tree refers to it
  return [bvh, kept](const glm::dvec3& p) { return bvh->closest_point(to_vec3(p))->distance; };
}

// A box 120 x 80 x 60 with two sections round it at x = 40 and 80, each drawn as one closed
// stroke with four corners (the first before the box's edges, the second after).
HandDrawn box_with_sections() {
  const glm::dvec3 hi(120, 80, 60);
  auto section = [&](double x, unsigned seed) {
    std::vector<glm::dvec3> loop;
    const glm::dvec3 corners[] = {{x, 0, 0}, {x, hi.y, 0}, {x, hi.y, hi.z}, {x, 0, hi.z}, {x, 0, 3}};
    for (int k = 0; k < 4; ++k) {
      const auto side = test::line_stroke(corners[k], corners[k + 1], hand(seed + unsigned(k)));
      loop.insert(loop.end(), side.begin() + (loop.empty() ? 0 : 1), side.end());
    }
    return loop;
  };
  Strokes strokes{section(40, 20)};
  for (const auto& e : test::box_edges({0, 0, 0}, hi, hand(9))) strokes.push_back(e);
  strokes.push_back(section(80, 30));
  const std::vector<glm::dvec3> corners = {{0, 0, 0}, {hi.x, 0, 0}, {hi.x, hi.y, 0}, {0, hi.y, 0},
                                           {0, 0, hi.z}, {hi.x, 0, hi.z}, {hi.x, hi.y, hi.z}, {0, hi.y, hi.z}};
  Mesh box = polyhedron(corners, {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}});
  return {"box with two sections", strokes, true, {{4, 14}}, true, 0, distance_from(std::move(box)), 2.0};
}

// A house: a box 100 x 60 x 80 (y up) under a ridge 30 mm higher, gables at both ends.
HandDrawn house() {
  std::mt19937 rng(5);
  const double w = 100, h = 60, d = 80, ridge = 90;
  const std::vector<glm::dvec3> c = {{0, 0, 0}, {w, 0, 0}, {w, 0, d}, {0, 0, d},       // floor
                                     {0, h, 0}, {w, h, 0}, {w, h, d}, {0, h, d},       // eaves
                                     {w / 2, ridge, 0}, {w / 2, ridge, d}};           // ridge
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5}, {2, 6}, {3, 7},
                                                  {4, 7}, {5, 6}, {8, 9}, {4, 8}, {5, 8}, {7, 9}, {6, 9}};
  Strokes strokes;
  unsigned seed = 40;
  for (const auto& [a, b] : edges) strokes.push_back(edge(c[std::size_t(a)], c[std::size_t(b)], rng, hand(++seed)));
  Mesh shape = polyhedron(c, {{0, 1, 2, 3}, {0, 4, 8, 5, 1}, {3, 2, 6, 9, 7}, {1, 5, 6, 2}, {0, 3, 7, 4}, {4, 7, 9, 8}, {5, 8, 9, 6}});
  return {"house", strokes, true, {{4, 5}, {5, 2}}, true, 0, distance_from(std::move(shape)), 2.0};
}

// A sheet bent round a cylinder of radius 150 (axis along z): five lines along the axis and four
// arcs across, every end 2 mm past the border or 2 mm short of it.
HandDrawn curved_sheet() {
  const double r = 150;
  Strokes strokes;
  unsigned seed = 60;
  for (int i = 0; i <= 4; ++i) {
    const double a = -0.4 + 0.2 * i;
    const glm::dvec3 at(r * std::sin(a), r * std::cos(a), 0);
    const double over = i % 2 ? 2 : -2;
    strokes.push_back(test::line_stroke(at + glm::dvec3(0, 0, i == 0 || i == 4 ? 0 : -over), at + glm::dvec3(0, 0, 120 + (i == 0 || i == 4 ? 0 : over)),
                                        hand(++seed)));
  }
  for (int j = 0; j < 4; ++j) {
    const double z = 40.0 * j, over = j == 0 || j == 3 ? 0 : (j % 2 ? 2 / r : -2 / r);
    strokes.push_back(test::arc_stroke({0, 0, z}, {0, 1, 0}, {1, 0, 0}, r, -0.4 - over, 0.4 + over, hand(++seed)));
  }
  return {"curved sheet, 4 by 3 cells", strokes, false, {{4, 12}}, false, 0,
          [r](const glm::dvec3& p) { return std::abs(glm::length(glm::dvec2(p.x, p.y)) - r); }, 2.0};
}

// A car's body drawn as a designer draws one, with the symmetry plane x = 0 on: five half
// sections from the bottom's centre line out and up over the shoulder to the roof's (each drawn
// 2 mm past the plane), and three lines along it (bottom, shoulder, roof), the roof rising to the
// middle. The mirror closes each section and doubles the shoulder.
HandDrawn car() {
  auto height = [](double z) { return 45 + 15 * std::sin(M_PI * z / 200); };
  Strokes strokes;
  unsigned seed = 80;
  for (const double z : {0.0, 50.0, 100.0, 150.0, 200.0}) {
    std::vector<glm::dvec3> half;
    for (int i = 0; i <= 120; ++i) {
      const double t = -M_PI / 2 + M_PI * i / 120, c = std::cos(t), s = std::sin(t);
      half.push_back({40 * std::sqrt(std::abs(c)), height(z) / 2 * (1 + std::copysign(std::sqrt(std::abs(s)), s)), z});
    }
    half.front().x = half.back().x = -2;
    strokes.push_back(test::drawn(half, hand(++seed)));
  }
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {40, 0.5}, {0, 1}}) {
    std::vector<glm::dvec3> line;
    for (int z = -2; z <= 202; ++z) line.push_back({x, y * height(z), double(z)});
    strokes.push_back(test::drawn(line, hand(++seed)));
  }
  return {"car with a symmetry plane", strokes, false, {{4, 18}}, true, 0, {}, 0, SymmetryPlane{{0, 0, 0}, {1, 0, 0}}};
}

std::vector<Strokes> three_orders(const Strokes& strokes) {
  Strokes backwards(strokes.rbegin(), strokes.rend());
  for (auto& s : backwards) std::reverse(s.begin(), s.end());
  Strokes shuffled = strokes;
  std::mt19937 rng(17);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  return {strokes, backwards, shuffled};
}

TEST(HandDrawnNetworks, EachShapeComesOutAsTheFacesMeantInEveryOrder) {
  // The surface may stray from the shape by the hand's wobble and where faces between curves
  // sag toward their chords (the globe's, 45 degrees wide on a sphere of 80 mm, most).
  for (const HandDrawn& shape : {globe(), torus(), box_with_sections(), house(), curved_sheet(), car()}) {
    int order = 0;
    for (const Strokes& strokes : three_orders(shape.strokes)) {
      SCOPED_TRACE(shape.name + ", order " + std::to_string(order++));
      CurveNetwork network;
      network.set_symmetry(shape.symmetry);
      for (const auto& s : strokes) add_stroke(network, s, shape.sharp);
      const SketchSurface surface = surface_network(network);
      std::map<std::size_t, int> sides;
      for (const NetworkFace& f : surface.faces.faces) ++sides[f.sides.size()];
      EXPECT_EQ(sides, shape.face_sides);
      const MeshStats stats = mesh_stats(surface.surface);
      EXPECT_TRUE(stats.manifold);
      EXPECT_EQ(stats.closed, shape.closed);
      if (shape.closed) EXPECT_EQ(stats.genus, shape.genus);
      else EXPECT_EQ(stats.boundary_loops, 1u);
      EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));
      EXPECT_LT(surface.max_interpolation_error_mm, 1.5);
      double farthest = 0;
      if (shape.distance) {
        for (auto v : surface.surface.vertices()) farthest = std::max(farthest, shape.distance(to_glm(surface.surface.point(v))));
        EXPECT_LT(farthest, shape.within_mm) << "the surface strays " << farthest << " mm from the shape drawn";
      } else {
        Bounds drawn;
        for (const auto& s : strokes)
          for (const glm::dvec3& p : s) {
            drawn.extend(to_vec3(p));
            if (shape.symmetry) drawn.extend(to_vec3(shape.symmetry->mirror(p)));
          }
        // Across the body (x, y) the box is the strokes'; along it (z) the caps round outward from
        // the smooth end sections (measured 6.3 mm past them; the lines' ends run 2 mm past).
        for (int k = 0; k < 3; ++k)
          farthest = std::max({farthest, std::abs(stats.bbox.min[k] - drawn.min[k]), std::abs(stats.bbox.max[k] - drawn.max[k])});
        for (int k = 0; k < 2; ++k) {
          EXPECT_NEAR(stats.bbox.min[k], drawn.min[k], 3.0) << "axis " << k;
          EXPECT_NEAR(stats.bbox.max[k], drawn.max[k], 3.0) << "axis " << k;
        }
        EXPECT_NEAR(stats.bbox.min[2], drawn.min[2], 8.0);
        EXPECT_NEAR(stats.bbox.max[2], drawn.max[2], 8.0);
      }
      std::cout << "  " << shape.name << ", order " << order - 1 << ": " << farthest
                << (shape.distance ? " mm from the shape at most" : " mm between the surface's box and the strokes' at most")
                << ", curves missed by " << surface.max_interpolation_error_mm << " mm at most\n";
    }
  }
}


// Globes drawn with a larger wobble (0.3 mm noise): 2 mm on 6 x 4 and 8 x 7 globes, where crossings
// then miss by up to 5-6 mm (a crossing had to come within half the snap distance before: one or two
// were lost, and faces of 6 to 14 sides came out), and 1.5 mm on 8 x 7 and 12 x 10 globes, where
// near the poles 8 or 12 wobbling curves meet within a few millimetres (two of the three 12 x 10
// folded beside a pole before the curves' ends were tidied at their nodes). Each is the globe
// meant, and sound.
TEST(HandDrawnNetworks, GlobesWithALargerWobbleKeepEveryCrossing) {
  const struct {
    int meridians, rings;
    double wobble;
    std::map<std::size_t, int> sides;
  } globes[] = {{6, 4, 2.0, {{3, 12}, {4, 18}}},
                {8, 7, 2.0, {{3, 16}, {4, 48}}},
                {8, 7, 1.5, {{3, 16}, {4, 48}}},
                {12, 10, 1.5, {{3, 24}, {4, 108}}}};
  for (const auto& g : globes)
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(std::to_string(g.meridians) + " x " + std::to_string(g.rings) + ", seed " + std::to_string(seed));
      CurveNetwork network;
      unsigned s = seed * 100;
      for (const auto& stroke : test::globe_strokes(80, g.meridians, g.rings)) add_stroke(network, test::drawn(stroke, {g.wobble, 0.3, ++s}), false);
      EXPECT_EQ(network.nodes().size(), std::size_t(g.meridians * g.rings + 2));
      const SketchSurface surface = surface_network(network);
      std::map<std::size_t, int> sides;
      for (const NetworkFace& f : surface.faces.faces) ++sides[f.sides.size()];
      EXPECT_EQ(sides, g.sides);
      EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));
    }
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// A mug drawn by hand: three rings (bottom, middle, rim, 40 mm round, 90 high), four profiles from
// the bottom to the rim and two diameters across the bottom, every stroke wobbling; two holes cut in
// one side band each (7 mm round, the loop drawn by hand too) and a handle skinned between them along
// a guide drawn 30 mm out. The face search closes the rim with a lid, as it closes any cycle; the
// user opens it (ctrl + click in the window), here by its cycle. In three drawing orders of the body:
// a genus-1 surface with the rim as its one border, sound, the handle's apex as far out as the guide
// and the tube's radius say.
TEST(HandDrawnNetworks, AMugWithAHandleSkinnedBetweenTwoHoles) {
  const double radius = 40, height = 90;
  Strokes body;
  unsigned seed = 300;
  for (const double y : {0.0, 45.0, 90.0})
    body.push_back(test::arc_stroke({0, y, 0}, {1, 0, 0}, {0, 0, 1}, radius, 0.3, 0.3 + 2 * M_PI + 4 / radius, hand(++seed)));
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 2 * k;
    const glm::dvec3 out(std::cos(a), 0, std::sin(a));
    body.push_back(test::line_stroke(out * radius + glm::dvec3(0, -2, 0), out * radius + glm::dvec3(0, height + 2, 0), hand(++seed)));
  }
  for (int k = 0; k < 2; ++k) {
    const double a = M_PI / 2 * k;
    const glm::dvec3 out(std::cos(a), 0, std::sin(a));
    body.push_back(test::line_stroke(-out * (radius + 2), out * (radius + 2), hand(++seed)));
  }
  const glm::dvec3 side(std::cos(M_PI / 4), 0, std::sin(M_PI / 4)), across(-std::sin(M_PI / 4), 0, std::cos(M_PI / 4));
  const auto out = test::output_dir("mug");
  int order = 0;
  for (const Strokes& strokes : three_orders(body)) {
    SCOPED_TRACE("order " + std::to_string(order++));
    CurveNetwork network;
    for (const auto& s : strokes) add_stroke(network, s, false);
    network.add_hole(cycle_near(network, {0, height, 0}, false).curve_set());
    std::vector<glm::dvec3> ends;
    for (const double y : {22.0, 67.0}) {
      const glm::dvec3 centre = side * radius + glm::dvec3(0, y, 0);
      ends.push_back(centre);
      cut_hole(network, test::arc_stroke(centre, across, {0, 1, 0}, 7, 0, 2 * M_PI, hand(++seed)));
    }
    SkinOptions skin;
    for (int i = 0; i <= 40; ++i) {
      const double t = i / 40.0, s = (1 - std::cos(M_PI * t)) / 2;
      skin.guide.push_back((1 - s) * ends[0] + s * ends[1] + std::sin(M_PI * t) * 30.0 * side);
    }
    skin_loops(network, cycle_near(network, ends[0]), cycle_near(network, ends[1]), skin);
    const SketchSurface surface = surface_network(network);
    const MeshStats stats = mesh_stats(surface.surface);
    EXPECT_TRUE(stats.manifold);
    EXPECT_FALSE(stats.closed);
    EXPECT_EQ(stats.boundary_loops, 1u) << "the rim";
    EXPECT_EQ(stats.genus, 1) << "the handle";
    EXPECT_TRUE(surface_defects(network, surface).empty()) << describe_defects(surface_defects(network, surface));
    double apex = 0;  // how far the handle reaches out from the axis along `side`
    for (auto v : surface.surface.vertices()) apex = std::max(apex, glm::dot(to_glm(surface.surface.point(v)), side));
    EXPECT_NEAR(apex, radius + 30 + 7, 3.0);
    write_mesh(surface.surface, out / ("mug_" + std::to_string(order - 1) + ".off"));  // to look at
    std::cout << "  mug, order " << order - 1 << ": " << surface.faces.faces.size() << " faces, handle's apex " << apex - radius
              << " mm out, curves missed by " << surface.max_interpolation_error_mm << " mm at most\n";
  }
}

}  // namespace
}  // namespace airclay
