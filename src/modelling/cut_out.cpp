#include "modelling/cut_out.hpp"

#include <unordered_map>

#include "core/mesh_build.hpp"

namespace airclay {
namespace {

// Per vertex of the source, the new vertex of each fan of kept faces around it. Faces around a vertex
// are walked in rotational order; a run of consecutive kept faces is one fan.
class FanVertices {
 public:
  FanVertices(const Mesh& mesh, const std::vector<char>& keep, Mesh& out) : mesh_(mesh), keep_(keep), out_(out) {}

  Mesh::VertexHandle vertex(Mesh::VertexHandle v, Mesh::FaceHandle f) {
    auto it = fans_.find(v.idx());
    if (it == fans_.end()) it = fans_.emplace(v.idx(), build(v)).first;
    for (const auto& [face, vertex] : it->second)
      if (face == f.idx()) return vertex;
    return Mesh::VertexHandle();  // not reached: f is a kept face around v
  }

 private:
  using FaceToVertex = std::vector<std::pair<int, Mesh::VertexHandle>>;

  FaceToVertex build(Mesh::VertexHandle v) {
    // The faces around v in order; an invalid entry where a boundary breaks the ring.
    std::vector<int> ring;
    for (auto h : mesh_.voh_ccw_range(v)) {
      const auto f = mesh_.face_handle(h);
      ring.push_back(f.is_valid() && keep_[f.idx()] ? f.idx() : -1);
    }
    // Start after a gap so a fan is never cut in two by the start of the ring.
    std::size_t start = 0;
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (ring[k] < 0) {
        start = k;
        break;
      }
    FaceToVertex out;
    Mesh::VertexHandle current;
    const auto& p = mesh_.point(v);
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const int f = ring[(start + k) % ring.size()];
      if (f < 0) {
        current = Mesh::VertexHandle();
        continue;
      }
      if (!current.is_valid()) current = out_.add_vertex(p);
      out.emplace_back(f, current);
    }
    return out;
  }

  const Mesh& mesh_;
  const std::vector<char>& keep_;
  Mesh& out_;
  std::unordered_map<int, FaceToVertex> fans_;
};

}  // namespace

Mesh extract_faces(const Mesh& mesh, const std::vector<char>& keep) {
  Mesh out;
  FanVertices fans(mesh, keep, out);
  PolygonFaces faces;
  std::vector<int> corners;
  for (auto f : mesh.faces()) {
    if (!keep[f.idx()]) continue;
    corners.clear();
    for (auto v : mesh.fv_range(f)) corners.push_back(fans.vertex(v, f).idx());
    faces.add(corners);
  }
  // The kept faces are a manifold: the fans' vertices are split where a cut leaves fans meeting.
  add_polygon_faces(out, faces);
  return out;
}

CutOut cut_out(const Mesh& mesh, const VertexSelection& selection) {
  std::vector<char> selected(mesh.n_vertices(), 0);
  for (int i : selection)
    if (i >= 0 && i < int(selected.size())) selected[i] = 1;
  std::vector<char> inside(mesh.n_faces(), 0), outside(mesh.n_faces(), 0);
  CutOut result;
  for (auto f : mesh.faces()) {
    bool all = true;
    for (auto v : mesh.fv_range(f)) all = all && selected[v.idx()];
    inside[f.idx()] = all;
    outside[f.idx()] = !all;
    result.removed_faces += all;
  }
  result.kept = extract_faces(mesh, outside);
  result.removed = extract_faces(mesh, inside);
  return result;
}

}  // namespace airclay
