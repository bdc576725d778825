#include "render/mesh_geometry.hpp"

#include "core/polygon.hpp"

#include <cmath>

namespace airclay {
namespace {

void push(std::vector<float>& out, const Vec3& v) {
  out.push_back(float(v[0]));
  out.push_back(float(v[1]));
  out.push_back(float(v[2]));
}

}  // namespace

MeshGeometry build_mesh_geometry(const Mesh& mesh) {
  MeshGeometry g;
  g.triangles.reserve(mesh.n_faces() * 2 * 3 * 6);
  std::vector<Vec3> corners;
  std::vector<uint32_t> ids;
  for (auto f : mesh.faces()) {
    corners.clear();
    ids.clear();
    for (auto v : mesh.fv_range(f)) {
      corners.push_back(mesh.point(v));
      ids.push_back(uint32_t(v.idx()));
    }
    Vec3 n = newell_normal(corners);
    const double len = n.norm();
    n = len > 0 ? n / len : Vec3(0, 0, 1);
    auto emit = [&](uint32_t i) {
      push(g.triangles, corners[i]);
      push(g.triangles, n);
      g.triangle_vertex_ids.push_back(ids[i]);
    };
    if (is_convex(corners, n)) {
      for (uint32_t i = 1; i + 1 < corners.size(); ++i) {
        emit(0);
        emit(i);
        emit(i + 1);
      }
    } else {
      for (uint32_t i : triangulate_polygon(corners)) emit(i);
    }
  }
  g.edges.reserve(mesh.n_edges() * 6);
  for (auto e : mesh.edges()) {
    auto h = mesh.halfedge_handle(e, 0);
    push(g.edges, mesh.point(mesh.from_vertex_handle(h)));
    push(g.edges, mesh.point(mesh.to_vertex_handle(h)));
  }
  g.points.reserve(mesh.n_vertices() * 3);
  for (auto v : mesh.vertices()) push(g.points, mesh.point(v));
  return g;
}

}  // namespace airclay
