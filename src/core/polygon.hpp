// Polygon helpers shared by the renderer (triangles for the GPU) and the modelling kernels (virtual
// triangles of non-planar faces, inside tests of concave ones).
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.hpp"

namespace airclay {

// The Newell normal of a polygon: its area vector, robust for non-planar and concave polygons.
Vec3 newell_normal(const std::vector<Vec3>& corners);
// The same of a mesh face's corners (the same sums in the same order), without copying them out.
Vec3 newell_normal(const Mesh& mesh, Mesh::FaceHandle f);

// The point of triangle abc nearest to p.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// The axis (0, 1, 2) a normal is most along: dropping it projects a polygon onto the coordinate
// plane that keeps it largest.
int dominant_axis(const Vec3& normal);

// Whether every corner turns the same way about the normal (a fan is then a correct triangulation).
bool is_convex(const std::vector<Vec3>& corners, const Vec3& normal);

// Triangulates one polygon (given by its corners, in order) by ear clipping in the plane of its Newell
// normal, so concave polygons fill correctly; returns index triples into corners. A polygon that
// cannot be clipped (self-intersecting) falls back to a fan.
std::vector<uint32_t> triangulate_polygon(const std::vector<Vec3>& corners);

// Calls fn(a, b, c) with the points of each triangle of the face's fan from its first corner (a
// measure that any triangulation of a planar face agrees with).
template <class Fn>
void for_each_fan_triangle(const Mesh& mesh, Mesh::FaceHandle f, Fn&& fn) {
  auto it = mesh.cfv_iter(f);
  const Vec3 a = mesh.point(*it);
  ++it;
  Vec3 b = mesh.point(*it);
  for (++it; it.is_valid(); ++it) {
    const Vec3 c = mesh.point(*it);
    fn(a, b, c);
    b = c;
  }
}

}  // namespace airclay
