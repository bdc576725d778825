#include "modelling/vertex_selection.hpp"

#include <algorithm>
#include <iterator>

namespace airclay {
namespace {

template <class Inside>
VertexSelection select_where(const Mesh& mesh, const glm::dmat4& model, Inside inside) {
  VertexSelection out;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const glm::dvec3 world = glm::dvec3(model * glm::dvec4(p[0], p[1], p[2], 1.0));
    if (inside(world)) out.push_back(v.idx());
  }
  return out;  // vertices() runs in index order: already sorted
}

}  // namespace

VertexSelection select_vertices(const Mesh& mesh, const glm::dmat4& model, const SphereRegion& sphere) {
  const double r2 = sphere.radius * sphere.radius;
  return select_where(mesh, model, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - sphere.center;
    return glm::dot(d, d) <= r2;
  });
}

VertexSelection select_vertices(const Mesh& mesh, const glm::dmat4& model, const PlaneRegion& plane) {
  return select_where(mesh, model, [&](const glm::dvec3& p) { return glm::dot(plane.normal, p) >= plane.offset; });
}

VertexSelection merge_selections(const VertexSelection& a, const VertexSelection& b) {
  VertexSelection out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

glm::dvec3 selection_barycentre(const Mesh& mesh, const VertexSelection& selection) {
  if (selection.empty()) return glm::dvec3(0.0);
  glm::dvec3 sum(0.0);
  for (int i : selection) {
    const auto& p = mesh.point(Mesh::VertexHandle(i));
    sum += glm::dvec3(p[0], p[1], p[2]);
  }
  return sum / double(selection.size());
}

bool selection_fits(const Mesh& mesh, const VertexSelection& selection) {
  return std::all_of(selection.begin(), selection.end(), [&](int i) { return i >= 0 && i < int(mesh.n_vertices()); });
}

}  // namespace airclay
