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

// Whether triangle abc turns against `normal` or is flat but for roundings (a corner in the middle
// of a straight side, seen from one end of it): a fan holding one folds, or holds a sliver along the
// face's side that crosses the neighbour face there.
inline bool turns_against_or_flat(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal) {
  return OpenMesh::dot(OpenMesh::cross(b - a, c - a), normal) <= 1e-12 * (b - a).norm() * (c - a).norm() * normal.norm();
}

// The triangles a face's surface is, wherever it is measured, tested or cut (volumes, areas, winding
// numbers, self-crossings, the Boolean's virtual triangles): one rule, so that the pieces a Boolean
// cuts from a non-planar face along these triangles add up to the face. The fan from the face's least
// corner (lexicographically), towards the lesser of its neighbours, where the face is convex and no
// triangle of the fan turns against the Newell normal or is flat; else the ear clipping of the
// corners listed from there. Decided so, a
// face's surface does not depend on where its listing starts nor on which way round it runs (a
// Boolean's difference turns faces round): turned round, it is the same triangles turned. Index
// triples into corners.
void surface_triangles(const std::vector<Vec3>& corners, std::vector<uint32_t>& out);
std::vector<uint32_t> surface_triangles(const std::vector<Vec3>& corners);

// Calls fn(a, b, c) with the points of each of the face's surface triangles (surface_triangles of
// its corners, in the same order).
template <class Fn>
void for_each_surface_triangle(const Mesh& mesh, Mesh::FaceHandle f, Fn&& fn) {
  if (mesh.valence(f) == 3) {
    auto it = mesh.cfv_iter(f);
    const Vec3 a = mesh.point(*it++);
    const Vec3 b = mesh.point(*it++);
    fn(a, b, mesh.point(*it));
    return;
  }
  thread_local std::vector<Vec3> corners;  // reused: volumes and winding numbers visit every face
  thread_local std::vector<uint32_t> t;
  corners.clear();
  for (auto v : mesh.fv_range(f)) corners.push_back(mesh.point(v));
  surface_triangles(corners, t);
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) fn(corners[t[k]], corners[t[k + 1]], corners[t[k + 2]]);
}

}  // namespace airclay
