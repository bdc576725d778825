// Sculpture and extrusion (thesis section 3.3.2, figure 3.13): a sphere on the fingertip works as a
// magnet on the surface. Each vertex inside the sphere moves along its own normal to the sphere's
// surface: sculpting pushes it inwards (against the normal), so the sphere carves a dent; extruding
// pulls it outwards (along the normal), so the surface wraps the sphere's far side and a bump grows.
// Either way the modified area takes the sphere's hemispherical profile, and applying the same sphere
// twice changes nothing: the surface leaves the sphere and stays out of it.
#pragma once

#include "core/math.hpp"
#include "modelling/vertex_selection.hpp"

namespace airclay {

enum class MagnetMode { Sculpt, Extrude };

struct MagnetResult {
  VertexSelection moved;     // the vertices that moved
  double max_displacement = 0;  // world mm
};

// sphere: world space; model: the object's matrix. Normals of the touched area are updated.
MagnetResult apply_magnet(Mesh& mesh, const glm::dmat4& model, const SphereRegion& sphere, MagnetMode mode);

}  // namespace airclay
