#include "modelling/deformation_quality.hpp"

#include <algorithm>

#include <cmath>

#include "modelling/curvature.hpp"
#include "modelling/laplacian.hpp"
#include "modelling/nearest_rotation.hpp"

namespace airclay {
namespace {

double dihedral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {  // at edge a-b, faces abc, bad
  const Vec3 n1 = OpenMesh::cross(b - a, c - a), n2 = OpenMesh::cross(d - a, b - a);
  const double l = n1.norm() * n2.norm();
  return l > 0 ? std::acos(std::clamp(OpenMesh::dot(n1, n2) / l, -1.0, 1.0)) : 0.0;
}

Eigen::Vector3d to_eigen(const Vec3& p) { return {p[0], p[1], p[2]}; }

// Σ A_i (4 H² − 2 K) over interior vertices, with L x = M^-1 C x (|L x| = 2H) given.
double total_curvature(const Mesh& mesh, const Laplacian& l, const Eigen::MatrixXd& lx) {
  const std::vector<double> defect = angle_defects(mesh);
  double e = 0;
  for (auto v : mesh.vertices()) {
    if (mesh.is_boundary(v) || l.area[v.idx()] <= 0) continue;
    e += l.area[v.idx()] * lx.row(v.idx()).squaredNorm() - 2 * defect[std::size_t(v.idx())];
  }
  return e;
}

Eigen::MatrixXd laplace(const Laplacian& l, const Eigen::MatrixXd& x) {
  Eigen::VectorXd inverse_area = l.area;
  for (Eigen::Index i = 0; i < inverse_area.size(); ++i) inverse_area[i] = l.area[i] > 0 ? 1 / l.area[i] : 0;
  return inverse_area.asDiagonal() * (l.stiffness * x);
}

double largest_miss(const std::vector<Vec3>& moved, const Mesh& rest, const std::vector<int>& region, const glm::dmat4& t) {
  double worst = 0;
  for (int v : region) {
    if (v < 0 || v >= int(moved.size())) continue;
    const Vec3& p = rest.point(Mesh::VertexHandle(v));
    const glm::dvec3 target(t * glm::dvec4(p[0], p[1], p[2], 1.0));
    worst = std::max(worst, glm::length(target - glm::dvec3(moved[v][0], moved[v][1], moved[v][2])));
  }
  return worst;
}

// Per face of `m` at positions `p`: area vector (fan from the first corner) and the corner angles.
struct FaceMeasures {
  Vec3 area_vector{0, 0, 0};
  std::vector<double> angles;
};
FaceMeasures face_measures(const Mesh& m, Mesh::FaceHandle f, const std::vector<Vec3>& p) {
  std::vector<Vec3> c;
  for (auto v : m.fv_range(f)) c.push_back(p[std::size_t(v.idx())]);
  FaceMeasures out;
  for (std::size_t k = 1; k + 1 < c.size(); ++k) out.area_vector += 0.5 * OpenMesh::cross(c[k] - c[0], c[k + 1] - c[0]);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec3 u = c[(k + c.size() - 1) % c.size()] - c[k], w = c[(k + 1) % c.size()] - c[k];
    const double l = u.norm() * w.norm();
    out.angles.push_back(l > 0 ? std::acos(std::clamp(OpenMesh::dot(u, w) / l, -1.0, 1.0)) : 0.0);
  }
  return out;
}

}  // namespace

DeformationQuality deformation_quality(const Mesh& rest, const std::vector<Vec3>& moved,
                                       const DeformationTargets* targets) {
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
  std::vector<Vec3> rest_points;
  for (auto v : rest.vertices()) rest_points.push_back(rest.point(v));
  double volume0 = 0, volume1 = 0, area0 = 0, area1 = 0;
  std::size_t corners = 0;
  for (auto f : rest.faces()) {
    const FaceMeasures a = face_measures(rest, f, rest_points), b = face_measures(rest, f, moved);
    const int first = rest.cfv_begin(f)->idx();
    const Vec3 first0 = rest_points[std::size_t(first)], first1 = moved[std::size_t(first)];
    volume0 += OpenMesh::dot(first0, a.area_vector) / 3, volume1 += OpenMesh::dot(first1, b.area_vector) / 3;
    area0 += a.area_vector.norm(), area1 += b.area_vector.norm();
    if (OpenMesh::dot(a.area_vector, b.area_vector) < 0) ++q.flipped_faces;
    for (std::size_t k = 0; k < a.angles.size(); ++k) q.mean_angle_change += std::abs(b.angles[k] - a.angles[k]), ++corners;
  }
  if (corners) q.mean_angle_change /= double(corners);
  if (area0 > 0) q.area_ratio = area1 / area0;
  bool closed = true;
  for (auto h : rest.halfedges()) closed = closed && !rest.is_boundary(h);
  if (closed && std::abs(volume0) > 1e-12 * std::pow(area0, 1.5)) q.volume_ratio = volume1 / volume0;
  if (interior) q.mean_dihedral_change /= double(interior);
  const Laplacian l = cotangent_laplacian(rest);
  const Eigen::Index n = Eigen::Index(rest.n_vertices());
  Eigen::MatrixXd x(n, 3), y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    x.row(i) = to_eigen(rest.point(Mesh::VertexHandle(int(i)))).transpose();
    y.row(i) = to_eigen(moved[std::size_t(i)]).transpose();
  }
  const Eigen::MatrixXd delta = laplace(l, x), moved_delta = laplace(l, y);
  double detail_error = 0, detail_size = 0;
  for (int i = 0; i < l.stiffness.outerSize(); ++i) {
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double rest_length = 0, length = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, i); it; ++it) {
      if (it.row() == it.col()) continue;
      const Eigen::Vector3d e = (x.row(it.row()) - x.row(i)).transpose(), f = (y.row(it.row()) - y.row(i)).transpose();
      covariance += std::abs(it.value()) * f * e.transpose();
      rest_length += std::abs(it.value()) * e.squaredNorm();
      length += std::abs(it.value()) * f.squaredNorm();
    }
    const Eigen::Matrix3d r = nearest_rotation(covariance);
    for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, i); it; ++it) {
      if (it.row() == it.col()) continue;
      const Eigen::Vector3d e = (x.row(it.row()) - x.row(i)).transpose(), f = (y.row(it.row()) - y.row(i)).transpose();
      q.arap_energy += std::abs(it.value()) * (f - r * e).squaredNorm();
    }
    const double scale = rest_length > 0 ? std::sqrt(length / rest_length) : 1.0;
    const Eigen::Vector3d miss = moved_delta.row(i).transpose() - scale * r * delta.row(i).transpose();
    detail_error += l.area[i] * miss.squaredNorm();
    detail_size += l.area[i] * delta.row(i).squaredNorm();
  }
  q.detail_residual = detail_size > 0 ? std::sqrt(detail_error / detail_size) : std::sqrt(detail_error);
  Mesh result = rest;
  for (auto v : result.vertices()) result.set_point(v, moved[std::size_t(v.idx())]);
  q.rest_total_curvature = total_curvature(rest, l, delta);
  const Laplacian moved_l = cotangent_laplacian(result);
  q.total_curvature = total_curvature(result, moved_l, laplace(moved_l, y));
  if (targets) {
    q.fixed_residual = largest_miss(moved, rest, targets->fixed, targets->fixed_transform);
    q.handle_residual = largest_miss(moved, rest, targets->handle, targets->handle_transform);
  }
  return q;
}

}  // namespace airclay
