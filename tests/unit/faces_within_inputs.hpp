// Issue 5's "every output face lies inside one input face", checkable on any pair: the Boolean only
// splits faces, so each face of a result lies in one face of A or of B. A result face is inside an
// input face when its corners and a point inside each of its triangles are within `tolerance` of it
// (of one of its triangles: ear-clipped, right for concave faces, or its surface triangles, as the
// intersection reads a non-planar face). A crossing point a rounding off, a sliver folded out of
// its face or a face made across two input faces fails it, though volume and closedness hold.
#pragma once

#include <algorithm>
#include <vector>

#include "core/bvh.hpp"
#include "core/mesh.hpp"
#include "core/mesh_checks.hpp"
#include "core/polygon.hpp"

namespace airclay::test {

namespace detail {

// A face's corners in the order the intersection reads them: from its first halfedge's start.
inline std::vector<Vec3> corners_of(const Mesh& m, Mesh::FaceHandle f) {
  std::vector<Vec3> c;
  for (auto h : m.fh_range(f)) c.push_back(m.point(m.from_vertex_handle(h)));
  return c;
}

// Triangles (as corner index triples) that cover the face whichever way the intersection reads it:
// ear-clipped from corner 0 (planar faces) or its surface triangles (core/polygon; the virtual
// triangles of a non-planar face).
inline std::vector<uint32_t> covering_triangles(const std::vector<Vec3>& c) {
  std::vector<uint32_t> t = triangulate_polygon(c);
  for (uint32_t k : surface_triangles(c)) t.push_back(k);
  return t;
}

inline bool near_face(const Vec3& p, const std::vector<Vec3>& c, const std::vector<uint32_t>& t, double tolerance) {
  for (std::size_t k = 0; k + 2 < t.size(); k += 3)
    if ((closest_on_triangle(p, c[t[k]], c[t[k + 1]], c[t[k + 2]]) - p).norm() <= tolerance) return true;
  return false;
}

// How far the face's corners stray from the plane through their centroid along the Newell normal,
// both ways: a piece of a non-planar face spans its triangles, so points inside the piece may be off
// them by this much (its corners may not).
inline double non_planarity(const std::vector<Vec3>& c) {
  const Vec3 n = newell_normal(c).normalized();
  Vec3 centroid(0, 0, 0);
  for (const Vec3& p : c) centroid += p / double(c.size());
  double lo = 0, hi = 0;
  for (const Vec3& p : c) {
    const double d = OpenMesh::dot(n, p - centroid);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  return hi - lo;
}

}  // namespace detail

// The tolerance the check reads positions to: 1e-9 of the inputs' size (at least 1e-9).
inline double in_face_tolerance(const Mesh& a, const Mesh& b) {
  Bounds box = mesh_bounds(a);
  const Bounds bb = mesh_bounds(b);
  box.extend(bb.min), box.extend(bb.max);
  return 1e-9 * std::max(1.0, box.size().norm());
}

inline int faces_outside_every_input_face(const Mesh& result, const Mesh& a, const Mesh& b, double tolerance) {
  const Mesh* inputs[2] = {&a, &b};
  const FaceBvh bvh[2] = {FaceBvh(a), FaceBvh(b)};
  int outside = 0;
  for (auto f : result.faces()) {
    const std::vector<Vec3> c = detail::corners_of(result, f);
    std::vector<Vec3> inner;
    const std::vector<uint32_t> own = triangulate_polygon(c);
    for (std::size_t k = 0; k + 2 < own.size(); k += 3) inner.push_back((c[own[k]] + c[own[k + 1]] + c[own[k + 2]]) / 3.0);
    Bounds box;
    for (const Vec3& p : c) box.extend(p);
    box.min -= Vec3(tolerance, tolerance, tolerance), box.max += Vec3(tolerance, tolerance, tolerance);
    bool inside = false;
    for (int side = 0; side < 2 && !inside; ++side)
      for (auto g : bvh[side].faces_in_box(box)) {
        const std::vector<Vec3> gc = detail::corners_of(*inputs[side], g);
        const std::vector<uint32_t> t = detail::covering_triangles(gc);
        const double inner_tolerance = tolerance + detail::non_planarity(gc);
        auto near = [&](double within) { return [&, within](const Vec3& p) { return detail::near_face(p, gc, t, within); }; };
        if (std::all_of(c.begin(), c.end(), near(tolerance)) && std::all_of(inner.begin(), inner.end(), near(inner_tolerance))) {
          inside = true;
          break;
        }
      }
    outside += !inside;
  }
  return outside;
}

}  // namespace airclay::test
