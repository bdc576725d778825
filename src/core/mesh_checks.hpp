// Measures of a mesh that `airclay info` reports and tests assert: counts, face-degree histogram,
// boundary loops, manifoldness, closedness, signed volume, area, Euler characteristic, genus, bounds.
#pragma once

#include <cstddef>
#include <map>

#include "core/mesh.hpp"

namespace airclay {

struct Bounds {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  bool empty = true;
  void extend(const Vec3& p);
  Vec3 center() const { return (min + max) * 0.5; }
  Vec3 size() const { return max - min; }
  // Whether the two boxes share a point (touching counts); an empty box meets nothing.
  bool meets(const Bounds& o) const {
    if (empty || o.empty) return false;
    for (int k = 0; k < 3; ++k)
      if (max[k] < o.min[k] || o.max[k] < min[k]) return false;
    return true;
  }
  // Whether p lies in the box (on its sides counts).
  bool contains(const Vec3& p) const {
    if (empty) return false;
    for (int k = 0; k < 3; ++k)
      if (p[k] < min[k] || max[k] < p[k]) return false;
    return true;
  }
};

struct MeshStats {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::map<std::size_t, std::size_t> face_degrees;  // degree -> number of faces
  std::size_t boundary_loops = 0;
  std::size_t components = 0;       // connected components of faces (isolated vertices not counted)
  std::size_t isolated_vertices = 0;
  bool manifold = false;   // every edge has at most two faces and every vertex a single fan
  bool closed = false;     // manifold, no boundary, at least one face
  double volume = 0;       // signed, mm^3: positive for closed, outward-oriented meshes
  double area = 0;         // mm^2
  long euler_characteristic = 0;  // V - E + F
  long genus = 0;          // (2C - chi - B) / 2 over the components; meaningful where manifold
  Bounds bbox;
};

// Computes all measures; polygons are measured through their surface triangles (core/polygon).
MeshStats mesh_stats(const Mesh& mesh);

// The volume the faces enclose, signed: positive for a closed mesh whose faces look outwards.
double signed_volume(const Mesh& mesh);
Bounds mesh_bounds(const Mesh& mesh);

}  // namespace airclay
