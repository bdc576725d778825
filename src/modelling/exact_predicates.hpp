// Exact geometric predicates for the Booleans, so that no two decisions about the same points can
// contradict each other: the sign of an orientation is computed exactly (CGAL's filtered predicates:
// double arithmetic when it is provably right, exact arithmetic otherwise). CGAL stays inside the .cpp.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "core/mesh.hpp"

namespace airclay {

// +1 when d lies on the side of the plane through a, b, c that (b - a) x (c - a) points to, -1 on the
// other side, 0 exactly in the plane.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// The same in 2D, for points given by two of their coordinates (axis i and j): +1 counter-clockwise.
int orient2d(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j);

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c);

// Three corners of a polygon (indices into `corners`, the first being 0) that are not collinear, so
// they span its plane; none for a polygon of no area.
std::optional<std::array<int, 3>> spanning_corners(std::span<const Vec3> points, const std::vector<int>& corners);

// Whether every corner lies exactly in the plane of the spanning ones.
bool is_planar(std::span<const Vec3> points, const std::vector<int>& corners, const std::array<int, 3>& base);

// What a point on the segment p -> q is, for ordering points along it exactly: the segment's crossing
// with the plane through a, b, c (Plane), with the line through a and b (Line, coplanar with the
// segment), or the input point a lying on it (Point).
struct OnSegment {
  enum Kind { Plane, Line, Point } kind = Point;
  Vec3 a{0, 0, 0}, b{0, 0, 0}, c{0, 0, 0};
};

// -1 where x comes before y going from p to q, +1 after, 0 at the same place (exact rationals: two
// points a rounding apart are told apart by what they are, not by their rounded positions).
int compare_along(const Vec3& p, const Vec3& q, const OnSegment& x, const OnSegment& y);

// A point of a coordinate plane (axes i, j): an input point (a), or where the lines a b and c d cross.
struct PlanePoint {
  bool crossing = false;
  Vec3 a{0, 0, 0}, b{0, 0, 0}, c{0, 0, 0}, d{0, 0, 0};
};

// The corners of a convex polygon in order round it, counter-clockwise in (i, j) for turn > 0 and
// clockwise for turn < 0, decided on the points' exact coordinates (a sliver's rounded corners
// sorted by angle can come out crossed): indices into corners, from the lowest corner.
std::vector<int> convex_order(const std::vector<PlanePoint>& corners, int i, int j, int turn);

// orient3d with mesh B translated by an infinitesimal, generic vector (a symbolic perturbation): the
// points flagged `moved` belong to B. Where the exact orientation is zero — a vertex on a face, two
// edges meeting — the sign the translation gives decides, the same way for every test, so touching
// contacts resolve into one consistent crossing. Zero only if the three points spanning the plane
// coincide or are collinear.
int orient3d_perturbed(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const std::array<bool, 4>& moved);

}  // namespace airclay
