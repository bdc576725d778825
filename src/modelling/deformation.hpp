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
// The total-curvature energy E_T = ∫(k1² + k2²) (4.10). The thesis's table 4.1 linearises it as
// (L² − 2 L G) d = 0 with G = H² − K per vertex of the rest surface (mean and Gaussian curvature):
// `TotalThesis`, kept for comparison. That operator is not symmetric and charges a translated surface
// energy wherever G varies (L(G t) ≠ 0 for a constant t), so a rigid motion of F and H does not give a
// rigid result, and with detail constraints, whose right-hand side is rotation-consistent, the
// alternation fights it: the survey bar twisted 135° ends with edges stretched 16-fold (measured).
// `Total` (the default) keeps what that term does — stiffen the surface against stretching where it
// curves unevenly — in the part of −2 L G that sees ∇d: the G-weighted membrane term
// 2 ∫ G |∇d|², matrix C M⁻¹ C − 2 C_G, with C_G the cotan matrix whose edge weights are scaled by
// (G_i + G_j) / 2. It is symmetric positive semi-definite (Cholesky again), blind to translations, and its
// detail form is G-weighted ARAP beside the bending term's Laplacian editing. On a flat sheet (G = 0)
// both totals are the bending energy.
//
// Two ways to solve: the prefactored direct solvers above (the default: each solve is two triangular
// solves), or Krylov iterations to a relative residual |A d - b| / |b| of 1e-10: conjugate gradients
// (incomplete-Cholesky preconditioned) on the symmetric energies, BiCGSTAB (incomplete LU) on the
// non-symmetric total-curvature one. Not the thesis's 1e-4 (4.25): a fourth-order system's
// conditioning turned that into an error of 1.5 % of the size on the survey's bar and half the size on
// CGAL's camel; at 1e-10 the two agree within 1e-6 of the size (tested), at some hundred times the
// direct solve's cost (the camel's bending lift: 1 934 iterations, 390 ms against 1 ms).
// CG needs no factorisation (set-up is only the matrix) and starts from the last solution, which is
// what a live drag has; a direct solve does not get cheaper with a good guess.
//
// Live drags: `update` moves the handle from where the last update left the surface and runs a few
// detail alternations, so each frame costs a fixed amount while the shape keeps converging.
#pragma once

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/mesh.hpp"
#include "modelling/laplacian.hpp"

namespace airclay {

enum class DeformationEnergy { Membrane, Bending, Combined, Total, TotalThesis };
const char* to_string(DeformationEnergy e);
enum class DeformationSolver { Direct, ConjugateGradient };
const char* to_string(DeformationSolver s);

struct DeformationOptions {
  DeformationEnergy energy = DeformationEnergy::Total;
  // The combined energy's weights; the membrane's is per squared shell thickness, a share of the
  // surface's size (k_s / t² · E_S + k_b E_B), so the same weights give the same shape at any scale
  // and resolution of the mesh.
  double k_membrane = 1.0, k_bending = 1.0;
  // The default energy with detail constraints resists stretching too: an as-rigid-as-possible term
  // of this weight per squared shell thickness beside the total curvature's (0: the total curvature
  // alone).
  double stretch = 1.0;
  // > 0: F and H as soft constraints of this weight (λ1) times the system's mean diagonal (scale-free).
  double soft_weight = 0;
  bool detail = false;                       // detail-preserving constraints (non-linear)
  // Detail: fit each vertex a rotation and an isotropic scale, as the thesis does (4.16), rather than a
  // rotation alone. Bends a tube more evenly, but any stretch swells the surface round it (a lift of
  // CGAL's elephant: volume x1.49); the stretch term is then left out, as the thesis has none.
  bool similarity = false;
  double tolerance = 1e-4;                   // detail: stop when no vertex moves more than this x the size
  int max_iterations = 50;                   // detail: at most this many alternations per step
  int steps = 1;                             // detail: reach the handle's transform in this many steps
  DeformationSolver solver = DeformationSolver::Direct;
  double cg_tolerance = 1e-10;               // conjugate gradients: relative residual
};

struct DeformationReport {
  int iterations = 0;        // solves, over all steps
  double last_change = 0;    // detail: the largest vertex motion of the last iteration, / the size
  int cg_iterations = 0;     // conjugate gradients: iterations over all solves
  double cg_residual = 0;    // conjugate gradients: the largest relative residual a solve ended with
};

// Detail alternations a frame of a live drag runs (the deformation tool; its benchmark).
inline constexpr int kLiveAlternations = 2;

// The alternation's recent steps (Anderson acceleration): differences of the residuals f = step(d) - d
// and of the steps' results, the last iterate's f and step(d), and the targets they were taken toward;
// and the mixed iterate the next alternation starts from (what is shown is the plain step before it,
// so a caller continuing from that step, unchanged, goes on from the mixture).
struct AlternationHistory {
  Eigen::MatrixXd targets;
  std::vector<Eigen::VectorXd> residual_steps, result_steps;
  Eigen::VectorXd last_f, last_g;
  double last_norm = 0;
  Eigen::MatrixXd next;
};

// A drag in progress: the displacement (n x 3) the last update reached, empty before the first; and
// the alternation's history, which carries over while the handle holds still (so holding still
// converges as fast as one long solve).
struct DeformationDrag {
  Eigen::MatrixXd displacement;
  AlternationHistory history;
};

// The fraction f in [0, 1] of a rigid motion, about `centre`: the rotation slerped about it, the
// centre's own path a straight line. About the moved region's barycentre, a twist about the region's
// axis stays a twist at every fraction (about the origin it would swing the region off the axis): how
// a large deformation is reached in steps, or a drag replayed.
// (A matrix cannot tell a 300° turn from a −60° one: slerp takes the short way, so a matrix is taken
// in steps only as far as turns up to 180°; a longer turn is given as a path.)
glm::dmat4 partial_motion(const glm::dmat4& transform, double f, const glm::dvec3& centre = glm::dvec3(0.0));

// A motion given along its way: f in [0, 1] to the motion that far, path(1) the whole of it.
using MotionPath = std::function<glm::dmat4(double f)>;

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
  // the handle's rest positions); F stays at rest, or is moved by `fixed_transform`. In several steps
  // (options.steps) both motions are taken in fractions about their region's barycentre.
  std::vector<Vec3> deform(const glm::dmat4& transform, DeformationReport* report = nullptr,
                           const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;
  // The same along paths: step k of options.steps puts H at handle(k / steps), F at fixed(k / steps).
  // With detail constraints and more than one step, each step deforms the last step's result (the
  // system set up anew on it, a small motion from it), as the thesis takes large deformations.
  std::vector<Vec3> deform_along(const MotionPath& handle, const MotionPath& fixed, DeformationReport* report = nullptr) const;

  // One live update of a drag: the handle at `transform`, then `alternations` detail alternations
  // starting from where the drag's last update left the surface (the linear solution at the first).
  // Without detail constraints it is the linear solve, whatever `alternations` says.
  std::vector<Vec3> update(const glm::dmat4& transform, DeformationDrag& drag, int alternations,
                           DeformationReport* report = nullptr, const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;

  // The same with several handles: handle()[k] moved by transforms[group[k]] (group empty: all by
  // transforms[0]).
  std::vector<Vec3> update(const std::vector<glm::dmat4>& transforms, const std::vector<int>& group, DeformationDrag& drag,
                           int alternations, DeformationReport* report = nullptr,
                           const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;

  // Several handles, each with its own motion: handle()[k] follows paths[group[k]] (the handle given to
  // the constructor is their union). In options.steps steps, each set up anew on the last result.
  struct HandleMotions {
    std::vector<int> group;
    std::vector<MotionPath> paths;
  };
  std::vector<Vec3> deform_handles(const HandleMotions& handles, const MotionPath& fixed, DeformationReport* report = nullptr) const;

  std::size_t free_count() const { return free_.size(); }
  glm::dvec3 rest_barycentre(const std::vector<int>& region) const;
  // A matrix as a path: its fractions about the region's rest barycentre (partial_motion), the matrix
  // itself at the end. What deform() takes its transforms as.
  MotionPath matrix_path(const glm::dmat4& transform, const std::vector<int>& region) const;
  const std::vector<Vec3>& rest() const { return rest_; }
  const std::vector<int>& fixed() const { return fixed_; }
  const std::vector<int>& handle() const { return handle_; }
  const DeformationOptions& options() const { return options_; }

 private:
  Eigen::MatrixXd targets(const glm::dmat4& handle, const glm::dmat4& fixed) const;  // constrained displacements
  Eigen::MatrixXd targets(const std::vector<glm::dmat4>& handles, const std::vector<int>& group, const glm::dmat4& fixed) const;
  // A motion in `steps` steps, each on the last step's result: step(d, before, f, report) moves from
  // fraction `before` of the motion to `f` with d, this Deformer first, then one set up anew on the
  // last result; the steps' reports are summed into `report`.
  using StepFunction = std::function<std::vector<Vec3>(const Deformer&, double before, double f, DeformationReport&)>;
  std::vector<Vec3> in_steps(int steps, const StepFunction& step, DeformationReport* report) const;
  // update() toward the constrained displacements dc.
  std::vector<Vec3> update_to(const Eigen::MatrixXd& dc, DeformationDrag& drag, int alternations, DeformationReport* report) const;
  // The displacement solving the system with right-hand side b (n x 3, zero for the linear energies);
  // `guess` (a displacement, or empty) starts conjugate gradients.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& constrained, const Eigen::MatrixXd& b, const Eigen::MatrixXd& guess,
                        DeformationReport& report) const;
  // The detail right-hand side for the current displacement: rotations and scales fitted per vertex.
  Eigen::MatrixXd detail_rhs(const Eigen::MatrixXd& d) const;
  // `alternations` detail alternations from d toward the constraints dc; returns the last change.
  void alternate(const Eigen::MatrixXd& dc, Eigen::MatrixXd& d, int alternations, double tolerance,
                 DeformationReport& report, AlternationHistory& history) const;
  // The free rows of a vertex-by-vertex matrix: free x free and free x constrained (fixed_ then handle_).
  void split_free(const Eigen::SparseMatrix<double>& a, Eigen::SparseMatrix<double>& ff,
                  Eigen::SparseMatrix<double>& fc) const;
  std::vector<Vec3> positions(const Eigen::MatrixXd& d) const;
  Eigen::VectorXd harmonic_weights() const;  // per vertex: 0 on F, 1 on H, harmonic between

  Mesh mesh_;                                   // the rest shape (steps set up anew on moved copies)
  std::vector<Vec3> rest_;
  Eigen::MatrixXd rest_matrix_;                 // n x 3
  Laplacian laplacian_;
  Eigen::MatrixXd delta_;                       // rest differential coordinates M^-1 C x
  Eigen::VectorXd anisotropy_;                  // the total energies' G = H² − K per vertex
  // One-rings, flat: vertex i's neighbours are ring_vertex_[ring_start_[i] .. ring_start_[i + 1]), with
  // their cotan weights and rest edges x_j - x_i (the detail fit reads them every alternation).
  std::vector<int> ring_start_, ring_vertex_;
  std::vector<double> ring_weight_;
  std::vector<Eigen::Vector3d> ring_edge_;
  double size_ = 1;                             // bounding-box diagonal
  double membrane_scale_ = 1;                   // membrane terms beside bending: 1 / (shell thickness)²
  double soft_weight_ = 0;                      // λ as the system sees it                         // 1 / the mean vertex area: scales membrane terms beside bending
  std::vector<int> fixed_, handle_, free_, constrained_;  // constrained_ = fixed_ then handle_
  std::vector<int> slot_;                                 // vertex -> index among free_ (or -1)
  std::vector<int> constrained_slot_;                     // vertex -> index among constrained_ (or -1)
  DeformationOptions options_;
  Eigen::SparseMatrix<double> system_;    // energy's matrix: free x free (hard) or n x n (soft)
  Eigen::SparseMatrix<double> coupling_;  // free x constrained (hard)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;  // the symmetric energies
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;               // the total-curvature energy
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>> cg_;                              // symmetric, CG
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> bicgstab_;       // total, iterative
  // The system solved for rhs (rows: the unknowns), from `guess` (same shape, or empty) under CG.
  Eigen::MatrixXd system_solve(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& guess, DeformationReport& report) const;
};

}  // namespace airclay
