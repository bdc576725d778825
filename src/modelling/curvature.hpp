// Discrete Gaussian curvature per vertex: the angle defect (2 pi minus the corner angles around an
// interior vertex) over its share of the area of its faces. Summed, the defects obey Gauss-Bonnet
// (2 pi times the Euler characteristic for a closed mesh). Polygons count through a fan of triangles.
// Boundary vertices get 0 (their defect measures the boundary's turning, not the surface).
#pragma once

#include <vector>

#include "core/mesh.hpp"

namespace airclay {

std::vector<double> angle_defects(const Mesh& mesh);
std::vector<double> gaussian_curvature(const Mesh& mesh);

}  // namespace airclay
