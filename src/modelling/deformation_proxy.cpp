#include "modelling/deformation_proxy.hpp"

#include <algorithm>

namespace airclay {
namespace {

std::vector<int> coarse_region(const std::vector<int>& fine, const std::vector<int>& fine_vertex, std::size_t n) {
  std::vector<char> in(n, 0);
  for (int v : fine) in[std::size_t(v)] = 1;
  std::vector<int> out;
  for (std::size_t c = 0; c < fine_vertex.size(); ++c)
    if (in[std::size_t(fine_vertex[c])]) out.push_back(int(c));
  return out;
}

Vec3 moved(const glm::dmat4& t, const Vec3& p) {
  const glm::dvec4 q = t * glm::dvec4(p[0], p[1], p[2], 1.0);
  return Vec3(q.x, q.y, q.z);
}

}  // namespace

ProxyDeformer::ProxyDeformer(const Mesh& mesh, std::vector<int> fixed, std::vector<int> handle,
                             const DeformationOptions& options, std::size_t coarse_vertices)
    : fixed_(std::move(fixed)), handle_(std::move(handle)) {
  std::sort(fixed_.begin(), fixed_.end());
  std::sort(handle_.begin(), handle_.end());  // as the Deformer's: the groups follow this order
  const std::size_t n = mesh.n_vertices();
  for (auto v : mesh.vertices()) rest_.push_back(mesh.point(v));
  for (int v : fixed_)
    if (v < 0 || std::size_t(v) >= n) throw DeformationError("a fixed vertex is not in the mesh");
  for (int v : handle_)
    if (v < 0 || std::size_t(v) >= n) throw DeformationError("a handle vertex is not in the mesh");
  std::vector<int> labels(n, 1);  // free
  for (int v : fixed_) labels[std::size_t(v)] = 0;
  for (int v : handle_) labels[std::size_t(v)] = 2;
  decimation_ = decimate(mesh, labels, coarse_vertices ? coarse_vertices : proxy_vertices(n));
  DeformationOptions coarse = options;
  coarse.tolerance *= kProxyTolerance;
  const std::vector<int> coarse_handle = coarse_region(handle_, decimation_.fine_vertex, n);
  coarse_ = std::make_unique<Deformer>(decimation_.coarse, coarse_region(fixed_, decimation_.fine_vertex, n), coarse_handle, coarse);
  // Where each coarse handle vertex is among the fine handle's (for its group).
  for (int c : coarse_handle) {
    const auto at = std::lower_bound(handle_.begin(), handle_.end(), decimation_.fine_vertex[std::size_t(c)]);
    coarse_handle_fine_.push_back(int(at - handle_.begin()));
  }
  transfer_ = std::make_unique<DetailTransfer>(rest_, decimation_.coarse, decimation_.representative);
}

std::vector<Vec3> ProxyDeformer::update(const glm::dmat4& transform, DeformationDrag& drag, int alternations,
                                        DeformationReport* report, const glm::dmat4& fixed_transform) const {
  return update(std::vector<glm::dmat4>{transform}, {}, drag, alternations, report, fixed_transform);
}

std::vector<Vec3> ProxyDeformer::update(const std::vector<glm::dmat4>& transforms, const std::vector<int>& group,
                                        DeformationDrag& drag, int alternations, DeformationReport* report,
                                        const glm::dmat4& fixed_transform) const {
  if (!group.empty() && group.size() != handle_.size()) throw DeformationError("the handles' groups do not match the handle");
  std::vector<int> coarse_group;
  if (!group.empty())
    for (int k : coarse_handle_fine_) coarse_group.push_back(group[std::size_t(k)]);
  std::vector<Vec3> out =
      transfer_->apply(coarse_->update(transforms, coarse_group, drag, alternations, report, fixed_transform));
  for (int v : fixed_) out[std::size_t(v)] = moved(fixed_transform, rest_[std::size_t(v)]);
  for (std::size_t k = 0; k < handle_.size(); ++k)
    out[std::size_t(handle_[k])] = moved(transforms[group.empty() ? 0 : std::size_t(group[k])], rest_[std::size_t(handle_[k])]);
  return out;
}

DeformationDrag drag_from(const std::vector<Vec3>& rest, const std::vector<Vec3>& moved) {
  DeformationDrag drag;
  drag.displacement.resize(Eigen::Index(rest.size()), 3);
  for (std::size_t v = 0; v < rest.size(); ++v)
    for (int c = 0; c < 3; ++c) drag.displacement(Eigen::Index(v), c) = moved[v][c] - rest[v][c];
  return drag;
}

}  // namespace airclay
