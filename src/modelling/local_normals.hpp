// Keeps normals right after a local edit moved some vertices: the faces around them and the vertices of
// those faces are recomputed, nothing else, so a sculpt stroke on a large mesh costs what it touches.
#pragma once

#include <vector>

#include "core/mesh.hpp"

namespace airclay {

void update_normals_around(Mesh& mesh, const std::vector<int>& moved_vertices);

}  // namespace airclay
