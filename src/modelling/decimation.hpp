// A coarse copy of a mesh for a live proxy: quadric edge collapses (OpenMesh's decimater, Garland and
// Heckbert's error) that never join two vertices of different labels, so regions such as a
// deformation's fixed part and handle keep their outline, and never flip a face. Each fine vertex
// remembers the coarse vertex it was collapsed into, so what it rides on is found near it on the
// surface, not merely near it in space (an elephant's trunk beside its leg).
#pragma once

#include <cstddef>
#include <vector>

#include "core/mesh.hpp"

namespace airclay {

struct Decimation {
  Mesh coarse;                      // triangles, in the fine mesh's space
  std::vector<int> fine_vertex;     // coarse vertex -> the fine vertex it is
  std::vector<int> representative;  // fine vertex -> the coarse vertex it was collapsed into (its own if kept)
};

// About `target_vertices` vertices (fewer collapses where labels or flips forbid them); polygons are
// fanned into triangles first. labels: one per vertex (any values), or empty for none.
Decimation decimate(const Mesh& mesh, const std::vector<int>& labels, std::size_t target_vertices);

}  // namespace airclay
