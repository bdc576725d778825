#include "modelling/laplacian.hpp"

#include <cmath>
#include <vector>

namespace airclay {

Laplacian cotangent_laplacian(const Mesh& mesh) {
  const int n = int(mesh.n_vertices());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(mesh.n_faces() * 12);
  Laplacian out;
  out.area = Eigen::VectorXd::Zero(n);
  std::vector<int> corners;
  for (auto f : mesh.faces()) {
    corners.clear();
    for (auto v : mesh.fv_range(f)) corners.push_back(v.idx());
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      const int t[3] = {corners[0], corners[k], corners[k + 1]};
      Vec3 p[3];
      for (int i = 0; i < 3; ++i) p[i] = mesh.point(Mesh::VertexHandle(t[i]));
      const double area = 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
      if (area <= 0) continue;  // a degenerate triangle adds nothing
      double cot[3];            // at corner i, opposite the edge (i+1, i+2)
      bool obtuse = false;
      int obtuse_at = -1;
      for (int i = 0; i < 3; ++i) {
        const Vec3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
        const double dot = OpenMesh::dot(u, w);
        cot[i] = dot / OpenMesh::cross(u, w).norm();
        if (dot < 0) obtuse = true, obtuse_at = i;
      }
      for (int i = 0; i < 3; ++i) {
        const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
        const double w = 0.5 * cot[i];
        entries.emplace_back(a, b, w);
        entries.emplace_back(b, a, w);
        entries.emplace_back(a, a, -w);
        entries.emplace_back(b, b, -w);
      }
      for (int i = 0; i < 3; ++i) {
        double share;
        if (!obtuse) {  // the Voronoi region of corner i inside the triangle
          const double e1 = (p[(i + 1) % 3] - p[i]).sqrnorm(), e2 = (p[(i + 2) % 3] - p[i]).sqrnorm();
          share = (e1 * cot[(i + 2) % 3] + e2 * cot[(i + 1) % 3]) / 8.0;
        } else {
          share = i == obtuse_at ? area / 2 : area / 4;
        }
        out.area[t[i]] += share;
      }
    }
  }
  out.stiffness.resize(n, n);
  out.stiffness.setFromTriplets(entries.begin(), entries.end());
  return out;
}

}  // namespace airclay
