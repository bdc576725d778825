#include "modelling/decimation.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>

namespace airclay {
namespace {

// The decimater works on triangle meshes: the mesh type's attributes on OpenMesh's triangle kernel.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// A binary module: a collapse only between vertices of one label; records where each vertex went.
template <class MeshT>
class ModLabelsT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModLabelsT, MeshT, Labels);
  explicit ModLabelsT(MeshT& mesh) : Base(mesh, true) {}

  void set(const std::vector<int>* labels, const std::vector<char>* border, std::vector<int>* into) {
    labels_ = labels, border_ = border, into_ = into;
  }
  float collapse_priority(const CollapseInfo& ci) override {
    if (labels_->empty()) return float(Base::LEGAL_COLLAPSE);
    const auto v0 = std::size_t(ci.v0.idx()), v1 = std::size_t(ci.v1.idx());
    return (*labels_)[v0] == (*labels_)[v1] && !(*border_)[v0] ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
  }
  void postprocess_collapse(const CollapseInfo& ci) override { (*into_)[std::size_t(ci.v0.idx())] = ci.v1.idx(); }

 private:
  const std::vector<int>* labels_ = nullptr;
  const std::vector<char>* border_ = nullptr;
  std::vector<int>* into_ = nullptr;
};

// Slivers give the cotangent weights of the proxy's energies large negative values (quadrics alone
// left 81 corners above 160 degrees on CGAL's armadillo at 4 000 vertices, and its alternation did
// not converge): no collapse may leave a triangle of a worse aspect ratio than this.
constexpr float kAspect = 5;

}  // namespace

Decimation decimate(const Mesh& mesh, const std::vector<int>& labels, std::size_t target_vertices) {
  TriMesh tri;
  for (auto v : mesh.vertices()) tri.add_vertex(mesh.point(v));
  for (auto f : mesh.faces()) {
    std::vector<TriMesh::VertexHandle> corners;
    for (auto v : mesh.fv_range(f)) corners.push_back(TriMesh::VertexHandle(v.idx()));
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) tri.add_face(corners[0], corners[k], corners[k + 1]);
  }
  tri.update_face_normals();

  const std::size_t n = mesh.n_vertices();
  std::vector<int> into(n, -1);
  // A vertex with a neighbour of another label stays: the regions keep their outline exactly (the
  // deformation's fixed part ending elsewhere gives another shape, 1.5 % of the size on CGAL's refined
  // elephant).
  std::vector<char> border(n, 0);
  if (!labels.empty())
    for (auto v : mesh.vertices())
      for (auto w : mesh.vv_range(v))
        if (labels[std::size_t(w.idx())] != labels[std::size_t(v.idx())]) border[std::size_t(v.idx())] = 1;
  OpenMesh::VPropHandleT<int> fine_index;
  tri.add_property(fine_index);
  for (auto v : tri.vertices()) tri.property(fine_index, v) = v.idx();
  {
    OpenMesh::Decimater::DecimaterT<TriMesh> decimater(tri);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
    OpenMesh::Decimater::ModAspectRatioT<TriMesh>::Handle aspect;
    typename ModLabelsT<TriMesh>::Handle labelled;
    decimater.add(quadric);
    decimater.add(flipping);
    decimater.add(labelled);
    decimater.add(aspect);
    decimater.module(quadric).unset_max_err();
    decimater.module(flipping).set_max_normal_deviation(60.0f);
    decimater.module(labelled).set(&labels, &border, &into);
    decimater.module(aspect).set_aspect_ratio(kAspect);
    decimater.initialize();
    if (target_vertices < n) decimater.decimate_to(target_vertices);
  }
  tri.garbage_collection();

  Decimation out;
  std::vector<int> coarse_of(n, -1);
  for (auto v : tri.vertices()) {
    const int fine = tri.property(fine_index, v);
    coarse_of[std::size_t(fine)] = int(out.fine_vertex.size());
    out.fine_vertex.push_back(fine);
    out.coarse.add_vertex(tri.point(v));
  }
  for (auto f : tri.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    for (auto v : tri.fv_range(f)) corners.emplace_back(coarse_of[std::size_t(tri.property(fine_index, v))]);
    out.coarse.add_face(corners);
  }
  out.coarse.update_normals();
  // Each removed vertex went into another, which may have gone on: follow to a kept one. An isolated
  // vertex has nothing to ride on and is its own (-1).
  out.representative.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    int at = int(v), hops = 0;
    while (coarse_of[std::size_t(at)] < 0 && into[std::size_t(at)] >= 0 && hops++ < int(n)) at = into[std::size_t(at)];
    out.representative[v] = coarse_of[std::size_t(at)];
  }
  return out;
}

}  // namespace airclay
