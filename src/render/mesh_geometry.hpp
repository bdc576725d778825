// What the GPU draws of a mesh, built on the CPU: triangles for shading (each polygon triangulated
// here, for the GPU only), the true polygon edges as lines (never the triangulation's diagonals), and
// the vertices as points. Positions in object space, millimetres, as floats.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.hpp"
#include "core/polygon.hpp"

namespace airclay {

struct MeshGeometry {
  std::vector<float> triangles;  // per vertex: position xyz, face normal xyz
  std::vector<float> edges;      // per edge: two positions
  std::vector<float> points;     // per vertex: position
  std::vector<uint32_t> triangle_vertex_ids;  // per triangle vertex: the mesh vertex it is (colour maps)
  uint32_t triangle_vertices() const { return uint32_t(triangles.size() / 6); }
  uint32_t edge_vertices() const { return uint32_t(edges.size() / 3); }
  uint32_t point_count() const { return uint32_t(points.size() / 3); }
};

MeshGeometry build_mesh_geometry(const Mesh& mesh);

}  // namespace airclay
