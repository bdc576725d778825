// A planar polygon seen in a coordinate plane, with exact tests of points against it (internal to
// modelling/): the coplanar imprint, the contact polygons' exact test and the concave faces cut for
// contact mode all ask the same questions of a face.
#pragma once

#include <vector>

#include "core/mesh.hpp"

namespace airclay {

// A planar face seen in the coordinate plane (axes i, j).
struct Polygon2 {
  std::vector<Vec3> corners;
  int i = 0, j = 1;
  int turn = 0;  // the sign of its orientation in that plane; 0: not strictly convex there

  int side(std::size_t k, const Vec3& w) const;  // > 0 inside edge k's half-plane
};

// Convex (every turn the same way, straight corners allowed) gives the turn; else turn 0.
Polygon2 polygon2(const std::vector<Vec3>& corners, int i, int j);
// The same in the coordinate plane its Newell normal is most along.
Polygon2 polygon2(const std::vector<Vec3>& corners);

// Where w is with respect to a convex polygon: outside, inside, on edge k's inside, or on corner k.
struct PointPlace {
  enum Kind { Outside, Inside, OnEdge, OnCorner } kind = Outside;
  int index = -1;
};

PointPlace place(const Polygon2& poly, const Vec3& w);

// Whether a face's corners leave its plane by more than 1e-10 of its size. A planar face turned in
// doubles is non-planar by a rounding (its virtual triangles are needed for the exact tests), but its
// pieces need no diagonal: their volume is off by no more than that.
bool visibly_non_planar(const std::vector<Vec3>& corners);
bool visibly_non_planar(const Mesh& mesh, Mesh::FaceHandle f);

}  // namespace airclay
