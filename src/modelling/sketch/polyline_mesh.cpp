#include "modelling/sketch/polyline_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "modelling/sketch/polyline.hpp"

namespace airclay {

Mesh polyline_mesh(const CurveNetwork& network, const std::vector<NetworkFace>& faces, int segments) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> node(network.nodes().size());
  std::vector<std::vector<Mesh::VertexHandle>> inner(network.curves().size());
  auto node_vertex = [&](int n) {
    if (!node[std::size_t(n)].is_valid()) node[std::size_t(n)] = mesh.add_vertex(to_vec3(network.nodes()[std::size_t(n)]));
    return node[std::size_t(n)];
  };
  for (const NetworkFace& f : faces) {
    std::vector<Mesh::VertexHandle> corners;
    for (const FaceSide& s : f.sides) {
      const NetworkCurve& curve = network.curve(s.curve);
      auto& between = inner[std::size_t(s.curve)];
      if (between.empty()) {
        const std::vector<glm::dvec3> even = polyline_even(curve.points, segments);
        for (int k = 1; k < segments; ++k) between.push_back(mesh.add_vertex(to_vec3(even[std::size_t(k)])));
      }
      // The side's first corner and the points after it.
      corners.push_back(node_vertex(s.reversed ? curve.to : curve.from));
      if (s.reversed) corners.insert(corners.end(), between.rbegin(), between.rend());
      else corners.insert(corners.end(), between.begin(), between.end());
    }
    mesh.add_face(corners);
  }
  mesh.update_normals();
  return mesh;
}

namespace {

// An open tube of the given radius around the polyline (8 sides, a ring at every point).
void add_tube(Mesh& mesh, const std::vector<glm::dvec3>& p, double radius) {
  constexpr int kSides = 8;
  glm::dvec3 side(0.0);
  std::vector<std::vector<Mesh::VertexHandle>> rings;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec3 t = glm::normalize(p[std::min(i + 1, p.size() - 1)] - p[i > 0 ? i - 1 : 0] + glm::dvec3(1e-12, 0, 0));
    // A frame carried along: the previous side made perpendicular to the new tangent.
    if (i == 0) side = std::abs(t.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    side = glm::normalize(side - t * glm::dot(side, t));
    const glm::dvec3 up = glm::cross(t, side);
    std::vector<Mesh::VertexHandle> ring;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * M_PI * k / kSides;
      ring.push_back(mesh.add_vertex(to_vec3(p[i] + radius * (std::cos(a) * side + std::sin(a) * up))));
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i)
    for (int k = 0; k < kSides; ++k) {
      const int l = (k + 1) % kSides;
      mesh.add_face({rings[i][std::size_t(k)], rings[i][std::size_t(l)], rings[i + 1][std::size_t(l)], rings[i + 1][std::size_t(k)]});
    }
}

}  // namespace

Mesh curve_tubes(const CurveNetwork& network, double radius, bool sharp) {
  Mesh mesh;
  for (const NetworkCurve& curve : network.curves())
    if (curve.sharp == sharp) add_tube(mesh, curve.points, radius);
  mesh.update_normals();
  return mesh;
}

Mesh polyline_tubes(const std::vector<std::vector<glm::dvec3>>& lines, double radius) {
  Mesh mesh;
  for (const auto& points : lines)
    if (points.size() >= 2) add_tube(mesh, points, radius);
  mesh.update_normals();
  return mesh;
}

Mesh polyline_tube(const std::vector<glm::dvec3>& points, double radius) {
  Mesh mesh;
  add_tube(mesh, points, radius);
  mesh.update_normals();
  return mesh;
}

}  // namespace airclay
