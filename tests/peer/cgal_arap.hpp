// CGAL's Surface_mesh_deformation (the deformation's named peer) run on an airclay mesh: every vertex
// not fixed in the region of interest, the handle's vertices its controls, moved by `transform`.
// Shared by the comparison test and the quality table, so both run the peer alike.
#pragma once

#include <CGAL/Surface_mesh_deformation.h>

#include <glm/glm.hpp>

#include <vector>

#include "core/mesh.hpp"
#include "peer/cgal_mesh.hpp"

namespace airclay::peer {

struct CgalArapResult {
  std::vector<Vec3> moved;
  bool preprocessed = false;  // CGAL could factorise its system
};

template <CGAL::Deformation_algorithm_tag Tag = CGAL::ORIGINAL_ARAP>
CgalArapResult cgal_arap(const Mesh& mesh, const std::vector<int>& fixed, const std::vector<int>& handle, const glm::dmat4& transform,
                         unsigned iterations, double tolerance) {
  CgalMesh m = to_cgal(mesh, false);
  CGAL::Surface_mesh_deformation<CgalMesh, CGAL::Default, CGAL::Default, Tag> d(m);
  std::vector<bool> is_fixed(mesh.n_vertices(), false);
  for (int v : fixed) is_fixed[std::size_t(v)] = true;
  for (std::size_t v = 0; v < is_fixed.size(); ++v)
    if (!is_fixed[v]) d.insert_roi_vertex(CgalMesh::Vertex_index(std::uint32_t(v)));
  for (int v : handle) d.insert_control_vertex(CgalMesh::Vertex_index(std::uint32_t(v)));
  CgalArapResult out;
  out.preprocessed = d.preprocess();
  for (int v : handle) {
    const Vec3 p = mesh.point(Mesh::VertexHandle(v));
    const glm::dvec3 q(transform * glm::dvec4(p[0], p[1], p[2], 1.0));
    d.set_target_position(CgalMesh::Vertex_index(std::uint32_t(v)), Kernel::Point_3(q.x, q.y, q.z));
  }
  d.deform(iterations, tolerance);
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
    const auto& p = m.point(CgalMesh::Vertex_index(std::uint32_t(v)));
    out.moved.push_back(Vec3(p.x(), p.y(), p.z()));
  }
  return out;
}

}  // namespace airclay::peer
