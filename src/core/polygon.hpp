// Polygon helpers shared by the renderer (triangles for the GPU) and the modelling kernels (virtual
// triangles of non-planar faces, inside tests of concave ones).
#pragma once

#include <algorithm>
#include <array>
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
  const double along = OpenMesh::dot(OpenMesh::cross(b - a, c - a), normal);  // squared below: no roots
  return along <= 0 || along * along <= 1e-24 * (b - a).sqrnorm() * (c - a).sqrnorm() * normal.sqrnorm();
}

// The triangles a face's surface is, wherever it is measured, tested or cut (volumes, areas, winding
// numbers, self-crossings, the Boolean's virtual triangles): one rule, so that the pieces a Boolean
// cuts from a non-planar face along these triangles add up to the face. The fan from the face's least
// corner (lexicographically), towards the lesser of its neighbours, where the face is convex and no
// triangle of the fan turns against the Newell normal or is flat; else the ear clipping of the
// corners listed from there. Decided so, a face's surface does not depend on where its listing
// starts nor on which way round it runs (a Boolean's difference turns faces round): turned round, it
// is the same triangles turned. Index triples into corners.
void surface_triangles(const std::vector<Vec3>& corners, std::vector<uint32_t>& out);
std::vector<uint32_t> surface_triangles(const std::vector<Vec3>& corners);

namespace detail {

// One side's term of the Newell sum: from corner a to the next, b.
inline void add_newell_term(Vec3& n, const Vec3& a, const Vec3& b) {
  n[0] += (a[1] - b[1]) * (a[2] + b[2]);
  n[1] += (a[2] - b[2]) * (a[0] + b[0]);
  n[2] += (a[0] - b[0]) * (a[1] + b[1]);
}

// surface_triangles' rule on the n >= 4 corners at c: emit(i, j, k) for each triangle. Nothing is
// allocated where the surface is the fan (volumes and winding numbers visit every face).
template <class Emit>
void emit_surface_triangles(const Vec3* c, std::size_t n, Emit&& emit) {
  auto less = [](const Vec3& p, const Vec3& q) { return p[0] != q[0] ? p[0] < q[0] : p[1] != q[1] ? p[1] < q[1] : p[2] < q[2]; };
  std::size_t least = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (less(c[k], c[least])) least = k;
  // Listed from the least corner towards the lesser of its neighbours: the same place and way round
  // however the face's corners are listed.
  const bool forward = !less(c[least == 0 ? n - 1 : least - 1], c[least + 1 == n ? 0 : least + 1]);
  std::array<uint32_t, 12> small_index;
  std::vector<uint32_t> large_index;
  uint32_t* listed = n <= small_index.size() ? small_index.data() : (large_index.resize(n), large_index.data());
  for (std::size_t j = 0, k = least; j < n; ++j) {
    listed[j] = uint32_t(k);
    k = forward ? (k + 1 == n ? 0 : k + 1) : (k == 0 ? n - 1 : k - 1);
  }
  auto at = [&](std::size_t j) -> const Vec3& { return c[listed[j < n ? j : j - n]]; };
  Vec3 normal(0, 0, 0);  // the Newell normal, summed in the listed order
  for (std::size_t j = 0; j < n; ++j) add_newell_term(normal, at(j), at(j + 1));
  // The fan where the face is convex and no fan triangle turns back or is flat. A concave face's fan
  // may not fold and still leave the face (mpi.off's 10-gon, 7 off planar in 20, whose fan crossed
  // its neighbour): ear clipping for those.
  bool fan = true;
  for (std::size_t j = 0; j < n && fan; ++j) fan = OpenMesh::dot(OpenMesh::cross(at(j + 1) - at(j), at(j + 2) - at(j + 1)), normal) > 0;
  for (std::size_t k = 1; k + 1 < n && fan; ++k) fan = !turns_against_or_flat(at(0), at(k), at(k + 1), normal);
  auto turned_back = [&](uint32_t i, uint32_t j, uint32_t k) {  // facing the corners' way
    if (forward) emit(listed[i], listed[j], listed[k]);
    else emit(listed[i], listed[k], listed[j]);
  };
  if (fan) {
    for (uint32_t k = 1; k + 1 < n; ++k) turned_back(0, k, k + 1);
    return;
  }
  std::vector<Vec3> s;
  for (std::size_t j = 0; j < n; ++j) s.push_back(at(j));
  const std::vector<uint32_t> t = triangulate_polygon(s);
  for (std::size_t k = 0; k + 2 < t.size(); k += 3) turned_back(t[k], t[k + 1], t[k + 2]);
}

}  // namespace detail

// Calls fn(a, b, c) with the points of each of the face's surface triangles (surface_triangles of
// its corners, in the same order).
template <class Fn>
void for_each_surface_triangle(const Mesh& mesh, Mesh::FaceHandle f, Fn&& fn) {
  std::array<Vec3, 12> small;  // most faces: no allocation
  thread_local std::vector<Vec3> large;
  std::size_t n = 0;
  for (auto v : mesh.fv_range(f)) {
    if (n < small.size()) small[n] = mesh.point(v);
    else {
      if (n == small.size()) large.assign(small.begin(), small.end());
      large.push_back(mesh.point(v));
    }
    ++n;
  }
  const Vec3* c = n <= small.size() ? small.data() : large.data();
  if (n == 3) fn(c[0], c[1], c[2]);
  else if (n > 3) detail::emit_surface_triangles(c, n, [&](uint32_t i, uint32_t j, uint32_t k) { fn(c[i], c[j], c[k]); });
}

}  // namespace airclay
