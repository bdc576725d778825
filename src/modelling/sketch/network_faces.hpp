// The faces of the polyline mesh (thesis section 2.3): the cycles of the curve network, found from a
// rotation system. At each node the curves leaving it are ordered around an estimated surface normal
// (the normal of the plane through their directions; where they spread in all three dimensions, as
// at a box's corner, along their mean direction), the normals' signs are made consistent along the
// curves and then turned outwards by a vote (away from the centroid; against the ends' mean at
// spread corners, which holds at convex ones), and each face is traced by turning, at every node,
// to the next curve clockwise. Faces are n-sided, non-planar and non-convex as drawn; faces the network's holes
// name are left out, and a face traced twice (both sides of an open patch) is kept once. A flipped
// network has every face turned the other way.
#pragma once

#include <vector>

#include "modelling/sketch/curve_network.hpp"

namespace airclay {

struct FaceSide {
  int curve = -1;
  bool reversed = false;  // walked from the curve's `to` node to its `from`
};

struct NetworkFace {
  std::vector<FaceSide> sides;  // counter-clockwise seen from outside
  std::vector<int> corners;     // the node each side starts at
  std::vector<int> curve_set() const;  // sorted curve indices
  int repeated_corner() const;         // a node the face runs through twice, or -1 (a simple face)
};

struct NetworkFaces {
  std::vector<NetworkFace> faces;
  std::vector<NetworkFace> holes;  // the cycles the network's holes left out
  std::vector<int> dangling;    // curves left out: an end without a continuation
  std::vector<glm::dvec3> node_normals;
};

NetworkFaces find_faces(const CurveNetwork& network);

// The face's boundary in order, the points of its curves (each side's last left out).
std::vector<glm::dvec3> face_loop(const CurveNetwork& network, const NetworkFace& face);
// A closed loop's area vector (core/polygon's Newell normal): the way a counter-clockwise loop
// looks out of, as long as twice its area.
glm::dvec3 loop_area(const std::vector<glm::dvec3>& loop);

}  // namespace airclay
