// Polygons that share a vertex but no edge there (two solids touching at a point) make a vertex no
// half-edge mesh can hold. Such a vertex is split: one copy per fan of polygons joined through edges
// at it, as CGAL's corefinement leaves it.
#pragma once

#include <vector>

namespace airclay {

// Faces are vertex indices (consistently oriented); vertices [0, vertex_count). Returns, for every
// copy it makes, the vertex it copies; the copies are numbered from vertex_count on, in that order.
std::vector<int> split_pinched_vertices(std::vector<std::vector<int>>& faces, int vertex_count);

}  // namespace airclay
