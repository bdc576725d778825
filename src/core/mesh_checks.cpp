#include "core/mesh_checks.hpp"

#include <algorithm>
#include <vector>

namespace airclay {

void Bounds::extend(const Vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  for (int k = 0; k < 3; ++k) {
    min[k] = std::min(min[k], p[k]);
    max[k] = std::max(max[k], p[k]);
  }
}

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds b;
  for (auto v : mesh.vertices()) b.extend(mesh.point(v));
  return b;
}

namespace {

std::size_t count_boundary_loops(const Mesh& mesh) {
  std::vector<char> visited(mesh.n_halfedges(), 0);
  std::size_t loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || visited[h.idx()]) continue;
    ++loops;
    auto cur = h;
    do {
      visited[cur.idx()] = 1;
      cur = mesh.next_halfedge_handle(cur);
    } while (cur != h && !visited[cur.idx()]);
  }
  return loops;
}

// A vertex is manifold when at most one boundary halfedge leaves it (one fan, not a bow tie).
bool all_vertices_manifold(const Mesh& mesh) {
  for (auto v : mesh.vertices()) {
    int boundary_out = 0;
    for (auto h : mesh.voh_range(v))
      if (mesh.is_boundary(h)) ++boundary_out;
    if (boundary_out > 1) return false;
  }
  return true;
}

std::size_t count_face_components(const Mesh& mesh) {
  std::vector<int> component(mesh.n_faces(), -1);
  std::size_t count = 0;
  std::vector<Mesh::FaceHandle> stack;
  for (auto f : mesh.faces()) {
    if (component[f.idx()] >= 0) continue;
    stack.push_back(f);
    component[f.idx()] = int(count);
    while (!stack.empty()) {
      auto cur = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(cur))
        if (component[g.idx()] < 0) {
          component[g.idx()] = int(count);
          stack.push_back(g);
        }
    }
    ++count;
  }
  return count;
}

}  // namespace

double signed_volume(const Mesh& mesh) {
  // About the box's centre, not the origin: the same for closed meshes, and no cancellation for
  // models far from the origin (survey coordinates). Each face fanned from its first vertex.
  const Bounds box = mesh_bounds(mesh);
  const Vec3 centre = box.empty ? Vec3(0, 0, 0) : box.center();
  double volume = 0;
  for (auto f : mesh.faces()) {
    auto fv = mesh.cfv_iter(f);
    const Vec3 p0 = mesh.point(*fv) - centre;
    ++fv;
    Vec3 prev = mesh.point(*fv) - centre;
    for (++fv; fv.is_valid(); ++fv) {
      const Vec3 cur = mesh.point(*fv) - centre;
      volume += OpenMesh::dot(p0, OpenMesh::cross(prev, cur)) / 6.0;
      prev = cur;
    }
  }
  return volume;
}

MeshStats mesh_stats(const Mesh& mesh) {
  MeshStats s;
  s.vertices = mesh.n_vertices();
  s.edges = mesh.n_edges();
  s.faces = mesh.n_faces();
  for (auto f : mesh.faces()) {
    std::size_t degree = mesh.valence(f);
    ++s.face_degrees[degree];
    // Fan from the first vertex: exact for planar convex polygons, a consistent measure otherwise.
    auto fv = mesh.cfv_iter(f);
    const Vec3 p0 = mesh.point(*fv);
    ++fv;
    Vec3 prev = mesh.point(*fv);
    for (++fv; fv.is_valid(); ++fv) {
      const Vec3 cur = mesh.point(*fv);
      s.area += 0.5 * OpenMesh::cross(prev - p0, cur - p0).norm();
      prev = cur;
    }
  }
  s.volume = signed_volume(mesh);
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) ++s.isolated_vertices;
  s.boundary_loops = count_boundary_loops(mesh);
  s.components = count_face_components(mesh);
  s.manifold = all_vertices_manifold(mesh);  // OpenMesh's halfedge structure makes every edge manifold
  s.closed = s.manifold && s.boundary_loops == 0 && s.faces > 0;
  const long used_vertices = long(s.vertices - s.isolated_vertices);
  s.euler_characteristic = used_vertices - long(s.edges) + long(s.faces);
  s.genus = (2 * long(s.components) - s.euler_characteristic - long(s.boundary_loops)) / 2;
  s.bbox = mesh_bounds(mesh);
  return s;
}

}  // namespace airclay
