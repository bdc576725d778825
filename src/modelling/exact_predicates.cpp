#include "modelling/exact_predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <array>

namespace airclay {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 p3(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // CGAL's orientation is the sign of det[b - a, c - a, d - a]: positive on the side of the normal.
  return int(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

int orient2d(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j) {
  return int(CGAL::orientation(Kernel::Point_2(a[i], a[j]), Kernel::Point_2(b[i], b[j]), Kernel::Point_2(c[i], c[j])));
}

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) { return CGAL::collinear(p3(a), p3(b), p3(c)); }

std::optional<std::array<int, 3>> spanning_corners(std::span<const Vec3> p, const std::vector<int>& c) {
  for (std::size_t i = 1; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      if (!collinear(p[c[0]], p[c[i]], p[c[j]])) return std::array<int, 3>{0, int(i), int(j)};
  return std::nullopt;
}

bool is_planar(std::span<const Vec3> p, const std::vector<int>& c, const std::array<int, 3>& base) {
  for (std::size_t k = 1; k < c.size(); ++k)
    if (int(k) != base[1] && int(k) != base[2] && orient3d(p[c[base[0]]], p[c[base[1]]], p[c[base[2]]], p[c[k]]) != 0)
      return false;
  return true;
}

namespace {

using Exact = CGAL::Exact_rational;
using ExactVec = std::array<Exact, 3>;

ExactVec exact(const Vec3& v) { return {Exact(v[0]), Exact(v[1]), Exact(v[2])}; }
ExactVec minus(const ExactVec& x, const ExactVec& y) { return {x[0] - y[0], x[1] - y[1], x[2] - y[2]}; }
Exact det(const ExactVec& x, const ExactVec& y, const ExactVec& z) {
  return x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) + x[2] * (y[0] * z[1] - y[1] * z[0]);
}

// Generic directions (exact binary fractions with no simple relation to each other or to mesh data).
const Vec3 kDirections[3] = {Vec3(1.0, 0.3725006103515625, 0.1739501953125),
                             Vec3(-0.2210693359375, 1.0, 0.4581298828125),
                             Vec3(0.3309326171875, -0.6873779296875, 1.0)};

}  // namespace

int orient3d_perturbed(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const std::array<bool, 4>& moved) {
  if (const int s = orient3d(a, b, c, d); s != 0) return s;
  // With B moved by t v the determinant is exactly O + t L(v), where, for columns u1 = b - a,
  // u2 = c - a, u3 = d - a, L(v) = (mb - ma) det(v, u2, u3) + (mc - ma) det(u1, v, u3) + (md - ma) det(u1, u2, v).
  // O is zero here; the next direction decides when L of the previous one vanishes too.
  const ExactVec A = exact(a), u1 = minus(exact(b), A), u2 = minus(exact(c), A), u3 = minus(exact(d), A);
  const int ma = moved[0], mb = moved[1], mc = moved[2], md = moved[3];
  for (const Vec3& direction : kDirections) {
    const ExactVec v = exact(direction);
    const Exact l = Exact(mb - ma) * det(v, u2, u3) + Exact(mc - ma) * det(u1, v, u3) + Exact(md - ma) * det(u1, u2, v);
    if (l > 0) return 1;
    if (l < 0) return -1;
  }
  return 0;
}


namespace {

Exact dot(const ExactVec& x, const ExactVec& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }
ExactVec cross(const ExactVec& x, const ExactVec& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}

// The point's parameter along p + t d (0 at p, 1 at the segment's end).
Exact parameter(const ExactVec& p, const ExactVec& d, const OnSegment& x) {
  const ExactVec a = exact(x.a);
  switch (x.kind) {
    case OnSegment::Plane: {
      const ExactVec n = cross(minus(exact(x.b), a), minus(exact(x.c), a));
      return dot(n, minus(a, p)) / dot(n, d);
    }
    case OnSegment::Line: {
      const ExactVec e = minus(exact(x.b), a), de = cross(d, e);
      return dot(cross(minus(a, p), e), de) / dot(de, de);
    }
    case OnSegment::Point: break;
  }
  return dot(minus(a, p), d) / dot(d, d);
}

}  // namespace

std::vector<int> convex_order(const std::vector<PlanePoint>& corners, int i, int j, int turn) {
  std::vector<std::array<Exact, 2>> at;
  for (const PlanePoint& c : corners) {
    const Exact ax = c.a[i], ay = c.a[j];
    if (!c.crossing) {
      at.push_back({ax, ay});
      continue;
    }
    const Exact ux = Exact(c.b[i]) - ax, uy = Exact(c.b[j]) - ay;
    const Exact vx = Exact(c.d[i]) - Exact(c.c[i]), vy = Exact(c.d[j]) - Exact(c.c[j]);
    const Exact wx = Exact(c.c[i]) - ax, wy = Exact(c.c[j]) - ay;
    const Exact t = (wx * vy - wy * vx) / (ux * vy - uy * vx);
    at.push_back({ax + t * ux, ay + t * uy});
  }
  const std::size_t n = at.size();
  std::size_t low = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (at[k][1] < at[low][1] || (at[k][1] == at[low][1] && at[k][0] < at[low][0])) low = k;
  // Explicit return types: the rational type may build expression templates over the lambda's locals.
  auto cross = [&](std::size_t u, std::size_t w) -> Exact {
    return (at[u][0] - at[low][0]) * (at[w][1] - at[low][1]) - (at[u][1] - at[low][1]) * (at[w][0] - at[low][0]);
  };
  auto distance2 = [&](std::size_t u) -> Exact {
    const Exact dx = at[u][0] - at[low][0], dy = at[u][1] - at[low][1];
    return dx * dx + dy * dy;
  };
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < n; ++k)
    if (k != low) rest.push_back(k);
  // Counter-clockwise from the lowest corner: every other corner lies in the half-plane above it, so
  // the angle order is a cross-product order. Corners in line with the lowest one lie on its two sides:
  // on the first side nearer first, on the last side farther first.
  std::sort(rest.begin(), rest.end(), [&](std::size_t u, std::size_t w) {
    const Exact du = distance2(u), dw = distance2(w);
    if (du == 0 || dw == 0) return du < dw;  // a corner at the lowest one's place: first
    const Exact c = cross(u, w);
    if (c != 0) return c > 0;
    return du < dw;
  });
  if (!rest.empty()) {
    std::size_t first_of_last = rest.size() - 1;
    while (first_of_last > 0 && cross(rest[first_of_last - 1], rest.back()) == 0) --first_of_last;
    if (first_of_last > 0) std::reverse(rest.begin() + std::ptrdiff_t(first_of_last), rest.end());
  }
  std::vector<int> out{int(low)};
  for (std::size_t k : rest) out.push_back(int(k));
  if (turn < 0) std::reverse(out.begin() + 1, out.end());
  return out;
}

int compare_along(const Vec3& p, const Vec3& q, const OnSegment& x, const OnSegment& y) {
  const ExactVec ep = exact(p), d = minus(exact(q), ep);
  const Exact tx = parameter(ep, d, x), ty = parameter(ep, d, y);
  return tx < ty ? -1 : ty < tx ? 1 : 0;
}

}  // namespace airclay
