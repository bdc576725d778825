#include "modelling/sketch/polyline.hpp"

#include <algorithm>
#include <limits>

namespace airclay {

double polyline_length(const std::vector<glm::dvec3>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += glm::length(points[i] - points[i - 1]);
  return length;
}

std::vector<double> polyline_alongs(const std::vector<glm::dvec3>& points) {
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) along[i] = along[i - 1] + glm::length(points[i] - points[i - 1]);
  return along;
}

glm::dvec3 polyline_point(const std::vector<glm::dvec3>& points, double along) {
  if (points.empty()) return glm::dvec3(0.0);
  if (along <= 0) return points.front();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double piece = glm::length(points[i] - points[i - 1]);
    if (along <= piece) return piece > 0 ? points[i - 1] + (points[i] - points[i - 1]) * (along / piece) : points[i];
    along -= piece;
  }
  return points.back();
}

PolylineProjection project_to_polyline(const std::vector<glm::dvec3>& points, const glm::dvec3& query) {
  PolylineProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  if (points.size() == 1) return {0, glm::length(query - points[0]), points[0]};
  double along = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const glm::dvec3 d = points[i] - points[i - 1];
    const double piece2 = glm::dot(d, d), piece = std::sqrt(piece2);
    const double t = piece2 > 0 ? std::clamp(glm::dot(query - points[i - 1], d) / piece2, 0.0, 1.0) : 0.0;
    const glm::dvec3 p = points[i - 1] + d * t;
    const double distance = glm::length(query - p);
    if (distance < best.distance) best = {along + t * piece, distance, p};
    along += piece;
  }
  return best;
}

bool PolylineBounds::near(const glm::dvec3& p, double within) const {
  return glm::all(glm::greaterThanEqual(p, lo - within)) && glm::all(glm::lessThanEqual(p, hi + within));
}

bool PolylineBounds::near(const PolylineBounds& other, double within) const {
  return glm::all(glm::greaterThanEqual(other.hi, lo - within)) && glm::all(glm::lessThanEqual(other.lo, hi + within));
}

PolylineBounds polyline_bounds(const std::vector<glm::dvec3>& points) {
  PolylineBounds b;
  if (points.empty()) return b;
  b.lo = b.hi = points.front();
  for (const glm::dvec3& p : points) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
  return b;
}

std::vector<glm::dvec3> polyline_part(const std::vector<glm::dvec3>& points, double from, double to) {
  std::vector<glm::dvec3> out{polyline_point(points, from)};
  double along = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    along += glm::length(points[i] - points[i - 1]);
    if (along > from + 1e-9 && along < to - 1e-9) out.push_back(points[i]);
  }
  out.push_back(polyline_point(points, to));
  return out;
}

std::vector<glm::dvec3> polyline_even(const std::vector<glm::dvec3>& points, int count) {
  const double length = polyline_length(points);
  std::vector<glm::dvec3> out;
  for (int i = 0; i <= count; ++i) out.push_back(i == count ? points.back() : polyline_point(points, length * i / count));
  return out;
}

namespace {

// The minimal rotation at point i (0 < i < last) of the direction arriving there onto the one
// leaving; `arriving` keeps the last direction of a segment with length.
glm::dmat3 turn_at(const std::vector<glm::dvec3>& points, std::size_t i, glm::dvec3& arriving) {
  if (glm::length(points[i] - points[i - 1]) > 1e-12) arriving = glm::normalize(points[i] - points[i - 1]);
  if (i + 1 >= points.size() || glm::length(arriving) == 0 || glm::length(points[i + 1] - points[i]) <= 1e-12) return glm::dmat3(1.0);
  const glm::dvec3 leaving = glm::normalize(points[i + 1] - points[i]);
  const glm::dvec3 axis = glm::cross(arriving, leaving);
  const double s = glm::length(axis), c = glm::dot(arriving, leaving);
  if (s <= 1e-12) return glm::dmat3(1.0);
  const glm::dvec3 k = axis / s;
  const glm::dmat3 cross(0, k.z, -k.y, -k.z, 0, k.x, k.y, -k.x, 0);  // column-major [k]x
  return glm::dmat3(1.0) * c + cross * s + glm::outerProduct(k, k) * (1 - c);  // Rodrigues
}

}  // namespace

std::vector<glm::dmat3> polyline_transport(const std::vector<glm::dvec3>& points) {
  std::vector<glm::dmat3> out{glm::dmat3(1.0)};
  glm::dvec3 arriving(0.0);
  for (std::size_t i = 1; i < points.size(); ++i) out.push_back(turn_at(points, i, arriving) * out.back());
  return out;
}

glm::dmat3 polyline_turn(const std::vector<glm::dvec3>& points) {
  glm::dmat3 total(1.0);
  glm::dvec3 arriving(0.0);
  for (std::size_t i = 1; i < points.size(); ++i) total = turn_at(points, i, arriving) * total;
  return total;
}

}  // namespace airclay
