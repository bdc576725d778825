// How a deformed mesh differs from its rest shape, for any result (ours, CGAL's, the survey's): the
// measures issue 6 compares deformations by. Same connectivity, positions `moved` per vertex.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/mesh.hpp"

namespace airclay {

struct DeformationQuality {
  double arap_energy = 0;      // Σ_i Σ_j |w_ij| |e'_ij − R_i e_ij|², R_i fitted per vertex (cotan weights)
  double mean_strain = 0;      // mean over edges of | |e'| − |e| | / |e|
  double max_strain = 0;
  double mean_dihedral_change = 0;  // radians, mean over interior edges
  double volume_ratio = 1;          // enclosed volume after / before (closed meshes; 1 for open ones)
  double area_ratio = 1;            // surface area after / before
  double mean_angle_change = 0;     // radians, mean over the faces' corners
  int flipped_faces = 0;            // faces whose normal turned by more than 90 degrees from its rest one
  // ‖L x' − T δ‖ / ‖δ‖ (area-weighted): how far the result's differential coordinates are from the rest
  // ones turned and scaled by the similarity T_i fitted per vertex (4.16): 0 when details are kept.
  double detail_residual = 0;
  // ∫ (k1² + k2²) dA = Σ A_i (4 H_i² − 2 K_i) over interior vertices, of the result and of the rest shape.
  double total_curvature = 0, rest_total_curvature = 0;
  // With targets: the largest distance of a fixed / handle vertex from where its transform puts it.
  double fixed_residual = 0, handle_residual = 0;
};

// Where the regions were asked to go (for the constraint residuals).
struct DeformationTargets {
  std::vector<int> fixed, handle;
  glm::dmat4 fixed_transform{1.0}, handle_transform{1.0};
};

DeformationQuality deformation_quality(const Mesh& rest, const std::vector<Vec3>& moved,
                                       const DeformationTargets* targets = nullptr);

}  // namespace airclay
