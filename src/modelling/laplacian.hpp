// Discrete Laplace-Beltrami operator (thesis eq. 4.18, 4.19): the cotangent stiffness matrix C
// (symmetric, negative semi-definite: C_ij = (cot a_ij + cot b_ij) / 2 for an edge, rows summing to 0)
// and the mixed Voronoi area of each vertex (Meyer et al.: Voronoi where a triangle is not obtuse,
// otherwise half or a quarter of its area), so that L = M^-1 C. Polygons count through a fan of
// triangles from their first corner (a virtual triangulation: the mesh keeps its faces).
#pragma once

#include <Eigen/Sparse>

#include "core/mesh.hpp"

namespace airclay {

struct Laplacian {
  Eigen::SparseMatrix<double> stiffness;  // C, n x n
  Eigen::VectorXd area;                   // mixed Voronoi area per vertex (M's diagonal)
};

Laplacian cotangent_laplacian(const Mesh& mesh);

}  // namespace airclay
