// Polygon helpers (core/polygon): the nearest point of a triangle, in each of its regions and on a
// needle, where the differences of products of Ericson's regions cancel; ear clipping that leaves no
// triangle without area where a corner lies in the middle of a straight side; a face's surface
// triangles (the one rule volumes, winding numbers and the Boolean's virtual triangles share).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"

namespace airclay {
namespace {

TEST(ClosestOnTriangle, EachRegionOfARightTriangle) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  auto expect_at = [&](Vec3 p, Vec3 want) {
    const Vec3 got = closest_on_triangle(p, a, b, c);
    EXPECT_LT((got - want).norm(), 1e-15) << p << " -> " << got << ", not " << want;
  };
  expect_at({0.5, 0.5, 3}, {0.5, 0.5, 0});  // above the inside
  expect_at({-1, -1, 1}, a);                // beyond each corner
  expect_at({3, -1, -1}, b);
  expect_at({-1, 3, 2}, c);
  expect_at({1, -2, 1}, {1, 0, 0});         // beyond each side
  expect_at({-2, 1, -1}, {0, 1, 0});
  expect_at({2, 2, 0}, {1, 1, 0});
}

// A needle 14 long and 3e-5 wide (a face of CGAL's mpi_triang.off after a rigid motion): points inside
// it, made from points on its sides, are on it. Ericson's regions put them up to 2e-4 off it.
TEST(ClosestOnTriangle, PointsInsideANeedleAreOnIt) {
  const Vec3 a(-6.0240600000000004, -10.012, 4.0160400000000003), b(-6.0240499999999999, -9.9999400000000005, 10.0321),
      c(-6.0240799999999997, -10.0281, -4.0160499999999999);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 1000; ++i) {
    double s = u(rng), t = u(rng);
    if (s + t > 1) s = 1 - s, t = 1 - t;
    const Vec3 p = a + (b - a) * s + (c - a) * t;
    ASSERT_LT((closest_on_triangle(p, a, b, c) - p).norm(), 1e-12) << "s " << s << " t " << t;
  }
}

// Against the nearest of many points spread over the triangle, for triangles of every shape.
TEST(ClosestOnTriangle, NeverFartherThanASampledPointOfTheTriangle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Vec3 c = trial % 2 ? a + (b - a) * 0.3 + Vec3(u(rng), u(rng), u(rng)) * 1e-6 : Vec3(u(rng), u(rng), u(rng));
    const Vec3 p(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const Vec3 q = closest_on_triangle(p, a, b, c);
    double sampled = 1e300;
    const int n = 60;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) sampled = std::min(sampled, (a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n) - p).norm());
    ASSERT_LE((q - p).norm(), sampled + 1e-12) << "trial " << trial;
  }
}

// A quad with a fifth corner in the middle of one side, in line but for roundings (CGAL's mpi.off
// has such faces): no triangle of the clipping is flat while another ear exists. A flat one made the
// intersection of a non-planar face find the curve crossing two of its diagonals at one point.
TEST(Triangulate, ACornerInLineWithItsSidesIsNotClippedAsAFlatEar) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int flat_corners = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng)), e = OpenMesh::cross(d, Vec3(u(rng), u(rng), u(rng)));
    const double t = 0.2 + 0.6 * (u(rng) + 1) / 2;
    const Vec3 mid = a + d * t, c = a + d;
    const std::vector<Vec3> corners{mid, c, c + e, a + e, a};  // the corner in line first: the first tried
    const Vec3 n = OpenMesh::cross(c - mid, a - mid);
    flat_corners += n.norm() != 0;  // in line but for roundings, not exactly
    const std::vector<uint32_t> t3 = triangulate_polygon(corners);
    ASSERT_EQ(t3.size(), 9u);
    for (std::size_t k = 0; k < t3.size(); k += 3) {
      const Vec3 p = corners[t3[k]], q = corners[t3[k + 1]], r = corners[t3[k + 2]];
      const double area = OpenMesh::cross(q - p, r - p).norm();
      ASSERT_GT(area, 1e-9 * (q - p).norm() * (r - p).norm()) << "trial " << trial << ": a flat triangle";
    }
  }
  EXPECT_GT(flat_corners, 100);  // the case the test is about did come up
}

// mpi.off's face 15, from each of its corners: 66, 89 and 30 lie on one line (not one after another;
// 89 is the top of a slit), so the diagonal from 66 to 30 runs through 89, a rounding to one side of
// it in the face's plane. That ear left a triangle of no area and two beside it overlapping the
// face's others (its surface crossed itself). The triangles must tile the face: their areas add up
// to its area, with none of no area.
TEST(Triangulate, ADiagonalThroughACornerIsNotCut) {
  const std::vector<Vec3> face{{-6.0240600000000004, -10.012, 4.0160400000000003}, {-6.0192600000000001, -6.0192600000000001, 4.0128399999999997},
                               {-6.0192600000000001, -6.0192600000000001, 5.0160499999999999}, {-6.01823, -5.1587800000000001, 4.0121500000000001},
                               {-6.0130499999999998, -0.85634999999999994, 4.0087000000000002}, {-6.0192600000000001, -6.0192600000000001, 10.0321},
                               {-6.0240499999999999, -9.9999400000000005, 10.0321}};
  const Vec3 normal = newell_normal(face);
  for (std::size_t start = 0; start < face.size(); ++start) {
    std::vector<Vec3> c(face.begin() + long(start), face.end());
    c.insert(c.end(), face.begin(), face.begin() + long(start));
    const std::vector<uint32_t> t = triangulate_polygon(c);
    ASSERT_EQ(t.size(), 15u);
    double area = 0;
    for (std::size_t k = 0; k < t.size(); k += 3) {
      const double twice = OpenMesh::dot(OpenMesh::cross(c[t[k + 1]] - c[t[k]], c[t[k + 2]] - c[t[k]]), normal.normalized());
      EXPECT_GT(twice, 1e-3) << "from corner " << start << ", triangle " << k / 3;
      area += std::abs(twice);
    }
    EXPECT_NEAR(area, normal.norm(), 1e-9 * normal.norm()) << "from corner " << start << ": triangles overlap";
  }
}

// Twice the signed area vector of the triangles (index triples into corners).
Vec3 area_vector(const std::vector<Vec3>& corners, const std::vector<uint32_t>& t) {
  Vec3 sum(0, 0, 0);
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) sum += OpenMesh::cross(corners[t[k + 1]] - corners[t[k]], corners[t[k + 2]] - corners[t[k]]);
  return sum;
}

// The triangles as index triples, each from its least index, in order: compared whatever order and
// first corner they come in.
std::set<std::array<uint32_t, 3>> triples(const std::vector<uint32_t>& t) {
  std::set<std::array<uint32_t, 3>> out;
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) {
    std::array<uint32_t, 3> x{t[k], t[k + 1], t[k + 2]};
    std::rotate(x.begin(), std::min_element(x.begin(), x.end()), x.end());
    out.insert(x);
  }
  return out;
}

// The fan from the least corner, listed first or not, where it does not fold.
TEST(SurfaceTriangles, AFanThatDoesNotFoldIsTheSurface) {
  const std::vector<Vec3> quad{{0, 0, 0}, {1, 0, 0.1}, {1, 1, 0}, {0, 1, 0.1}};  // non-planar, convex
  const std::set<std::array<uint32_t, 3>> fan{{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(triples(surface_triangles(quad)), fan);
  const std::vector<Vec3> from_second{quad[1], quad[2], quad[3], quad[0]};  // the same diagonal, 0-2
  EXPECT_EQ(triples(surface_triangles(from_second)), (std::set<std::array<uint32_t, 3>>{{0, 1, 3}, {1, 2, 3}}));
}

// A square with a notch, from the corner beside the notch: its fan's first triangle turns against
// the face, so the surface is the ear clipping, every triangle turned the face's way; the fan counted
// the notch's triangle's area as well as taking it away.
TEST(SurfaceTriangles, AFoldingFanIsEarClipped) {
  const std::vector<Vec3> notched{{2, 2, 0}, {1, 1, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  const std::vector<uint32_t> t = surface_triangles(notched);
  ASSERT_EQ(t.size(), 9u);
  for (std::size_t k = 0; k < t.size(); k += 3)
    EXPECT_FALSE(turns_against_or_flat(notched[t[k]], notched[t[k + 1]], notched[t[k + 2]], Vec3(0, 0, 1))) << k / 3;
  EXPECT_NEAR(area_vector(notched, t)[2], 6.0, 1e-15);
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v;
  for (const Vec3& p : notched) v.push_back(mesh.add_vertex(p));
  mesh.add_face(v);
  EXPECT_NEAR(mesh_stats(mesh).area, 3.0, 1e-15) << "the fan's area counts the notch twice (5)";
}

// A face turned round (as a Boolean's difference turns faces) and listed from another corner has the
// same surface, turned: its volume is the same negated. Ear clipping a polygon one way and the other
// picks other ears, so the rule decides on one listing; turning mpi.off's faces round about their
// first corners changed its volume by 2.8e-7 of it when it did not.
TEST(SurfaceTriangles, AFaceTurnedRoundHasTheSameTrianglesTurned) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int folding = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> star;  // a star-shaped, concave, slightly non-planar polygon
    const int n = 5 + int(u(rng) * 8);
    for (int k = 0; k < n; ++k) {
      const double angle = 2 * M_PI * (k + 0.4 * u(rng)) / n, r = 0.3 + u(rng);
      star.emplace_back(r * std::cos(angle), r * std::sin(angle), 0.02 * u(rng));
    }
    std::vector<Vec3> turned(star.rbegin(), star.rend());
    std::rotate(turned.begin(), turned.begin() + int(u(rng) * n), turned.end());
    const std::vector<uint32_t> t = surface_triangles(star), w = surface_triangles(turned);
    bool fan = true;
    for (std::size_t k = 0; k < t.size(); k += 3) fan = fan && t[k] == 0;
    folding += !fan;
    std::multiset<std::array<double, 9>> ours, theirs;  // each triangle from its least corner, turned for w
    auto add = [](std::multiset<std::array<double, 9>>& into, const Vec3& a, const Vec3& b, const Vec3& c) {
      std::array<Vec3, 3> p{a, b, c};
      std::rotate(p.begin(), std::min_element(p.begin(), p.end(), [](const Vec3& x, const Vec3& y) {
        return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
      }), p.end());
      into.insert({p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], p[2][0], p[2][1], p[2][2]});
    };
    for (std::size_t k = 0; k < t.size(); k += 3) add(ours, star[t[k]], star[t[k + 1]], star[t[k + 2]]);
    for (std::size_t k = 0; k < w.size(); k += 3) add(theirs, turned[w[k]], turned[w[k + 2]], turned[w[k + 1]]);
    ASSERT_EQ(ours, theirs) << "trial " << trial;
  }
  EXPECT_GT(folding, 50);  // the ear clipping was tried, not only fans
}

}  // namespace
}  // namespace airclay
