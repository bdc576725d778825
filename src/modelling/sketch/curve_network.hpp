// The curve network of Interactive Surface Sketching (thesis section 2.3): nodes where curves end or
// cross, curves between them as dense polylines, sharp marks, the faces the user opened as holes and
// the symmetry plane that mirrors new strokes. A value type: the application's undo keeps copies.
#pragma once

#include <optional>
#include <vector>

#include "core/math.hpp"

namespace airclay {

struct NetworkCurve {
  int from = -1, to = -1;          // nodes; points.front() is node `from`, points.back() node `to`
  std::vector<glm::dvec3> points;  // at least two
  bool sharp = false;              // a crease in the surface
};

// The way a curve leaves its start (or end) node: towards its point 30 % along it, 15 mm at most
// (unit; zero for a curve of no length).
glm::dvec3 leaving_direction(const NetworkCurve& curve, bool at_start);

// Whether two curves at node n run on into each other there: their tangents at the node (4 mm in,
// so a small loop's curves count) within about 30 degrees of straight.
bool runs_on(const NetworkCurve& a, const NetworkCurve& b, int n);

struct SymmetryPlane {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{1, 0, 0};  // unit
  glm::dvec3 mirror(const glm::dvec3& p) const { return p - 2.0 * glm::dot(p - point, normal) * normal; }
  bool operator==(const SymmetryPlane&) const = default;
};

class CurveNetwork {
 public:
  const std::vector<glm::dvec3>& nodes() const { return nodes_; }
  const std::vector<NetworkCurve>& curves() const { return curves_; }
  const NetworkCurve& curve(int c) const { return curves_.at(std::size_t(c)); }

  int add_node(const glm::dvec3& p);
  // The polyline's ends are set to the nodes' positions. Throws InputError for bad nodes or fewer
  // than two points.
  int add_curve(int from, int to, std::vector<glm::dvec3> points, bool sharp = false);
  // Cuts curve c `along` mm from its start into two; the first part keeps index c, the second is
  // appended. Returns the new node. Holes through c gain the second part.
  int split_curve(int c, double along);
  // Removes the curve; nodes left without curves go too (indices of later nodes and curves shift)
  // and so do holes that used it.
  void remove_curve(int c);
  // A node between exactly two curves that run on into each other (within about 30 degrees; not a
  // corner, not closing a loop) is dissolved: the curves become one (sharp if both were), holes
  // follow. Returns false, changing nothing, for any other node.
  bool dissolve_node(int n);
  void set_sharp(int c, bool sharp) { curves_.at(std::size_t(c)).sharp = sharp; }
  // Replaces the curve's points (its ends stay on its nodes).
  void set_points(int c, std::vector<glm::dvec3> points);
  void move_node(int n, const glm::dvec3& p);  // the curves' ends follow

  // The axis to order a node's curves around where a tool knows it better than their directions
  // tell (a tube rising from a hole); zero where none is set.
  const glm::dvec3& node_axis(int n) const { return node_axes_.at(std::size_t(n)); }
  void set_node_axis(int n, const glm::dvec3& axis) { node_axes_.at(std::size_t(n)) = axis; }

  std::vector<int> curves_at(int node) const;
  double length(int c) const;

  // A hole is the set of curves around a face left open (sorted curve indices).
  const std::vector<std::vector<int>>& holes() const { return holes_; }
  bool has_hole(const std::vector<int>& curves) const;  // sorted curve indices
  void add_hole(std::vector<int> curves);
  void remove_hole(std::size_t index) { holes_.erase(holes_.begin() + long(index)); }

  // The surface's sides swapped (an open patch guessed facing the wrong way).
  bool flipped() const { return flipped_; }
  void set_flipped(bool flipped) { flipped_ = flipped; }

  const std::optional<SymmetryPlane>& symmetry() const { return symmetry_; }
  void set_symmetry(std::optional<SymmetryPlane> plane) { symmetry_ = plane; }

  bool operator==(const CurveNetwork&) const = default;

 private:
  std::vector<glm::dvec3> nodes_;
  std::vector<glm::dvec3> node_axes_;
  std::vector<NetworkCurve> curves_;
  std::vector<std::vector<int>> holes_;
  std::optional<SymmetryPlane> symmetry_;
  bool flipped_ = false;
};

bool operator==(const NetworkCurve& a, const NetworkCurve& b);

}  // namespace airclay
