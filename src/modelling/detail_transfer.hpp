// Carries a coarse mesh's motion to the fine mesh it was decimated from (multiresolution editing, in
// the spirit of Kobbelt et al. 1998 and Botsch and Kobbelt 2004): each fine vertex rides on the coarse
// triangle nearest it among those round the coarse vertex it was collapsed into, as the foot point's
// barycentric coordinates there plus its offset from the foot. Moved, the foot follows the triangle's
// corners and the offset turns with their rotations (each coarse vertex's one-ring fitted by the
// nearest rotation), blended by the same coordinates: continuous across triangles, three corners a
// vertex, so a frame costs little more than reading the fine mesh once.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "core/mesh.hpp"

namespace airclay {

class DetailTransfer {
 public:
  // fine_rest: the fine mesh's rest positions; representative: fine vertex -> coarse vertex (or -1:
  // the vertex stays where it is).
  DetailTransfer(const std::vector<Vec3>& fine_rest, const Mesh& coarse_rest, const std::vector<int>& representative);

  // The fine positions for the coarse vertices at `coarse_moved`.
  std::vector<Vec3> apply(const std::vector<Vec3>& coarse_moved) const;

 private:
  struct Ride {
    std::array<int, 3> corner{-1, -1, -1};  // coarse vertices; corner[0] < 0: stays at rest
    std::array<double, 3> weight{0, 0, 0};  // barycentric coordinates of the foot
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the foot, at rest
  };
  std::vector<Ride> rides_;
  std::vector<Vec3> fine_rest_;
  // Coarse one-rings, flat (vertex i's neighbours ring_vertex_[ring_start_[i] .. ring_start_[i + 1])),
  // and the rest edges to them, for the per-vertex rotation fit.
  std::vector<int> ring_start_, ring_vertex_;
  std::vector<Eigen::Vector3d> ring_edge_;
};

}  // namespace airclay
