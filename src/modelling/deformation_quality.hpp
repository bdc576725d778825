// How a deformed mesh differs from its rest shape, for any result (ours, CGAL's, the survey's): the
// measures issue 6 compares deformations by. Same connectivity, positions `moved` per vertex.
#pragma once

#include <vector>

#include "core/mesh.hpp"

namespace airclay {

struct DeformationQuality {
  double arap_energy = 0;      // Σ_i Σ_j |w_ij| |e'_ij − R_i e_ij|², R_i fitted per vertex (cotan weights)
  double mean_strain = 0;      // mean over edges of | |e'| − |e| | / |e|
  double max_strain = 0;
  double mean_dihedral_change = 0;  // radians, mean over interior edges
};

DeformationQuality deformation_quality(const Mesh& rest, const std::vector<Vec3>& moved);

}  // namespace airclay
