#include "modelling/self_intersection.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

#include "core/polygon.hpp"

namespace airclay {

std::optional<std::pair<int, int>> find_self_intersection(const Mesh& mesh) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = CGAL::Surface_mesh<Kernel::Point_3>;
  Triangles t;
  std::vector<Triangles::Vertex_index> v;
  v.reserve(mesh.n_vertices());
  for (auto h : mesh.vertices()) v.push_back(t.add_vertex({mesh.point(h)[0], mesh.point(h)[1], mesh.point(h)[2]}));
  std::vector<int> face_of;  // triangle -> the mesh's face
  std::vector<Triangles::Vertex_index> c;
  std::vector<Vec3> at;
  for (auto f : mesh.faces()) {
    c.clear();
    at.clear();
    for (auto h : mesh.fv_range(f)) {
      c.push_back(v[h.idx()]);
      at.push_back(mesh.point(h));
    }
    // The surface the Booleans read (core/polygon): a concave face's fan would leave the face.
    const std::vector<uint32_t> tri = surface_triangles(at);
    for (std::size_t k = 0; k + 2 < tri.size(); k += 3)
      if (t.add_face(c[tri[k]], c[tri[k + 1]], c[tri[k + 2]]) != Triangles::null_face()) face_of.push_back(f.idx());
  }
  std::vector<std::pair<Triangles::Face_index, Triangles::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(t, std::back_inserter(pairs));
  for (const auto& [x, y] : pairs) {
    const int fx = face_of[std::size_t(x)], fy = face_of[std::size_t(y)];
    if (fx != fy) return std::make_pair(fx, fy);  // a non-planar polygon's own fan may fold: not a crossing
  }
  return std::nullopt;
}

SelfCrossingCheck::SelfCrossingCheck(const Mesh& a, const Mesh& b)
    : checks_{std::async(std::launch::async, [&a] { return find_self_intersection(a); }),
              std::async(std::launch::async, [&b] { return find_self_intersection(b); })} {}

std::optional<SelfCrossingCheck::Crossing> SelfCrossingCheck::get() {
  std::optional<Crossing> found;
  for (int m = 0; m < 2; ++m)
    if (const auto faces = checks_[m].get(); faces && !found) found = Crossing{m, *faces};
  return found;
}

}  // namespace airclay
