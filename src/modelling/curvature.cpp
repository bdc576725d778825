#include "modelling/curvature.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

double angle(const Vec3& a, const Vec3& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

// Corner angles and each face's area shared equally by its corners, summed per vertex.
void accumulate(const Mesh& mesh, std::vector<double>& angles, std::vector<double>& areas) {
  angles.assign(mesh.n_vertices(), 0.0);
  areas.assign(mesh.n_vertices(), 0.0);
  std::vector<Mesh::VertexHandle> c;
  for (auto f : mesh.faces()) {
    c.clear();
    for (auto v : mesh.fv_range(f)) c.push_back(v);
    // Angles of the fan's triangles: for a non-planar polygon its corner angles do not add up to
    // (n - 2) pi, the triangles' do, and Gauss-Bonnet holds exactly.
    const std::size_t n = c.size();
    double area = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Mesh::VertexHandle t[3] = {c[0], c[i], c[i + 1]};
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = mesh.point(t[k]);
        angles[t[k].idx()] += angle(mesh.point(t[(k + 1) % 3]) - p, mesh.point(t[(k + 2) % 3]) - p);
      }
      area += 0.5 * OpenMesh::cross(mesh.point(c[i]) - mesh.point(c[0]), mesh.point(c[i + 1]) - mesh.point(c[0])).norm();
    }
    for (auto v : c) areas[v.idx()] += area / double(n);
  }
}

}  // namespace

std::vector<double> angle_defects(const Mesh& mesh) {
  std::vector<double> angles, areas;
  accumulate(mesh, angles, areas);
  std::vector<double> out(mesh.n_vertices(), 0.0);
  for (auto v : mesh.vertices())
    if (!mesh.is_boundary(v) && !mesh.is_isolated(v)) out[v.idx()] = 2 * M_PI - angles[v.idx()];
  return out;
}

std::vector<double> gaussian_curvature(const Mesh& mesh) {
  std::vector<double> angles, areas;
  accumulate(mesh, angles, areas);
  std::vector<double> out(mesh.n_vertices(), 0.0);
  for (auto v : mesh.vertices())
    if (!mesh.is_boundary(v) && !mesh.is_isolated(v) && areas[v.idx()] > 0)
      out[v.idx()] = (2 * M_PI - angles[v.idx()]) / areas[v.idx()];
  return out;
}

}  // namespace airclay
