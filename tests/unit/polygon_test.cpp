// Polygon helpers (core/polygon): the nearest point of a triangle, in each of its regions and on a
// needle, where the differences of products of Ericson's regions cancel; ear clipping that leaves no
// triangle without area where a corner lies in the middle of a straight side.
#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace airclay
