#include "modelling/plane_polygon.hpp"

#include <algorithm>
#include <cmath>

#include "core/polygon.hpp"
#include "modelling/exact_predicates.hpp"

namespace airclay {

int Polygon2::side(std::size_t k, const Vec3& w) const {
  return turn * orient2d(corners[k], corners[(k + 1) % corners.size()], w, i, j);
}

Polygon2 polygon2(const std::vector<Vec3>& corners, int i, int j) {
  Polygon2 p{corners, i, j, 0};
  const std::size_t n = corners.size();
  for (std::size_t k = 0; k < n; ++k) {  // convex: every turn the same way (straight corners allowed)
    const int o = orient2d(corners[k], corners[(k + 1) % n], corners[(k + 2) % n], i, j);
    if (o == 0) continue;
    if (p.turn != 0 && o != p.turn) return Polygon2{corners, i, j, 0};
    p.turn = o;
  }
  return p;
}

Polygon2 polygon2(const std::vector<Vec3>& corners) {
  const int k = dominant_axis(newell_normal(corners));
  return polygon2(corners, (k + 1) % 3, (k + 2) % 3);
}

PointPlace place(const Polygon2& poly, const Vec3& w) {
  const std::size_t n = poly.corners.size();
  for (std::size_t k = 0; k < n; ++k)
    if (poly.corners[k] == w) return {PointPlace::OnCorner, int(k)};
  int on = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const int s = poly.side(k, w);
    if (s < 0) return {};
    if (s == 0) {  // on edge k's line; with straight corners, on the segment that holds it
      const Vec3& a = poly.corners[k];
      const Vec3& b = poly.corners[(k + 1) % n];
      const bool between = std::min(a[poly.i], b[poly.i]) <= w[poly.i] && w[poly.i] <= std::max(a[poly.i], b[poly.i]) &&
                           std::min(a[poly.j], b[poly.j]) <= w[poly.j] && w[poly.j] <= std::max(a[poly.j], b[poly.j]);
      if (between) on = int(k);
    }
  }
  return on >= 0 ? PointPlace{PointPlace::OnEdge, on} : PointPlace{PointPlace::Inside, -1};
}

bool visibly_non_planar(const std::vector<Vec3>& corners) {
  const Vec3 n = newell_normal(corners);
  const double area2 = n.norm();
  if (area2 == 0) return false;
  Vec3 centre(0, 0, 0);
  for (const Vec3& c : corners) centre += c;
  centre /= double(corners.size());
  double size = 0, off = 0;
  for (const Vec3& c : corners) {
    size = std::max(size, (c - centre).norm());
    off = std::max(off, std::abs(OpenMesh::dot(n, c - centre)) / area2);
  }
  return off > 1e-10 * size;
}

bool visibly_non_planar(const Mesh& mesh, Mesh::FaceHandle f) {
  std::vector<Vec3> corners;
  for (auto v : mesh.fv_range(f)) corners.push_back(mesh.point(v));
  return visibly_non_planar(corners);
}

}  // namespace airclay
