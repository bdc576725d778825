// Patch transformations (thesis section 3.3.2): the selected vertices move by an affine map while the
// rest of the mesh stays, so the faces between them stretch. The hand tools build the map about the
// selection's barycentre, in world space; this applies it in object space.
#pragma once

#include "core/math.hpp"
#include "modelling/vertex_selection.hpp"

namespace airclay {

// Applies `world` (a world-space affine map) to the selected vertices of a mesh drawn with `model`.
void transform_vertices(Mesh& mesh, const VertexSelection& selection, const glm::dmat4& model, const glm::dmat4& world);

// A world-space map turning and scaling about `centre`, then translating.
glm::dmat4 about_centre(const glm::dvec3& centre, const glm::dquat& rotation, const glm::dvec3& scale,
                        const glm::dvec3& translation);

}  // namespace airclay
