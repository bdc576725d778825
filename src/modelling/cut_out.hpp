// Cut out (thesis section 3.3.2, figure 3.12): the faces whose vertices are all selected are taken out
// of the mesh, either dropped (remove) or kept as a second mesh (split). Both parts keep their polygon
// faces and orientation, and neither has dangling vertices or edges: vertices left without a face go,
// and a vertex where the cut leaves two separate fans of faces (two holes touching at a corner) is
// split into one vertex per fan, so every boundary is a clean manifold loop.
#pragma once

#include "modelling/vertex_selection.hpp"

namespace airclay {

struct CutOut {
  Mesh kept;     // the faces not wholly selected
  Mesh removed;  // the faces wholly selected
  std::size_t removed_faces = 0;
};

CutOut cut_out(const Mesh& mesh, const VertexSelection& selection);

// The sub-mesh of the faces for which keep(face) is true, built as described above.
Mesh extract_faces(const Mesh& mesh, const std::vector<char>& keep);

}  // namespace airclay
