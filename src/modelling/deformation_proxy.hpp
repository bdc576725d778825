// A live drag on a large mesh through a coarse proxy (the budget: 16 ms a frame to 30k
// vertices, 50 ms at 100k, where the full alternation costs 90 ms at 40k): the mesh decimated to a few
// thousand vertices with its fixed part and handle kept apart, that proxy deformed by the same energy
// and options (their weights are resolution-free, so it takes the same shape), and its motion carried
// to every vertex of the mesh (DetailTransfer). F and H land exactly on their targets. The result is
// within about a percent of the size of the full solve; the deformation tool converges the full mesh
// from it in the background once the hand holds still, and commits the full solve.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "modelling/decimation.hpp"
#include "modelling/deformation.hpp"
#include "modelling/detail_transfer.hpp"

namespace airclay {

// Meshes above this many vertices are dragged through a proxy of proxy_vertices(n): a thirteenth of
// the mesh, 4 000 to 8 000 vertices, so that a frame stays within the budget (which grows with the
// mesh: 16 ms at 30k, 50 ms at 100k) and the proxy's shape gets closer to the full solve's as the mesh
// grows (CGAL's armadillo subdivided to 104k: 1.1 % of the size at the worst vertex with 4 000, within
// 1 % 0.05 s after the stop with 8 000).
inline constexpr std::size_t kProxyAbove = 12000;
inline constexpr std::size_t kProxyVertices = 4000, kProxyVerticesMost = 8000;
inline std::size_t proxy_vertices(std::size_t n) { return std::clamp<std::size_t>(n / 13, kProxyVertices, kProxyVerticesMost); }
// The proxy converges to this share of the options' tolerance: it is cheap, and the full solve starts
// from its shape.
inline constexpr double kProxyTolerance = 0.1;

class ProxyDeformer {
 public:
  // As Deformer's constructor (throws DeformationError alike), the proxy about `coarse_vertices`
  // (0: proxy_vertices of the mesh's).
  ProxyDeformer(const Mesh& mesh, std::vector<int> fixed, std::vector<int> handle, const DeformationOptions& options,
                std::size_t coarse_vertices = 0);

  // One live update, as Deformer::update, on the proxy; the whole mesh's positions. With several
  // handles: the handle's k-th vertex moved by transforms[group[k]] (group empty: all by the first).
  std::vector<Vec3> update(const glm::dmat4& transform, DeformationDrag& drag, int alternations,
                           DeformationReport* report = nullptr, const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;
  std::vector<Vec3> update(const std::vector<glm::dmat4>& transforms, const std::vector<int>& group, DeformationDrag& drag,
                           int alternations, DeformationReport* report = nullptr,
                           const glm::dmat4& fixed_transform = glm::dmat4(1.0)) const;

  const std::vector<Vec3>& rest() const { return rest_; }
  const DeformationOptions& options() const { return coarse_->options(); }
  std::size_t coarse_vertex_count() const { return decimation_.fine_vertex.size(); }
  const Mesh& coarse_mesh() const { return decimation_.coarse; }

 private:
  std::vector<Vec3> rest_;
  std::vector<int> fixed_, handle_;
  std::vector<int> coarse_handle_fine_;  // the coarse handle's vertices as the fine handle's indices
  Decimation decimation_;
  std::unique_ptr<Deformer> coarse_;
  std::unique_ptr<DetailTransfer> transfer_;
};

// A drag of `rest`'s deformer that starts from `moved` (a proxy's result): the full solve's
// alternations go on from there.
DeformationDrag drag_from(const std::vector<Vec3>& rest, const std::vector<Vec3>& moved);

}  // namespace airclay
