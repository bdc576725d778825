#include "modelling/detail_transfer.hpp"

#include <limits>

#include "core/parallel.hpp"
#include "core/polygon.hpp"
#include "modelling/nearest_rotation.hpp"

namespace airclay {
namespace {

Eigen::Vector3d eigen(const Vec3& p) { return {p[0], p[1], p[2]}; }

// Barycentric coordinates of q (on the triangle's plane) in the triangle a, b, c.
std::array<double, 3> barycentric(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e0 = b - a, e1 = c - a, r = q - a;
  const double d00 = OpenMesh::dot(e0, e0), d01 = OpenMesh::dot(e0, e1), d11 = OpenMesh::dot(e1, e1);
  const double d20 = OpenMesh::dot(r, e0), d21 = OpenMesh::dot(r, e1);
  const double det = d00 * d11 - d01 * d01;
  if (!(std::abs(det) > 0)) return {1, 0, 0};  // a degenerate triangle: its first corner
  const double v = (d11 * d20 - d01 * d21) / det, w = (d00 * d21 - d01 * d20) / det;
  return {1 - v - w, v, w};
}

}  // namespace

DetailTransfer::DetailTransfer(const std::vector<Vec3>& fine_rest, const Mesh& coarse, const std::vector<int>& representative)
    : rides_(fine_rest.size()), fine_rest_(fine_rest) {
  ring_start_.push_back(0);
  for (auto v : coarse.vertices()) {
    for (auto w : coarse.vv_range(v)) {
      ring_vertex_.push_back(w.idx());
      ring_edge_.push_back(eigen(coarse.point(w) - coarse.point(v)));
    }
    ring_start_.push_back(int(ring_vertex_.size()));
  }
  // Candidate triangles for a fine vertex: those round its coarse vertex and that vertex's neighbours
  // (a collapse moves a vertex's support by about one coarse edge).
  for (std::size_t i = 0; i < fine_rest.size(); ++i) {
    const int r = representative[i];
    if (r < 0) continue;
    const Vec3& p = fine_rest[i];
    double best = std::numeric_limits<double>::infinity();
    Ride ride;
    auto consider = [&](Mesh::VertexHandle around) {
      for (auto f : coarse.vf_range(around)) {
        std::array<int, 3> c{};
        int k = 0;
        for (auto v : coarse.fv_range(f))
          if (k < 3) c[std::size_t(k++)] = v.idx();
        const Vec3 &a = coarse.point(Mesh::VertexHandle(c[0])), &b = coarse.point(Mesh::VertexHandle(c[1])),
                   &d = coarse.point(Mesh::VertexHandle(c[2]));
        const Vec3 q = closest_on_triangle(p, a, b, d);
        const double distance = (p - q).sqrnorm();
        if (distance < best) {
          best = distance;
          ride.corner = c;
          ride.weight = barycentric(q, a, b, d);
          ride.offset = eigen(p - q);
        }
      }
    };
    const Mesh::VertexHandle rv(r);
    consider(rv);
    for (auto w : coarse.vv_range(rv)) consider(w);
    if (ride.corner[0] < 0) {  // a coarse vertex without faces: ride on it alone
      ride.corner = {r, r, r};
      ride.weight = {1, 0, 0};
      ride.offset = eigen(p - coarse.point(rv));
    }
    rides_[i] = ride;
  }
}

std::vector<Vec3> DetailTransfer::apply(const std::vector<Vec3>& coarse_moved) const {
  const std::size_t m = ring_start_.size() - 1;
  std::vector<Eigen::Matrix3d> turn(m, Eigen::Matrix3d::Identity());
  parallel_ranges(m, [&](std::size_t first, std::size_t end) {
    for (std::size_t i = first; i < end; ++i) {
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (int k = ring_start_[i]; k < ring_start_[i + 1]; ++k)
        covariance.noalias() += eigen(coarse_moved[std::size_t(ring_vertex_[std::size_t(k)])] - coarse_moved[i]) *
                                ring_edge_[std::size_t(k)].transpose();
      if (ring_start_[i + 1] > ring_start_[i]) turn[i] = nearest_rotation(covariance);
    }
  }, 2048);
  std::vector<Vec3> out(rides_.size());
  parallel_ranges(rides_.size(), [&](std::size_t first, std::size_t end) {
    for (std::size_t i = first; i < end; ++i) {
      const Ride& r = rides_[i];
      if (r.corner[0] < 0) {
        out[i] = fine_rest_[i];
        continue;
      }
      Eigen::Vector3d foot = Eigen::Vector3d::Zero();
      Eigen::Matrix3d blend = Eigen::Matrix3d::Zero();
      for (std::size_t k = 0; k < 3; ++k) {
        foot += r.weight[k] * eigen(coarse_moved[std::size_t(r.corner[k])]);
        blend += r.weight[k] * turn[std::size_t(r.corner[k])];
      }
      const Eigen::Vector3d p = foot + blend * r.offset;
      out[i] = Vec3(p.x(), p.y(), p.z());
    }
  }, 16384);
  return out;
}

}  // namespace airclay
