// Catmull-Clark subdivision through OpenSubdiv (thesis section 4.4, figure 4.14: a Boolean's union
// subdivided stays smooth at the junction because its faces were kept as polygons). Edges whose
// dihedral angle exceeds a crease angle can be kept as infinitely sharp creases.
#pragma once

#include "core/mesh.hpp"

namespace airclay {

struct SubdivisionOptions {
  int levels = 1;                 // 1 ... kMaxSubdivisionLevels
  double crease_angle_deg = -1;   // edges bent more than this stay sharp; negative: no creases
};
inline constexpr int kMaxSubdivisionLevels = 6;

// Throws std::invalid_argument for levels outside 1 ... kMaxSubdivisionLevels.
Mesh subdivide_catmull_clark(const Mesh& mesh, const SubdivisionOptions& options);

}  // namespace airclay
