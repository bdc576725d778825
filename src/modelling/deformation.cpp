#include "modelling/deformation.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "modelling/curvature.hpp"
#include "modelling/nearest_rotation.hpp"

#include <glm/gtc/quaternion.hpp>

namespace airclay {

const char* to_string(DeformationEnergy e) {
  switch (e) {
    case DeformationEnergy::Membrane: return "membrane";
    case DeformationEnergy::Bending: return "bending";
    case DeformationEnergy::Combined: return "combined";
    case DeformationEnergy::Total: return "total";
    case DeformationEnergy::TotalThesis: return "total-thesis";
  }
  return "?";
}

glm::dmat4 partial_motion(const glm::dmat4& transform, double f, const glm::dvec3& centre) {
  const glm::dquat full = glm::quat_cast(glm::dmat3(transform));
  const glm::dvec3 moved(transform * glm::dvec4(centre, 1.0));
  return glm::translate(glm::dmat4(1.0), centre + f * (moved - centre)) *
         glm::dmat4(glm::mat3_cast(glm::slerp(glm::dquat(1, 0, 0, 0), full, f))) * glm::translate(glm::dmat4(1.0), -centre);
}

const char* to_string(DeformationSolver s) {
  return s == DeformationSolver::Direct ? "direct" : "cg";
}

namespace {

// The thickness of the shell whose stretching the membrane terms stand for, as a share of the square
// root of the surface's area (2 %: CGAL's elephant lifted keeps its volume within 1 % of CGAL's ARAP,
// 4 % let the camel swell by 11 %, 1 % did not converge on the survey's 135-degree bar twist).
constexpr double kShellThickness = 0.02;

// A step's report added to the whole motion's: its work summed, its last change the last step's.
void add_step(DeformationReport& whole, const DeformationReport& step) {
  whole.iterations += step.iterations;
  whole.last_change = step.last_change;
  whole.cg_iterations += step.cg_iterations;
  whole.cg_residual = std::max(whole.cg_residual, step.cg_residual);
}

// Below this many vertices a part, the detail fit runs on one thread (starting threads costs more).
constexpr std::size_t kParallelVertices = 1024;

bool symmetric(DeformationEnergy e) { return e != DeformationEnergy::TotalThesis; }

double mesh_diagonal(const std::vector<Vec3>& p) {
  if (p.empty()) return 0;
  Vec3 lo = p[0], hi = p[0];
  for (const Vec3& q : p) lo.minimize(q), hi.maximize(q);
  return (hi - lo).norm();
}

Eigen::VectorXd inverse(const Eigen::VectorXd& area) {
  Eigen::VectorXd out = area;
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = area[i] > 0 ? 1.0 / area[i] : 0.0;
  return out;
}

// G = H² − K per vertex of the rest surface (mean curvature H = |L x| / 2, Gaussian K = angle defect
// over area); 0 on the boundary, where neither is the surface's.
Eigen::VectorXd anisotropy(const Mesh& mesh, const Laplacian& l) {
  const int n = int(mesh.n_vertices());
  Eigen::MatrixXd x(n, 3);
  for (auto v : mesh.vertices()) x.row(v.idx()) << mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2];
  const Eigen::MatrixXd lx = inverse(l.area).asDiagonal() * (l.stiffness * x);
  const std::vector<double> defect = angle_defects(mesh);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (auto v : mesh.vertices()) {
    const int i = v.idx();
    if (mesh.is_boundary(v) || l.area[i] <= 0) continue;
    const double h = 0.5 * lx.row(i).norm(), k = defect[std::size_t(i)] / l.area[i];
    g[i] = std::max(h * h - k, 0.0);
  }
  return g;
}

// -C with each edge's weight scaled by (G_i + G_j) / 2: the membrane matrix of a surface whose
// stiffness varies as G does (symmetric, rows summing to zero). Negative cotan weights (obtuse
// corners) are dropped here: times a large G they would make the matrix indefinite (measured on CGAL's
// dino, 16 % of whose weights are negative: the detail alternation diverged).
Eigen::SparseMatrix<double> weighted_membrane(const Laplacian& l, const Eigen::VectorXd& g) {
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(l.stiffness.rows());
  for (int k = 0; k < l.stiffness.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, k); it; ++it) {
      if (it.row() == it.col()) continue;
      const double w = std::max(it.value(), 0.0) * 0.5 * (g[it.row()] + g[it.col()]);
      t.emplace_back(int(it.row()), int(it.col()), -w);
      diagonal[it.row()] += w;
    }
  for (Eigen::Index i = 0; i < diagonal.size(); ++i) t.emplace_back(int(i), int(i), diagonal[i]);
  Eigen::SparseMatrix<double> out(l.stiffness.rows(), l.stiffness.cols());
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

// The weight of the stretch term beside the total curvature's (DeformationOptions::stretch): with
// detail constraints only, where its rotations make it blind to turning (linear, it would resist the
// turn a bend needs).
double stretch_weight(const DeformationOptions& o, double membrane_scale) {
  return o.energy == DeformationEnergy::Total && o.detail && !o.similarity ? o.stretch * membrane_scale : 0.0;
}

// The energy's matrix A: membrane -C, bending C M^-1 C (symmetric positive semi-definite), combined
// their weighted sum (the membrane's times `membrane_scale`, so both scale alike); total:
// C M^-1 C + 2 (-C_G), the G-weighted membrane term (symmetric), and with details the stretch term;
// the thesis's total C M^-1 C - 2 C G (M times L² - 2 L G: not symmetric).
Eigen::SparseMatrix<double> energy_matrix(const Laplacian& l, const Eigen::VectorXd& g, const DeformationOptions& o,
                                          double membrane_scale) {
  const Eigen::SparseMatrix<double> membrane = -l.stiffness;
  if (o.energy == DeformationEnergy::Membrane) return membrane;
  const Eigen::VectorXd inverse_area = inverse(l.area);
  const Eigen::SparseMatrix<double> bending = l.stiffness * inverse_area.asDiagonal() * l.stiffness;
  if (o.energy == DeformationEnergy::Bending) return bending;
  if (o.energy == DeformationEnergy::Total) return bending + 2.0 * weighted_membrane(l, g) + stretch_weight(o, membrane_scale) * membrane;
  if (o.energy == DeformationEnergy::TotalThesis) return bending - 2.0 * Eigen::SparseMatrix<double>(l.stiffness * g.asDiagonal());
  return o.k_membrane * membrane_scale * membrane + o.k_bending * bending;
}

void check_region(const Mesh& mesh, const std::vector<int>& r, const char* what) {
  if (r.empty()) throw DeformationError(std::string("the ") + what + " region selects no vertex");
  for (int v : r)
    if (v < 0 || v >= int(mesh.n_vertices()))
      throw DeformationError(std::string("the ") + what + " region names vertex " + std::to_string(v) +
                             ", which the mesh does not have");
}

}  // namespace

Deformer::Deformer(const Mesh& mesh, std::vector<int> fixed, std::vector<int> handle, const DeformationOptions& options)
    : mesh_(mesh), fixed_(std::move(fixed)), handle_(std::move(handle)), options_(options) {
  std::sort(fixed_.begin(), fixed_.end());
  fixed_.erase(std::unique(fixed_.begin(), fixed_.end()), fixed_.end());
  std::sort(handle_.begin(), handle_.end());
  handle_.erase(std::unique(handle_.begin(), handle_.end()), handle_.end());
  check_region(mesh, fixed_, "fixed");
  check_region(mesh, handle_, "handle");
  std::vector<int> both;
  std::set_intersection(fixed_.begin(), fixed_.end(), handle_.begin(), handle_.end(), std::back_inserter(both));
  if (!both.empty())
    throw DeformationError("the fixed and handle regions share " + std::to_string(both.size()) + " vertices (e.g. " +
                           std::to_string(both[0]) + ")");
  const int n = int(mesh.n_vertices());
  for (auto v : mesh.vertices()) rest_.push_back(mesh.point(v));
  rest_matrix_.resize(n, 3);
  for (int v = 0; v < n; ++v) rest_matrix_.row(v) << rest_[v][0], rest_[v][1], rest_[v][2];
  laplacian_ = cotangent_laplacian(mesh);
  size_ = std::max(mesh_diagonal(rest_), 1e-300);
  // Membrane terms beside bending as a shell's: stretching over bending goes as 1 / thickness², and a
  // thickness that is a share of the surface's size keeps the shape the same at any scale and any
  // resolution (per mean vertex area instead, CGAL's elephant and its 16 times finer refinement
  // differed, and the survey's 120-degree cylinder bend did not converge).
  const double area = laplacian_.area.sum();
  membrane_scale_ = area > 0 ? 1.0 / (kShellThickness * kShellThickness * area) : 1.0;
  if (options_.detail) {
    delta_ = inverse(laplacian_.area).asDiagonal() * (laplacian_.stiffness * rest_matrix_);
    ring_start_.assign(std::size_t(n) + 1, 0);
    for (int k = 0; k < laplacian_.stiffness.outerSize(); ++k) {  // column k: vertex k's neighbours (C symmetric)
      for (Eigen::SparseMatrix<double>::InnerIterator it(laplacian_.stiffness, k); it; ++it) {
        if (it.row() == it.col()) continue;
        ring_vertex_.push_back(int(it.row()));
        ring_weight_.push_back(it.value());
        ring_edge_.push_back((rest_matrix_.row(it.row()) - rest_matrix_.row(k)).transpose());
      }
      ring_start_[std::size_t(k) + 1] = int(ring_vertex_.size());
    }
  }
  constrained_ = fixed_;
  constrained_.insert(constrained_.end(), handle_.begin(), handle_.end());
  constrained_slot_.assign(n, -1);
  for (std::size_t k = 0; k < constrained_.size(); ++k) constrained_slot_[constrained_[k]] = int(k);
  slot_.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (constrained_slot_[v] < 0) slot_[v] = int(free_.size()), free_.push_back(v);
  if (options_.energy == DeformationEnergy::Total || options_.energy == DeformationEnergy::TotalThesis)
    anisotropy_ = anisotropy(mesh, laplacian_);
  Eigen::SparseMatrix<double> a = energy_matrix(laplacian_, anisotropy_, options_, membrane_scale_);
  // A vertex on no face has no energy to move it: it stays where it is (its row left empty, the
  // factorisation failed).
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) a.coeffRef(v.idx(), v.idx()) += 1.0;
  if (options_.soft_weight > 0) {  // (A + λ S) d = λ S t over all vertices, λ relative to A's diagonal
    system_ = a;
    soft_weight_ = options_.soft_weight * a.diagonal().cwiseAbs().mean();
    for (int v : constrained_) system_.coeffRef(v, v) += soft_weight_;
  } else {  // A_ff d_f = -A_fc d_c
    split_free(a, system_, coupling_);
  }
  if (system_.rows() > 0) {
    Eigen::ComputationInfo info;
    system_.makeCompressed();
    if (options_.solver == DeformationSolver::ConjugateGradient) {
      if (!symmetric(options_.energy)) {
        bicgstab_.setTolerance(options_.cg_tolerance);
        bicgstab_.compute(system_);
        info = bicgstab_.info();
      } else {
        cg_.setTolerance(options_.cg_tolerance);
        cg_.compute(system_);
        info = cg_.info();
      }
    } else if (!symmetric(options_.energy)) {
      lu_.compute(system_);
      info = lu_.info();
    } else {
      solver_.compute(system_);
      info = solver_.info();
    }
    if (info != Eigen::Success)
      throw DeformationError("the deformation system cannot be factorised: is every part of the mesh joined to a "
                             "fixed or handle vertex?");
  }
}

void Deformer::split_free(const Eigen::SparseMatrix<double>& a, Eigen::SparseMatrix<double>& ff_block,
                          Eigen::SparseMatrix<double>& fc_block) const {
  std::vector<Eigen::Triplet<double>> ff, fc;
  for (int k = 0; k < a.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
      const int r = int(it.row()), c = int(it.col());
      if (slot_[r] < 0) continue;
      if (slot_[c] >= 0) ff.emplace_back(slot_[r], slot_[c], it.value());
      else fc.emplace_back(slot_[r], constrained_slot_[c], it.value());
    }
  ff_block.resize(Eigen::Index(free_.size()), Eigen::Index(free_.size()));
  ff_block.setFromTriplets(ff.begin(), ff.end());
  fc_block.resize(Eigen::Index(free_.size()), Eigen::Index(constrained_.size()));
  fc_block.setFromTriplets(fc.begin(), fc.end());
}

Eigen::MatrixXd Deformer::targets(const glm::dmat4& transform, const glm::dmat4& fixed) const {
  return targets(std::vector<glm::dmat4>{transform}, {}, fixed);
}

Eigen::MatrixXd Deformer::targets(const std::vector<glm::dmat4>& transforms, const std::vector<int>& group,
                                  const glm::dmat4& fixed) const {
  Eigen::MatrixXd d(Eigen::Index(constrained_.size()), 3);  // displacements of the constrained vertices
  for (std::size_t k = 0; k < constrained_.size(); ++k) {
    const Vec3& p = rest_[constrained_[k]];
    glm::dvec3 moved(p[0], p[1], p[2]);
    const std::size_t h = k - fixed_.size();  // among the handle's vertices
    const glm::dmat4& t = k < fixed_.size() ? fixed : transforms[group.empty() ? 0 : std::size_t(group[h])];
    moved = glm::dvec3(t * glm::dvec4(moved, 1.0));
    for (int c = 0; c < 3; ++c) d(Eigen::Index(k), c) = moved[c] - p[c];
  }
  // Beyond a billion times the mesh's size doubles no longer hold its shape (a translation by 1e155
  // put every vertex at one point, or NaN).
  const double farthest = d.size() ? d.cwiseAbs().maxCoeff() : 0.0;
  if (!(farthest <= 1e9 * size_))
    throw DeformationError("the motion moves its region more than a billion times the mesh's size: too far to keep "
                           "the mesh's shape");
  return d;
}

Eigen::MatrixXd Deformer::system_solve(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& guess,
                                       DeformationReport& report) const {
  if (options_.solver == DeformationSolver::Direct)
    return !symmetric(options_.energy) ? Eigen::MatrixXd(lu_.solve(rhs)) : Eigen::MatrixXd(solver_.solve(rhs));
  Eigen::MatrixXd out(rhs.rows(), rhs.cols());
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    const Eigen::VectorXd start = guess.size() ? Eigen::VectorXd(guess.col(c)) : Eigen::VectorXd::Zero(rhs.rows());
    if (!symmetric(options_.energy)) {
      out.col(c) = bicgstab_.solveWithGuess(rhs.col(c), start);
      report.cg_iterations += int(bicgstab_.iterations());
      report.cg_residual = std::max(report.cg_residual, bicgstab_.error());
    } else {
      out.col(c) = cg_.solveWithGuess(rhs.col(c), start);
      report.cg_iterations += int(cg_.iterations());
      report.cg_residual = std::max(report.cg_residual, cg_.error());
    }
  }
  return out;
}

Eigen::MatrixXd Deformer::solve(const Eigen::MatrixXd& dc, const Eigen::MatrixXd& b, const Eigen::MatrixXd& guess,
                                DeformationReport& report) const {
  const Eigen::Index n = Eigen::Index(rest_.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 3);
  if (options_.soft_weight > 0) {  // (A + λ S) d = λ S t + b
    Eigen::MatrixXd rhs = b;
    for (std::size_t k = 0; k < constrained_.size(); ++k) rhs.row(constrained_[k]) += soft_weight_ * dc.row(Eigen::Index(k));
    return system_solve(rhs, guess, report);
  }
  for (std::size_t k = 0; k < constrained_.size(); ++k) d.row(constrained_[k]) = dc.row(Eigen::Index(k));
  if (free_.empty()) return d;
  Eigen::MatrixXd rhs = -(coupling_ * dc);  // A_ff d_f = b_f - A_fc d_c
  Eigen::MatrixXd guess_free;
  if (guess.size()) guess_free.resize(Eigen::Index(free_.size()), 3);
  for (std::size_t k = 0; k < free_.size(); ++k) {
    rhs.row(Eigen::Index(k)) += b.row(free_[k]);
    if (guess.size()) guess_free.row(Eigen::Index(k)) = guess.row(free_[k]);
  }
  const Eigen::MatrixXd df = system_solve(rhs, guess_free, report);
  for (std::size_t k = 0; k < free_.size(); ++k) d.row(free_[k]) = df.row(Eigen::Index(k));
  return d;
}

Eigen::MatrixXd Deformer::detail_rhs(const Eigen::MatrixXd& d) const {
  const Eigen::Index n = Eigen::Index(rest_.size());
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // one vertex a row, contiguous
  const Rows x = rest_matrix_ + d;
  // Per vertex: the rotation taking its rest edges nearest its current ones (cotan weights, their
  // size: obtuse corners give negative ones); with `similarity` times the isotropic scale between
  // them, as the thesis has it (4.16). Not by default: a fitted scale makes any stretch natural, so a
  // lift that stretches a leg swells it all round, and the alternation lets that grow (CGAL's elephant
  // lifted by a fifth of its height: volume x1.49, CGAL's ARAP x1.07).
  // Each vertex's fit and row of the right-hand side are its own: split over the cores (the fit was
  // four fifths of a live frame).
  std::vector<Eigen::Matrix3d> turn(std::size_t(n), Eigen::Matrix3d::Identity());
  parallel_ranges(std::size_t(n), [&](std::size_t first, std::size_t end) {
    for (auto i = Eigen::Index(first); i < Eigen::Index(end); ++i) {
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      double rest_length = 0, length = 0;
      for (int k = ring_start_[std::size_t(i)]; k < ring_start_[std::size_t(i) + 1]; ++k) {
        const Eigen::Vector3d& e = ring_edge_[std::size_t(k)];
        const Eigen::Vector3d f = (x.row(ring_vertex_[std::size_t(k)]) - x.row(i)).transpose();
        const double w = std::abs(ring_weight_[std::size_t(k)]);
        covariance.noalias() += w * f * e.transpose();
        rest_length += w * e.squaredNorm();
        length += w * f.squaredNorm();
      }
      if (rest_length <= 0) continue;
      turn[std::size_t(i)] = (options_.similarity ? std::sqrt(length / rest_length) : 1.0) * nearest_rotation(covariance);
    }
  }, kParallelVertices);
  Rows b = Rows::Zero(n, 3);
  const DeformationEnergy e = options_.energy;
  const bool combined = e == DeformationEnergy::Combined, total = e == DeformationEnergy::Total;
  const bool membrane = e == DeformationEnergy::Membrane || combined || total;
  const bool bending = e != DeformationEnergy::Membrane;  // bending, combined, both totals
  const double ks = combined ? options_.k_membrane * membrane_scale_ : 1.0, kb = combined ? options_.k_bending : 1.0;
  const double stretch = stretch_weight(options_, membrane_scale_);
  // ARAP: -C d = sum_j w_ij ((T_i + T_j)/2 - I)(x_i - x_j), and x_i - x_j = -e_ij; the total energy's
  // G-weighted membrane term has the weights w_ij (G_i + G_j) (twice the mean G), its stretch term w_ij
  // times its weight.
  if (membrane)
    parallel_ranges(std::size_t(n), [&](std::size_t first, std::size_t end) {
      for (auto i = Eigen::Index(first); i < Eigen::Index(end); ++i)
        for (int k = ring_start_[std::size_t(i)]; k < ring_start_[std::size_t(i) + 1]; ++k) {
          const int j = ring_vertex_[std::size_t(k)];
          const double w = total ? std::max(ring_weight_[std::size_t(k)], 0.0) * (anisotropy_[i] + anisotropy_[j]) +
                                       ring_weight_[std::size_t(k)] * stretch
                                 : ring_weight_[std::size_t(k)] * ks;
          const Eigen::Vector3d& rest_edge = ring_edge_[std::size_t(k)];
          const Eigen::Vector3d turned = 0.5 * (turn[std::size_t(i)] * rest_edge + turn[std::size_t(j)] * rest_edge) - rest_edge;
          b.row(i) -= w * turned.transpose();
        }
    }, kParallelVertices);
  if (bending) {  // Laplacian editing: C M^-1 C d = C (T delta - delta)
    Eigen::MatrixXd turned(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
      turned.row(i) = (turn[std::size_t(i)] * delta_.row(i).transpose() - delta_.row(i).transpose()).transpose();
    b += kb * (laplacian_.stiffness * turned);
  }
  return b;
}

// Anderson acceleration (Walker and Ni 2011; for local/global alternations Peng et al. 2018) of the
// fixed point d = step(d): the next iterate mixes the last few steps' results so that their
// residuals cancel in least squares. Where a mixture does worse than the iterate before it (a larger
// residual), the plain step from that iterate is taken and the history starts again. Plain, the
// alternation took 225-1000 steps to converge on CGAL's elephant and camel.
void Deformer::alternate(const Eigen::MatrixXd& dc, Eigen::MatrixXd& d, int alternations, double tolerance,
                         DeformationReport& report, AlternationHistory& h) const {
  constexpr std::size_t kMemory = 6;
  using Vector = Eigen::Map<const Eigen::VectorXd>;
  if (h.targets.rows() != dc.rows() || h.targets != dc) h = AlternationHistory{dc};  // other targets: other fixed point
  // Called again on the step it returned: go on from the mixture computed after it.
  if (h.next.size() == d.size() && h.last_g.size() == d.size() && Vector(d.data(), d.size()) == h.last_g) d = h.next;
  h.next.resize(0, 0);
  Eigen::MatrixXd plain;  // step(d) of the last iterate
  for (int it = 0; it < alternations; ++it) {
    Eigen::MatrixXd g = solve(dc, detail_rhs(d), d, report);
    ++report.iterations;
    const Eigen::MatrixXd f = g - d;
    report.last_change = f.rowwise().norm().maxCoeff() / size_;
    const double norm = f.norm();
    if (report.last_change < tolerance) {
      plain = std::move(g);
      break;
    }
    if (!h.residual_steps.empty() && norm > h.last_norm && plain.size()) {  // the mixture did worse: the plain step instead
      d = plain;
      h = AlternationHistory{dc};
      continue;
    }
    const Vector fv(f.data(), f.size()), gv(g.data(), g.size());
    if (h.last_f.size() == fv.size()) {
      h.residual_steps.push_back(fv - h.last_f), h.result_steps.push_back(gv - h.last_g);
      if (h.residual_steps.size() > kMemory) h.residual_steps.erase(h.residual_steps.begin()), h.result_steps.erase(h.result_steps.begin());
    }
    h.last_f = fv, h.last_g = gv, h.last_norm = norm;
    plain = g;
    if (h.residual_steps.empty()) {
      d = std::move(g);
      continue;
    }
    const Eigen::Index m = Eigen::Index(h.residual_steps.size());
    Eigen::MatrixXd normal(m, m);
    Eigen::VectorXd rhs(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      rhs[a] = h.residual_steps[std::size_t(a)].dot(fv);
      for (Eigen::Index b = 0; b <= a; ++b) normal(a, b) = normal(b, a) = h.residual_steps[std::size_t(a)].dot(h.residual_steps[std::size_t(b)]);
    }
    normal.diagonal().array() += 1e-12 * normal.trace() + 1e-300;  // steps nearly alike: a tiny ridge
    const Eigen::VectorXd gamma = normal.ldlt().solve(rhs);
    Eigen::VectorXd mixed = gv;
    for (Eigen::Index a = 0; a < m; ++a) mixed -= gamma[a] * h.result_steps[std::size_t(a)];
    d = Eigen::Map<const Eigen::MatrixXd>(mixed.data(), g.rows(), g.cols());
  }
  if (plain.size()) {
    if (plain.size() == d.size() && Vector(plain.data(), plain.size()) == h.last_g) h.next = std::move(d);
    d = std::move(plain);
  }
}

glm::dvec3 Deformer::rest_barycentre(const std::vector<int>& region) const {
  glm::dvec3 sum(0.0);
  for (int v : region) sum += glm::dvec3(rest_[std::size_t(v)][0], rest_[std::size_t(v)][1], rest_[std::size_t(v)][2]);
  return region.empty() ? sum : sum / double(region.size());
}

std::vector<Vec3> Deformer::positions(const Eigen::MatrixXd& d) const {
  std::vector<Vec3> out = rest_;
  for (Eigen::Index v = 0; v < d.rows(); ++v) out[std::size_t(v)] += Vec3(d(v, 0), d(v, 1), d(v, 2));
  return out;
}

std::vector<Vec3> Deformer::deform(const glm::dmat4& transform, DeformationReport* report,
                                   const glm::dmat4& fixed_transform) const {
  return deform_along(matrix_path(transform, handle_), matrix_path(fixed_transform, fixed_), report);
}

MotionPath Deformer::matrix_path(const glm::dmat4& transform, const std::vector<int>& region) const {
  const glm::dvec3 centre = rest_barycentre(region);
  return [transform, centre](double f) { return f >= 1 ? transform : partial_motion(transform, f, centre); };
}

Eigen::VectorXd Deformer::harmonic_weights() const {
  // -C_ff w_f = C_fc w_c with w = 0 on F, 1 on H: the membrane's solution for a unit lift of H.
  const Eigen::Index n = Eigen::Index(rest_.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (int v : handle_) w[v] = 1;
  if (free_.empty()) return w;
  Eigen::SparseMatrix<double> ff, fc;
  split_free(-laplacian_.stiffness, ff, fc);
  Eigen::VectorXd constrained(Eigen::Index(constrained_.size()));
  for (std::size_t k = 0; k < constrained_.size(); ++k) constrained[Eigen::Index(k)] = w[constrained_[k]];
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(ff);
  const Eigen::VectorXd wf = ldlt.solve(-(fc * constrained));
  for (std::size_t k = 0; k < free_.size(); ++k) w[free_[k]] = std::clamp(wf[Eigen::Index(k)], 0.0, 1.0);
  return w;
}

std::vector<Vec3> Deformer::deform_along(const MotionPath& handle, const MotionPath& fixed, DeformationReport* report) const {
  const int steps = options_.detail ? std::max(1, options_.steps) : 1;
  if (steps == 1) {  // a fresh drag's update: the linear solution, then the alternation to convergence
    DeformationDrag drag;
    return update(handle(1.0), drag, options_.max_iterations, report, fixed(1.0));
  }
  // In steps: each a small motion of the last step's result, set up anew on it (so each step's
  // rotations are small ones from its own rest; against the original rest shape the alternation lets
  // a long twist pile up next to H and, past half a turn there, take the short way back: measured on
  // the survey bar, 300 degrees in 5 steps unwound to -60). Each step starts from its free region
  // carried along by the step's motion of H (and of F) in its harmonic share, and alternates from there.
  return in_steps(steps, [&](const Deformer& d, double before, double f, DeformationReport& step_report) {
    const glm::dmat4 dh = handle(f) * glm::inverse(handle(before)), df = fixed(f) * glm::inverse(fixed(before));
    const Eigen::VectorXd weight = d.harmonic_weights();
    const glm::dvec3 ch = d.rest_barycentre(handle_), cf = d.rest_barycentre(fixed_);
    DeformationDrag drag;
    drag.displacement.resize(Eigen::Index(rest_.size()), 3);
    for (int v = 0; v < int(rest_.size()); ++v) {  // weight 1 on H (its motion), 0 on F (F's)
      const glm::dvec4 p(d.rest_matrix_(v, 0), d.rest_matrix_(v, 1), d.rest_matrix_(v, 2), 1.0);
      const glm::dvec3 q(partial_motion(df, 1 - weight[v], cf) * (partial_motion(dh, weight[v], ch) * p));
      for (int c = 0; c < 3; ++c) drag.displacement(v, c) = q[c] - p[c];
    }
    return d.update(dh, drag, options_.max_iterations, &step_report, df);
  }, report);
}

std::vector<Vec3> Deformer::in_steps(int steps, const StepFunction& step, DeformationReport* report) const {
  DeformationOptions one = options_;
  one.steps = 1;
  Mesh current = mesh_;
  std::vector<Vec3> out = rest_;
  DeformationReport whole;
  for (int k = 1; k <= steps; ++k) {
    std::unique_ptr<Deformer> moved;
    if (k > 1) moved = std::make_unique<Deformer>(current, fixed_, handle_, one);
    DeformationReport step_report;
    out = step(k == 1 ? *this : *moved, double(k - 1) / steps, double(k) / steps, step_report);
    add_step(whole, step_report);
    for (auto v : current.vertices()) current.set_point(v, out[std::size_t(v.idx())]);
  }
  if (report) *report = whole;
  return out;
}

std::vector<Vec3> Deformer::update(const glm::dmat4& transform, DeformationDrag& drag, int alternations,
                                   DeformationReport* report, const glm::dmat4& fixed_transform) const {
  return update_to(targets(transform, fixed_transform), drag, alternations, report);
}

std::vector<Vec3> Deformer::update(const std::vector<glm::dmat4>& transforms, const std::vector<int>& group,
                                   DeformationDrag& drag, int alternations, DeformationReport* report,
                                   const glm::dmat4& fixed_transform) const {
  if (!group.empty() && group.size() != handle_.size())
    throw DeformationError("the handles' groups name " + std::to_string(group.size()) + " vertices for a handle of " +
                           std::to_string(handle_.size()));
  for (int g : group)
    if (g < 0 || std::size_t(g) >= transforms.size()) throw DeformationError("a handle vertex's group has no motion");
  if (transforms.empty()) throw DeformationError("no handle motion");
  return update_to(targets(transforms, group, fixed_transform), drag, alternations, report);
}

std::vector<Vec3> Deformer::deform_handles(const HandleMotions& handles, const MotionPath& fixed, DeformationReport* report) const {
  if (handles.group.size() != handle_.size())
    throw DeformationError("the handles' groups name " + std::to_string(handles.group.size()) + " vertices for a handle of " +
                           std::to_string(handle_.size()));
  for (int g : handles.group)
    if (g < 0 || std::size_t(g) >= handles.paths.size()) throw DeformationError("a handle vertex's group has no motion");
  // Each step a motion of the last step's result, set up anew on it (as deform_along), started from
  // its linear solution: the harmonic share of one motion does not say how several mix.
  const int steps = options_.detail ? std::max(1, options_.steps) : 1;
  return in_steps(steps, [&](const Deformer& d, double before, double f, DeformationReport& step_report) {
    std::vector<glm::dmat4> moves;
    for (const MotionPath& path : handles.paths) moves.push_back(path(f) * glm::inverse(path(before)));
    DeformationDrag drag;
    return d.update_to(d.targets(moves, handles.group, fixed(f) * glm::inverse(fixed(before))), drag, options_.max_iterations, &step_report);
  }, report);
}

std::vector<Vec3> Deformer::update_to(const Eigen::MatrixXd& dc, DeformationDrag& drag, int alternations,
                                      DeformationReport* report) const {
  DeformationReport r;
  if (drag.displacement.size() == 0 || !options_.detail) {
    drag.displacement = solve(dc, Eigen::MatrixXd::Zero(Eigen::Index(rest_.size()), 3), drag.displacement, r);
    ++r.iterations;
  }
  if (options_.detail) alternate(dc, drag.displacement, alternations, options_.tolerance, r, drag.history);
  if (report) *report = r;
  return positions(drag.displacement);
}

}  // namespace airclay
