// Deformation by variational energies (thesis section 4.3, table 4.1): the user fixes a region F and
// moves a handle region H; the displacement d of the free vertices minimises an energy of the surface
// — membrane E_S (∫|∇d|², the Laplace equation L d = 0), bending E_B (∫|Δd|², L² d = 0) or their
// combination k_s E_S + k_b E_B — with F and H as hard constraints (eliminated from the unknowns, so
// F stays put and H lands exactly on its target) or soft ones (weight λ: 4.21).
//
// The system matrix depends only on the mesh, the energy and which vertices are constrained: it is
// factorised once (sparse Cholesky, Eigen's SimplicialLDLT) and each new handle position costs two
// triangular solves, which is what dragging a handle live needs.
//
// Detail-preserving constraints (4.16, 4.22, 4.23), on request: the surface's details are kept in their
// natural orientation by per-vertex rotations and isotropic scales, alternating between fitting them
// to the current shape (one 3x3 SVD per vertex) and solving with the rotated details as right-hand
// side — the same factorised matrix every time. For the membrane energy that is ARAP (edges rotated),
// for the bending energy Laplacian editing (differential coordinates rotated), combined: both.
//
// The total-curvature energy E_T = ∫(k1² + k2²) (4.10) linearised as the thesis's table 4.1 gives it:
// (L² − 2 L G) d = 0 with G = H² − K per vertex of the rest surface (mean and Gaussian curvature); its
// matrix is not symmetric, so it is factorised by sparse LU (the thesis uses conjugate gradients on the
// least-squares form, 4.25). Multiplied by M it is C M^-1 C − 2 C G: the bending matrix stiffened where
// the surface curves unevenly.
#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/mesh.hpp"
#include "modelling/laplacian.hpp"

namespace airclay {

enum class DeformationEnergy { Membrane, Bending, Combined, Total };
const char* to_string(DeformationEnergy e);

struct DeformationOptions {
  DeformationEnergy energy = DeformationEnergy::Total;
  double k_membrane = 1.0, k_bending = 1.0;  // the combined energy's weights
  double soft_weight = 0;                    // > 0: F and H as soft constraints of this weight (λ1)
  bool detail = false;                       // detail-preserving constraints (non-linear)
  double tolerance = 1e-4;                   // detail: stop when no vertex moves more than this x the size
  int max_iterations = 50;                   // detail: at most this many alternations per step
  int steps = 1;                             // detail: reach the handle's transform in this many steps
};

struct DeformationReport {
  int iterations = 0;        // solves, over all steps
  double last_change = 0;    // detail: the largest vertex motion of the last iteration, / the size
};

class DeformationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Deformer {
 public:
  // Factorises the system for this mesh, the fixed and the handle vertices (sorted unique indices,
  // disjoint). Throws DeformationError for empty or overlapping regions, or a system that cannot be
  // factorised (a free part with no constrained vertex, e.g. another component).
  Deformer(const Mesh& mesh, std::vector<int> fixed, std::vector<int> handle, const DeformationOptions& options);

  // The mesh's vertex positions with the handle moved by `transform` (a 4x4 affine matrix applied to
  // the handle's rest positions); F stays at rest, or is moved by `fixed_transform` (all at once).
  std::vector<Vec3> deform(const glm::dmat4& transform, DeformationReport* report = nullptr,
                           const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;

  std::size_t free_count() const { return free_.size(); }

 private:
  Eigen::MatrixXd targets(const glm::dmat4& handle, const glm::dmat4& fixed) const;  // constrained displacements
  // The displacement solving the system with right-hand side b (n x 3, zero for the linear energies).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& constrained, const Eigen::MatrixXd& b) const;
  // The detail right-hand side for the current displacement: rotations and scales fitted per vertex.
  Eigen::MatrixXd detail_rhs(const Eigen::MatrixXd& d) const;

  std::vector<Vec3> rest_;
  Eigen::MatrixXd rest_matrix_;                 // n x 3
  Laplacian laplacian_;
  Eigen::MatrixXd delta_;                       // rest differential coordinates M^-1 C x
  std::vector<std::vector<std::pair<int, double>>> ring_;  // per vertex: neighbours and cotan weights
  double size_ = 1;                             // bounding-box diagonal
  std::vector<int> fixed_, handle_, free_, constrained_;  // constrained_ = fixed_ then handle_
  std::vector<int> slot_;                                 // vertex -> index among free_ (or -1)
  DeformationOptions options_;
  Eigen::SparseMatrix<double> system_;    // energy's matrix: free x free (hard) or n x n (soft)
  Eigen::SparseMatrix<double> coupling_;  // free x constrained (hard)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;  // the symmetric energies
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;               // the total-curvature energy
  template <typename Rhs>
  Eigen::MatrixXd factor_solve(const Rhs& rhs) const {
    return options_.energy == DeformationEnergy::Total ? Eigen::MatrixXd(lu_.solve(rhs)) : Eigen::MatrixXd(solver_.solve(rhs));
  }
};

}  // namespace airclay
