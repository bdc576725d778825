// Whether a mesh crosses itself (two faces meeting other than at the edges and corners they share):
// the Booleans' inputs must not, or their results carry the crossings along. Faces are tested as
// the triangles of a fan from their first corner, with CGAL's exact self-intersection test.
#pragma once

#include <optional>
#include <utility>

#include "core/mesh.hpp"

namespace airclay {

// Two faces that cross each other, or none.
std::optional<std::pair<int, int>> find_self_intersection(const Mesh& mesh);

}  // namespace airclay
