#include "core/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {

bool is_convex(const std::vector<Vec3>& p, const Vec3& normal) {
  const size_t n = p.size();
  if (n == 3) return true;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % n];
    const Vec3& c = p[(i + 2) % n];
    if (OpenMesh::dot(OpenMesh::cross(b - a, c - b), normal) <= 0) return false;
  }
  return true;
}

int dominant_axis(const Vec3& n) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k])) k = i;
  return k;
}

Vec3 newell_normal(const std::vector<Vec3>& p) {
  Vec3 n(0, 0, 0);
  for (size_t i = 0; i < p.size(); ++i) detail::add_newell_term(n, p[i], p[(i + 1) % p.size()]);
  return n;
}

Vec3 newell_normal(const Mesh& mesh, Mesh::FaceHandle f) {
  Vec3 n(0, 0, 0);
  auto it = mesh.cfv_iter(f);
  if (!it.is_valid()) return n;
  const Vec3 first = mesh.point(*it);
  Vec3 previous = first;
  for (++it; it.is_valid(); ++it) {
    const Vec3 corner = mesh.point(*it);
    detail::add_newell_term(n, previous, corner);
    previous = corner;
  }
  detail::add_newell_term(n, previous, first);
  return n;
}

std::vector<uint32_t> triangulate_polygon(const std::vector<Vec3>& corners) {
  const size_t n = corners.size();
  std::vector<uint32_t> out;
  if (n < 3) return out;
  if (n == 3) return {0, 1, 2};
  const Vec3 normal = newell_normal(corners);
  const double len = normal.norm();
  auto fan = [&] {
    std::vector<uint32_t> f;
    for (uint32_t i = 1; i + 1 < n; ++i) f.insert(f.end(), {0, i, i + 1});
    return f;
  };
  if (len <= 0) return fan();
  const Vec3 nz = normal / len;
  // 2D coordinates in the polygon's plane.
  Vec3 ux = std::abs(nz[0]) < 0.9 ? OpenMesh::cross(nz, Vec3(1, 0, 0)) : OpenMesh::cross(nz, Vec3(0, 1, 0));
  ux.normalize();
  const Vec3 uy = OpenMesh::cross(nz, ux);
  std::vector<double> x(n), y(n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = OpenMesh::dot(corners[i], ux);
    y[i] = OpenMesh::dot(corners[i], uy);
  }
  auto cross2 = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
  };
  std::vector<uint32_t> ring(n);
  for (uint32_t i = 0; i < n; ++i) ring[i] = i;
  size_t guard = 0;
  // A corner whose sides are in line but for roundings (a face with a corner in the middle of a
  // straight side) is not an ear while another is: its triangle would have no area, and the
  // intersection, which cuts non-planar faces along these triangles, would find the curve crossing
  // two of its sides at one point.
  auto flat = [&](uint32_t a, uint32_t b, uint32_t c) {
    const double ab = std::hypot(x[b] - x[a], y[b] - y[a]), bc = std::hypot(x[c] - x[b], y[c] - y[b]);
    return cross2(a, b, c) <= 1e-12 * ab * bc;
  };
  while (ring.size() > 3 && guard++ < n * n) {
    bool clipped = false;
    for (int pass = 0; pass < 2 && !clipped; ++pass) {  // flat corners only where no other is an ear
      for (size_t i = 0; i < ring.size(); ++i) {
        const uint32_t a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c = ring[(i + 1) % ring.size()];
        if (cross2(a, b, c) <= 0) continue;  // reflex or degenerate corner (the ring is counter-clockwise)
        if (pass == 0 && flat(a, b, c)) continue;
        bool inside = false;
        for (uint32_t p : ring) {
          if (p == a || p == b || p == c) continue;
          // On the first pass a corner a rounding off the ear's sides blocks it too: a diagonal
          // through a corner (mpi.off has three corners of one face on one line) would leave a
          // triangle of no area, and the two beside it overlapping the face's other triangles.
          auto side = [&](uint32_t u, uint32_t w) {
            const double slack = pass == 0 ? 1e-12 * std::hypot(x[w] - x[u], y[w] - y[u]) * std::hypot(x[p] - x[u], y[p] - y[u]) : 0;
            return cross2(u, w, p) >= -slack;
          };
          if (side(a, b) && side(b, c) && side(c, a)) {
            inside = true;
            break;
          }
        }
        if (inside) continue;
        out.insert(out.end(), {a, b, c});
        ring.erase(ring.begin() + long(i));
        clipped = true;
        break;
      }
    }
    if (!clipped) return fan();
  }
  if (ring.size() == 3) out.insert(out.end(), {ring[0], ring[1], ring[2]});
  return out;
}

void surface_triangles(const std::vector<Vec3>& corners, std::vector<uint32_t>& out) {
  out.clear();
  if (corners.size() == 3) out = {0, 1, 2};
  if (corners.size() <= 3) return;
  detail::emit_surface_triangles(corners.data(), corners.size(), [&](uint32_t i, uint32_t j, uint32_t k) { out.insert(out.end(), {i, j, k}); });
}

std::vector<uint32_t> surface_triangles(const std::vector<Vec3>& corners) {
  std::vector<uint32_t> out;
  surface_triangles(corners, out);
  return out;
}

namespace {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length_sq = ab.sqrnorm();
  if (length_sq == 0) return a;
  return a + ab * std::clamp(OpenMesh::dot(p - a, ab) / length_sq, 0.0, 1.0);
}

}  // namespace

// p dropped onto the plane where it falls inside, else the nearest of the three edges'. Each side's
// test is a cross product of two differences (an error of a rounding of the edge times the distance),
// not the differences of products of dot products of Ericson's regions (5.1.5), which cancel on a
// needle (a triangle 14 long and 3e-5 wide put interior points 9e-5 off it).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = OpenMesh::cross(b - a, c - a);
  const double n_sq = n.sqrnorm();
  if (n_sq > 0) {
    const Vec3 q = p - n * (OpenMesh::dot(p - a, n) / n_sq);
    if (OpenMesh::dot(OpenMesh::cross(b - a, q - a), n) >= 0 && OpenMesh::dot(OpenMesh::cross(c - b, q - b), n) >= 0 &&
        OpenMesh::dot(OpenMesh::cross(a - c, q - c), n) >= 0)
      return q;
  }
  Vec3 best = closest_on_segment(p, a, b);
  for (const Vec3& q : {closest_on_segment(p, b, c), closest_on_segment(p, c, a)})
    if ((q - p).sqrnorm() < (best - p).sqrnorm()) best = q;
  return best;
}

}  // namespace airclay
