#include "core/mesh_checks.hpp"

#include <algorithm>
#include <vector>

#include "core/polygon.hpp"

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

namespace {

// Six times the signed volume of the tetrahedron from `apex` to triangle a b c.
double six_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& apex) {
  return OpenMesh::dot(a - apex, OpenMesh::cross(b - apex, c - apex));
}

// About the box's centre, not the origin: the same for closed meshes, and no cancellation for
// models far from the origin (survey coordinates).
Vec3 volume_centre(const Bounds& box) { return box.empty ? Vec3(0, 0, 0) : box.center(); }

}  // namespace

double signed_volume(const Mesh& mesh) {
  const Vec3 centre = volume_centre(mesh_bounds(mesh));
  double six = 0;
  for (auto f : mesh.faces())
    for_each_surface_triangle(mesh, f, [&](const Vec3& a, const Vec3& b, const Vec3& c) { six += six_volume(a, b, c, centre); });
  return six / 6.0;
}

MeshStats mesh_stats(const Mesh& mesh) {
  MeshStats s;
  s.vertices = mesh.n_vertices();
  s.edges = mesh.n_edges();
  s.faces = mesh.n_faces();
  s.bbox = mesh_bounds(mesh);
  const Vec3 centre = volume_centre(s.bbox);
  double six = 0;
  for (auto f : mesh.faces()) {
    ++s.face_degrees[mesh.valence(f)];
    for_each_surface_triangle(mesh, f, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      s.area += 0.5 * OpenMesh::cross(b - a, c - a).norm();
      six += six_volume(a, b, c, centre);
    });
  }
  s.volume = six / 6.0;
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) ++s.isolated_vertices;
  s.boundary_loops = count_boundary_loops(mesh);
  s.components = count_face_components(mesh);
  s.manifold = all_vertices_manifold(mesh);  // OpenMesh's halfedge structure makes every edge manifold
  s.closed = s.manifold && s.boundary_loops == 0 && s.faces > 0;
  const long used_vertices = long(s.vertices - s.isolated_vertices);
  s.euler_characteristic = used_vertices - long(s.edges) + long(s.faces);
  s.genus = (2 * long(s.components) - s.euler_characteristic - long(s.boundary_loops)) / 2;
  return s;
}

}  // namespace airclay
