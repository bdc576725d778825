// Triquadrification (modelling/sketch/triquadrify): faces of five to eight sides cut by chords into
// quads and at most one triangle, reflex corners always cut, faces that wrap round a hole or cross
// themselves as seen left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "modelling/sketch/triquadrify.hpp"

namespace airclay {
namespace {

// A polygon's sides as straight strokes (a point every 1 mm), counter-clockwise seen from +z.
std::vector<std::vector<glm::dvec3>> sides_of(const std::vector<glm::dvec2>& corners) {
  std::vector<std::vector<glm::dvec3>> sides;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const glm::dvec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int n = std::max(2, int(glm::length(b - a)));
    std::vector<glm::dvec3> side;
    for (int k = 0; k <= n; ++k) side.push_back(glm::dvec3(a + (b - a) * (double(k) / n), 0.0));
    sides.push_back(side);
  }
  return sides;
}

std::vector<glm::dvec2> regular(int n, double radius) {
  std::vector<glm::dvec2> out;
  for (int k = 0; k < n; ++k) out.push_back(radius * glm::dvec2(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n)));
  return out;
}

struct Count {
  int quads = 0, triangles = 0;
};
Count count(const Triquadrified& t) {
  Count c;
  for (const auto& p : t.pieces) (p.size() == 4 ? c.quads : c.triangles) += 1;
  return c;
}

// Every corner of the face is in some piece, the pieces' corners ascend (the face's order), and
// the pieces cover the face: n - 2 triangles' worth.
void expect_partition(const Triquadrified& t, int n) {
  int units = 0;
  std::vector<int> seen(std::size_t(n), 0);
  for (const auto& p : t.pieces) {
    units += int(p.size()) - 2;
    for (std::size_t k = 0; k < p.size(); ++k) {
      ++seen[std::size_t(p[k])];
      if (k > 0) {
        EXPECT_LT(p[k - 1], p[k]);
      }
    }
  }
  EXPECT_EQ(units, n - 2);
  for (int s : seen) EXPECT_GT(s, 0);
}

TEST(Triquadrify, RegularFacesTakeQuadsAndOneTriangleWhenOdd) {
  for (int n = 3; n <= 8; ++n) {
    const auto t = triquadrify(sides_of(regular(n, 40)));
    ASSERT_TRUE(t) << n << " sides";
    expect_partition(*t, n);
    const Count c = count(*t);
    EXPECT_EQ(c.triangles, n % 2) << n << " sides";
    EXPECT_EQ(c.quads, (n - 2) / 2) << n << " sides";
    for (char r : t->reflex) EXPECT_FALSE(r);
  }
}

TEST(Triquadrify, AnLShapedFaceIsCutFromItsReflexCorner) {
  const auto t = triquadrify(sides_of({{0, 0}, {80, 0}, {80, 20}, {20, 20}, {20, 80}, {0, 80}}));
  ASSERT_TRUE(t);
  ASSERT_EQ(t->pieces.size(), 2u);
  EXPECT_EQ(count(*t).quads, 2);
  // The chord runs from the reflex corner (3) to the one across (0).
  std::vector<std::vector<int>> pieces = t->pieces;
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::vector<int>>{{0, 1, 2, 3}, {0, 3, 4, 5}}));
  EXPECT_EQ(t->reflex, (std::vector<char>{0, 0, 0, 1, 0, 0}));
}

TEST(Triquadrify, ADartIsCutIntoTwoTriangles) {
  // Four sides, one reflex corner: no convex quad, so two triangles from the reflex corner.
  const auto t = triquadrify(sides_of({{0, 0}, {60, 30}, {0, 60}, {20, 30}}));
  ASSERT_TRUE(t);
  expect_partition(*t, 4);
  EXPECT_EQ(count(*t).triangles, 2);
  for (const auto& p : t->pieces) EXPECT_NE(std::find(p.begin(), p.end(), 3), p.end());
}

TEST(Triquadrify, AStraightCornerStillMakesAQuad) {
  // A T-junction: corner 1 lies on the straight line from 0 to 2.
  const auto t = triquadrify(sides_of({{0, 0}, {30, 0}, {60, 0}, {60, 40}, {0, 40}}));
  ASSERT_TRUE(t);
  expect_partition(*t, 5);
  EXPECT_EQ(count(*t).quads, 1);
  EXPECT_EQ(count(*t).triangles, 1);
}

TEST(Triquadrify, AFaceOverAnotherNodeOrCrossingItselfIsLeftWhole) {
  const auto hexagon = sides_of(regular(6, 40));
  EXPECT_TRUE(triquadrify(hexagon, {{0, 0, 100}}));   // far above: another part of the shape
  EXPECT_FALSE(triquadrify(hexagon, {{5, 0, 2}}));    // a node inside it: it wraps round something
  EXPECT_TRUE(triquadrify(hexagon, {{40, 0, 0}}));    // on its outline: a neighbour's corner
  // A figure of eight as seen: its sides cross.
  EXPECT_FALSE(triquadrify(sides_of({{0, 0}, {40, 40}, {80, 0}, {80, 40}, {40, 0}, {0, 40}})));
  EXPECT_FALSE(triquadrify(sides_of({{0, 0}, {40, 0}})));  // two sides: nothing to cut
}

TEST(Triquadrify, AFoldedFaceIsLeftWholeACurvedOneIsCut) {
  // Two 60 mm squares at right angles along a missing curve (a box short of one edge): a chord
  // across would run through the box.
  const std::vector<glm::dvec3> corners{{0, 0, 60}, {60, 0, 60}, {60, 0, 0}, {60, 60, 0}, {0, 60, 0}, {0, 0, 0}};
  std::vector<std::vector<glm::dvec3>> folded;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    std::vector<glm::dvec3> side;
    for (int k = 0; k <= 60; ++k) side.push_back(corners[i] + (corners[(i + 1) % corners.size()] - corners[i]) * (k / 60.0));
    folded.push_back(side);
  }
  EXPECT_FALSE(triquadrify(folded));
  // A pentagon on a sphere of radius 80 mm, 35 degrees from its pole: curved, but cut.
  std::vector<std::vector<glm::dvec3>> cap;
  auto on_sphere = [](double polar, double azimuth) {
    return 80.0 * glm::dvec3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
  };
  for (int i = 0; i < 5; ++i) {
    std::vector<glm::dvec3> side;
    for (int k = 0; k <= 40; ++k) side.push_back(on_sphere(35 * M_PI / 180, 2 * M_PI * (i + k / 40.0) / 5));
    cap.push_back(side);
  }
  const auto t = triquadrify(cap);
  ASSERT_TRUE(t);
  EXPECT_EQ(count(*t).quads, 1);
  EXPECT_EQ(count(*t).triangles, 1);
}

}  // namespace
}  // namespace airclay
