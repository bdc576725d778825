#include "modelling/sketch/curve_network.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "modelling/sketch/polyline.hpp"

namespace airclay {

namespace {
// Toward the curve's point 30 % along it, `reach` mm at most.
glm::dvec3 direction_from_end(const NetworkCurve& curve, bool at_start, double reach) {
  const double length = polyline_length(curve.points);
  const double probe = std::min(0.3 * length, reach);
  const glm::dvec3 node = at_start ? curve.points.front() : curve.points.back();
  const glm::dvec3 d = polyline_point(curve.points, at_start ? probe : length - probe) - node;
  return glm::length(d) > 1e-12 ? glm::normalize(d) : glm::dvec3(0.0);
}
}  // namespace

glm::dvec3 leaving_direction(const NetworkCurve& curve, bool at_start) { return direction_from_end(curve, at_start, 15.0); }

bool runs_on(const NetworkCurve& a, const NetworkCurve& b, int n) {
  return glm::dot(direction_from_end(a, a.from == n, 4.0), direction_from_end(b, b.from == n, 4.0)) < -0.85;
}

bool operator==(const NetworkCurve& a, const NetworkCurve& b) {
  return a.from == b.from && a.to == b.to && a.points == b.points && a.sharp == b.sharp;
}

int CurveNetwork::add_node(const glm::dvec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError("a curve network node is not a finite point");
  nodes_.push_back(p);
  node_axes_.push_back(glm::dvec3(0.0));
  return int(nodes_.size()) - 1;
}

int CurveNetwork::add_curve(int from, int to, std::vector<glm::dvec3> points, bool sharp) {
  const int n = int(nodes_.size());
  if (from < 0 || from >= n || to < 0 || to >= n) throw InputError("a curve ends at a node the network does not have");
  if (points.size() < 2) throw InputError("a curve needs at least two points");
  for (const glm::dvec3& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError("a curve point is not a finite number");
  points.front() = nodes_[std::size_t(from)];
  points.back() = nodes_[std::size_t(to)];
  curves_.push_back({from, to, std::move(points), sharp});
  return int(curves_.size()) - 1;
}

int CurveNetwork::split_curve(int c, double along) {
  NetworkCurve& curve = curves_.at(std::size_t(c));
  const double length = polyline_length(curve.points);
  const int node = add_node(polyline_point(curve.points, along));
  std::vector<glm::dvec3> second = polyline_part(curve.points, along, length);
  curve.points = polyline_part(curve.points, 0, along);
  const int old_to = curve.to;
  curve.to = node;
  const bool sharp = curve.sharp;
  const int piece = add_curve(node, old_to, std::move(second), sharp);
  for (std::vector<int>& hole : holes_)
    if (std::binary_search(hole.begin(), hole.end(), c)) hole.push_back(piece), std::sort(hole.begin(), hole.end());
  return node;
}

void CurveNetwork::remove_curve(int c) {
  curves_.erase(curves_.begin() + c);
  std::vector<std::vector<int>> kept;
  for (std::vector<int> hole : holes_) {
    if (std::binary_search(hole.begin(), hole.end(), c)) continue;
    for (int& h : hole) h -= h > c ? 1 : 0;
    kept.push_back(std::move(hole));
  }
  holes_ = std::move(kept);
  std::vector<int> used(nodes_.size(), 0);
  for (const NetworkCurve& curve : curves_) used[std::size_t(curve.from)] = used[std::size_t(curve.to)] = 1;
  std::vector<int> renumber(nodes_.size(), -1);
  std::vector<glm::dvec3> nodes, axes;
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (used[n]) renumber[n] = int(nodes.size()), nodes.push_back(nodes_[n]), axes.push_back(node_axes_[n]);
  nodes_ = std::move(nodes);
  node_axes_ = std::move(axes);
  for (NetworkCurve& curve : curves_) curve.from = renumber[std::size_t(curve.from)], curve.to = renumber[std::size_t(curve.to)];
}

bool CurveNetwork::dissolve_node(int n) {
  const std::vector<int> at = curves_at(n);
  if (at.size() != 2) return false;
  const NetworkCurve a = curves_[std::size_t(at[0])], b = curves_[std::size_t(at[1])];
  if (a.from == a.to || b.from == b.to) return false;
  if ((a.from == n ? a.to : a.from) == (b.from == n ? b.to : b.from)) return false;  // would close a loop
  // Only where one runs on into the other (a crossing taken away), not at a corner.
  if (!runs_on(a, b, n)) return false;  // bent by more than about 30 degrees
  // a runs into n, b out of it.
  std::vector<glm::dvec3> first = a.points, second = b.points;
  int start = a.from, end = b.to;
  if (a.from == n) std::reverse(first.begin(), first.end()), start = a.to;
  if (b.to == n) std::reverse(second.begin(), second.end()), end = b.from;
  first.insert(first.end(), second.begin() + 1, second.end());
  curves_[std::size_t(at[1])] = {start, end, std::move(first), a.sharp && b.sharp};
  // Holes through either curve go through the joined one (index at[1], one less past at[0]).
  std::vector<std::vector<int>> holes = std::move(holes_);
  holes_.clear();
  remove_curve(at[0]);
  for (std::vector<int>& hole : holes) {
    for (int& h : hole) h = h == at[0] ? at[1] : h;
    for (int& h : hole) h -= h > at[0] ? 1 : 0;
    add_hole(std::move(hole));
  }
  return true;
}

void CurveNetwork::set_points(int c, std::vector<glm::dvec3> points) {
  if (points.size() < 2) throw InputError("a curve needs at least two points");
  NetworkCurve& curve = curves_.at(std::size_t(c));
  points.front() = nodes_[std::size_t(curve.from)];
  points.back() = nodes_[std::size_t(curve.to)];
  curve.points = std::move(points);
}

void CurveNetwork::move_node(int n, const glm::dvec3& p) {
  nodes_.at(std::size_t(n)) = p;
  for (NetworkCurve& curve : curves_) {
    if (curve.from == n) curve.points.front() = p;
    if (curve.to == n) curve.points.back() = p;
  }
}

std::vector<int> CurveNetwork::curves_at(int node) const {
  std::vector<int> out;
  for (std::size_t c = 0; c < curves_.size(); ++c)
    if (curves_[c].from == node || curves_[c].to == node) out.push_back(int(c));
  return out;
}

double CurveNetwork::length(int c) const { return polyline_length(curve(c).points); }

void CurveNetwork::add_hole(std::vector<int> curves) {
  for (int c : curves)
    if (c < 0 || c >= int(curves_.size())) throw InputError("a hole names a curve the network does not have");
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  if (!has_hole(curves)) holes_.push_back(std::move(curves));
}

bool CurveNetwork::has_hole(const std::vector<int>& curves) const {
  return std::find(holes_.begin(), holes_.end(), curves) != holes_.end();
}

}  // namespace airclay
