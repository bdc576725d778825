#include "modelling/local_normals.hpp"

#include <algorithm>

namespace airclay {

void update_normals_around(Mesh& mesh, const std::vector<int>& moved_vertices) {
  std::vector<Mesh::FaceHandle> faces;
  for (int i : moved_vertices)
    for (auto f : mesh.vf_range(Mesh::VertexHandle(i))) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::vector<Mesh::VertexHandle> vertices;
  for (auto f : faces) {
    mesh.update_normal(f);
    for (auto v : mesh.fv_range(f)) vertices.push_back(v);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (auto v : vertices) mesh.update_normal(v);
}

}  // namespace airclay
