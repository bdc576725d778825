#include "modelling/deformation.hpp"

#include <algorithm>

namespace airclay {

const char* to_string(DeformationEnergy e) {
  switch (e) {
    case DeformationEnergy::Membrane: return "membrane";
    case DeformationEnergy::Bending: return "bending";
    case DeformationEnergy::Combined: return "combined";
  }
  return "?";
}

namespace {

// The energy's matrix A (d^T A d), symmetric positive semi-definite: membrane -C, bending C M^-1 C.
Eigen::SparseMatrix<double> energy_matrix(const Mesh& mesh, const DeformationOptions& o) {
  const Laplacian l = cotangent_laplacian(mesh);
  const Eigen::SparseMatrix<double> membrane = -l.stiffness;
  if (o.energy == DeformationEnergy::Membrane) return membrane;
  Eigen::VectorXd inverse_area = l.area;
  for (Eigen::Index i = 0; i < inverse_area.size(); ++i) inverse_area[i] = l.area[i] > 0 ? 1.0 / l.area[i] : 0.0;
  const Eigen::SparseMatrix<double> bending = l.stiffness * inverse_area.asDiagonal() * l.stiffness;
  if (o.energy == DeformationEnergy::Bending) return bending;
  return o.k_membrane * membrane + o.k_bending * bending;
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
    : fixed_(std::move(fixed)), handle_(std::move(handle)), options_(options) {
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
  constrained_ = fixed_;
  constrained_.insert(constrained_.end(), handle_.begin(), handle_.end());
  std::vector<int> constrained_slot(n, -1);
  for (std::size_t k = 0; k < constrained_.size(); ++k) constrained_slot[constrained_[k]] = int(k);
  slot_.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (constrained_slot[v] < 0) slot_[v] = int(free_.size()), free_.push_back(v);
  const Eigen::SparseMatrix<double> a = energy_matrix(mesh, options_);
  if (options_.soft_weight > 0) {  // (A + λ S) d = λ S t over all vertices
    system_ = a;
    for (int v : constrained_) system_.coeffRef(v, v) += options_.soft_weight;
  } else {  // A_ff d_f = -A_fc d_c
    std::vector<Eigen::Triplet<double>> ff, fc;
    for (int k = 0; k < a.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
        const int r = int(it.row()), c = int(it.col());
        if (slot_[r] < 0) continue;
        if (slot_[c] >= 0) ff.emplace_back(slot_[r], slot_[c], it.value());
        else fc.emplace_back(slot_[r], constrained_slot[c], it.value());
      }
    system_.resize(Eigen::Index(free_.size()), Eigen::Index(free_.size()));
    system_.setFromTriplets(ff.begin(), ff.end());
    coupling_.resize(Eigen::Index(free_.size()), Eigen::Index(constrained_.size()));
    coupling_.setFromTriplets(fc.begin(), fc.end());
  }
  if (system_.rows() > 0) {
    solver_.compute(system_);
    if (solver_.info() != Eigen::Success)
      throw DeformationError("the deformation system cannot be factorised: is every part of the mesh joined to a "
                             "fixed or handle vertex?");
  }
}

Eigen::MatrixXd Deformer::targets(const glm::dmat4& transform) const {
  Eigen::MatrixXd d(Eigen::Index(constrained_.size()), 3);  // displacements of the constrained vertices
  for (std::size_t k = 0; k < constrained_.size(); ++k) {
    const Vec3& p = rest_[constrained_[k]];
    glm::dvec3 moved(p[0], p[1], p[2]);
    if (k >= fixed_.size()) moved = glm::dvec3(transform * glm::dvec4(moved, 1.0));
    for (int c = 0; c < 3; ++c) d(Eigen::Index(k), c) = moved[c] - p[c];
  }
  return d;
}

std::vector<Vec3> Deformer::deform(const glm::dmat4& transform) const {
  const Eigen::MatrixXd dc = targets(transform);
  std::vector<Vec3> out = rest_;
  if (options_.soft_weight > 0) {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(rest_.size()), 3);
    for (std::size_t k = 0; k < constrained_.size(); ++k) rhs.row(constrained_[k]) = options_.soft_weight * dc.row(Eigen::Index(k));
    const Eigen::MatrixXd d = solver_.solve(rhs);
    for (std::size_t v = 0; v < out.size(); ++v) out[v] += Vec3(d(Eigen::Index(v), 0), d(Eigen::Index(v), 1), d(Eigen::Index(v), 2));
    return out;
  }
  for (std::size_t k = 0; k < constrained_.size(); ++k)
    out[constrained_[k]] += Vec3(dc(Eigen::Index(k), 0), dc(Eigen::Index(k), 1), dc(Eigen::Index(k), 2));
  if (free_.empty()) return out;
  const Eigen::MatrixXd rhs = -(coupling_ * dc);
  const Eigen::MatrixXd d = solver_.solve(rhs);
  for (std::size_t k = 0; k < free_.size(); ++k)
    out[free_[k]] += Vec3(d(Eigen::Index(k), 0), d(Eigen::Index(k), 1), d(Eigen::Index(k), 2));
  return out;
}

}  // namespace airclay
