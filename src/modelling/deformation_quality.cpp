#include "modelling/deformation_quality.hpp"

#include <algorithm>

#include <cmath>

#include "modelling/laplacian.hpp"
#include "modelling/nearest_rotation.hpp"

namespace airclay {
namespace {

double dihedral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {  // at edge a-b, faces abc, bad
  const Vec3 n1 = OpenMesh::cross(b - a, c - a), n2 = OpenMesh::cross(d - a, b - a);
  const double l = n1.norm() * n2.norm();
  return l > 0 ? std::acos(std::clamp(OpenMesh::dot(n1, n2) / l, -1.0, 1.0)) : 0.0;
}

}  // namespace

DeformationQuality deformation_quality(const Mesh& rest, const std::vector<Vec3>& moved) {
  DeformationQuality q;
  std::size_t edges = 0, interior = 0;
  for (auto e : rest.edges()) {
    const auto h = rest.halfedge_handle(e, 0);
    const int a = rest.from_vertex_handle(h).idx(), b = rest.to_vertex_handle(h).idx();
    const double l0 = (rest.point(Mesh::VertexHandle(a)) - rest.point(Mesh::VertexHandle(b))).norm();
    if (l0 <= 0) continue;
    const double s = std::abs((moved[a] - moved[b]).norm() - l0) / l0;
    q.mean_strain += s;
    q.max_strain = std::max(q.max_strain, s);
    ++edges;
    if (rest.is_boundary(e)) continue;
    // The corners opposite the edge in its two faces (the next vertex after the edge in each).
    const int c = rest.to_vertex_handle(rest.next_halfedge_handle(h)).idx();
    const int d = rest.to_vertex_handle(rest.next_halfedge_handle(rest.opposite_halfedge_handle(h))).idx();
    auto at = [&](int v) { return rest.point(Mesh::VertexHandle(v)); };
    q.mean_dihedral_change +=
        std::abs(dihedral(moved[a], moved[b], moved[c], moved[d]) - dihedral(at(a), at(b), at(c), at(d)));
    ++interior;
  }
  if (edges) q.mean_strain /= double(edges);
  if (interior) q.mean_dihedral_change /= double(interior);
  const Laplacian l = cotangent_laplacian(rest);
  for (int i = 0; i < l.stiffness.outerSize(); ++i) {
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, i); it; ++it) {
      if (it.row() == it.col()) continue;
      const Vec3 e = rest.point(Mesh::VertexHandle(int(it.row()))) - rest.point(Mesh::VertexHandle(i));
      const Vec3 f = moved[it.row()] - moved[i];
      covariance += std::abs(it.value()) * Eigen::Vector3d(f[0], f[1], f[2]) * Eigen::Vector3d(e[0], e[1], e[2]).transpose();
    }
    const Eigen::Matrix3d r = nearest_rotation(covariance);
    for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, i); it; ++it) {
      if (it.row() == it.col()) continue;
      const Vec3 e = rest.point(Mesh::VertexHandle(int(it.row()))) - rest.point(Mesh::VertexHandle(i));
      const Vec3 f = moved[it.row()] - moved[i];
      q.arap_energy += std::abs(it.value()) * (Eigen::Vector3d(f[0], f[1], f[2]) - r * Eigen::Vector3d(e[0], e[1], e[2])).squaredNorm();
    }
  }
  return q;
}

}  // namespace airclay
