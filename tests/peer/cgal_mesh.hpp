// airclay meshes as CGAL Surface_meshes, for comparing with the peer (CGAL's corefinement) in tests
// and benchmarks. CGAL's Booleans work on triangles: triangulate says whether to triangulate here,
// into each face's surface triangles (core/polygon), so that CGAL reads the solid we read: its own
// triangulation of a non-planar face would make another one (mpi.off's volume 1e-6 off ours).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "core/mesh.hpp"
#include "core/polygon.hpp"

namespace airclay::peer {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;

inline CgalMesh to_cgal(const Mesh& m, bool triangulate) {
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> v;
  for (auto h : m.vertices()) v.push_back(out.add_vertex({m.point(h)[0], m.point(h)[1], m.point(h)[2]}));
  std::vector<CgalMesh::Vertex_index> c;
  std::vector<Vec3> at;
  for (auto f : m.faces()) {
    c.clear();
    at.clear();
    for (auto h : m.fv_range(f)) c.push_back(v[h.idx()]), at.push_back(m.point(h));
    if (!triangulate || c.size() == 3) {
      out.add_face(c);
      continue;
    }
    const std::vector<uint32_t> t = surface_triangles(at);
    for (std::size_t k = 0; k + 2 < t.size(); k += 3) out.add_face(c[t[k]], c[t[k + 1]], c[t[k + 2]]);
  }
  return out;
}

inline Mesh from_cgal(const CgalMesh& m) {
  Mesh out;
  std::vector<Mesh::VertexHandle> v(m.number_of_vertices() + m.number_of_removed_vertices());
  for (auto h : m.vertices()) {
    const auto& p = m.point(h);
    v[std::size_t(h)] = out.add_vertex(Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  std::vector<Mesh::VertexHandle> c;
  for (auto f : m.faces()) {
    c.clear();
    for (auto h : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(v[std::size_t(h)]);
    out.add_face(c);
  }
  out.update_normals();
  return out;
}

}  // namespace airclay::peer
