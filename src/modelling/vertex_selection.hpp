// Selections of a mesh's vertices for the local tools (thesis section 3.3.2, figure 3.11): the vertices
// inside a sphere on the fingertip, or on one side of a plane attached to the hand. Regions are given in
// world space with the object's model matrix, so a scaled or turned object selects what the user sees.
// A selection is a sorted list of unique vertex indices.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/mesh.hpp"

namespace airclay {

using VertexSelection = std::vector<int>;

struct SphereRegion {
  glm::dvec3 center{0.0};
  double radius = 0;
};

// The half-space n·x >= offset: the side the normal points to.
struct PlaneRegion {
  glm::dvec3 normal{0, 1, 0};
  double offset = 0;
};

VertexSelection select_vertices(const Mesh& mesh, const glm::dmat4& model, const SphereRegion& sphere);
VertexSelection select_vertices(const Mesh& mesh, const glm::dmat4& model, const PlaneRegion& plane);

// The union of two selections.
VertexSelection merge_selections(const VertexSelection& a, const VertexSelection& b);

// The mean of the selected vertices, object space (the origin for an empty selection).
glm::dvec3 selection_barycentre(const Mesh& mesh, const VertexSelection& selection);

// Whether every index is a vertex of the mesh (selections outlive meshes in undo histories).
bool selection_fits(const Mesh& mesh, const VertexSelection& selection);

}  // namespace airclay
