// Polylines measured by arc length: the network's curves are dense polylines sampled from the fitted
// splines, and every tool (snapping, splitting, the surface's curve vertices) addresses a point on
// one by the distance along it from its first point.
#pragma once

#include <vector>

#include "core/math.hpp"

namespace airclay {

double polyline_length(const std::vector<glm::dvec3>& points);
// Each point's distance from the first along the polyline (the last is its length).
std::vector<double> polyline_alongs(const std::vector<glm::dvec3>& points);

// The point at `along` mm from the first point (clamped to the ends).
glm::dvec3 polyline_point(const std::vector<glm::dvec3>& points, double along);

struct PolylineProjection {
  double along = 0;     // of the closest point
  double distance = 0;  // from the query
  glm::dvec3 point{0.0};
};
PolylineProjection project_to_polyline(const std::vector<glm::dvec3>& points, const glm::dvec3& query);

// The points' axis-aligned box: a query outside it grown by `within` is farther than `within` from
// the polyline, so snapping tests pass over most curves of a large network without projecting.
struct PolylineBounds {
  glm::dvec3 lo{0.0}, hi{0.0};
  bool near(const glm::dvec3& p, double within) const;
  bool near(const PolylineBounds& other, double within) const;
};
PolylineBounds polyline_bounds(const std::vector<glm::dvec3>& points);

// The part between `from` and `to` mm along (from < to), ends interpolated.
std::vector<glm::dvec3> polyline_part(const std::vector<glm::dvec3>& points, double from, double to);

// `count` + 1 points evenly spaced by arc length, the ends included.
std::vector<glm::dvec3> polyline_even(const std::vector<glm::dvec3>& points, int count);

// Rotations carrying vectors along the polyline, one per point: at each point the minimal rotation
// of the direction arriving there onto the one leaving, accumulated (the first is the identity;
// segments of no length are passed over). The last turns a vector the way the whole curve turns.
std::vector<glm::dmat3> polyline_transport(const std::vector<glm::dvec3>& points);
glm::dmat3 polyline_turn(const std::vector<glm::dvec3>& points);  // the last of them

}  // namespace airclay
