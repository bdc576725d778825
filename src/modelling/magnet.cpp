#include "modelling/magnet.hpp"

#include <cmath>

#include "modelling/local_normals.hpp"

namespace airclay {

MagnetResult apply_magnet(Mesh& mesh, const glm::dmat4& model, const SphereRegion& sphere, MagnetMode mode) {
  MagnetResult result;
  const double r2 = sphere.radius * sphere.radius;
  const glm::dmat4 to_object = glm::inverse(model);
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(model)));
  const double sign = mode == MagnetMode::Sculpt ? -1.0 : 1.0;
  // Where each vertex goes, computed from the normals as they were before this update.
  std::vector<std::pair<int, glm::dvec3>> targets;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const glm::dvec3 world = glm::dvec3(model * glm::dvec4(p[0], p[1], p[2], 1.0));
    const glm::dvec3 q = world - sphere.center;
    const double q2 = glm::dot(q, q);
    if (q2 >= r2) continue;
    const auto& n = mesh.normal(v);
    glm::dvec3 d = normal_matrix * glm::dvec3(n[0], n[1], n[2]);
    const double length = glm::length(d);
    if (!(length > 1e-12)) continue;  // no normal (isolated vertex): nothing to move along
    d *= sign / length;
    // The exit point of the ray world + s d from the sphere: s^2 + 2 s (q.d) + q2 - r2 = 0, larger root.
    const double b = glm::dot(q, d);
    const double s = -b + std::sqrt(b * b - q2 + r2);
    targets.emplace_back(v.idx(), world + s * d);
    result.max_displacement = std::max(result.max_displacement, s);
  }
  for (const auto& [index, world] : targets) {
    const glm::dvec4 local = to_object * glm::dvec4(world, 1.0);
    mesh.set_point(Mesh::VertexHandle(index), Vec3(local.x, local.y, local.z));
    result.moved.push_back(index);
  }
  update_normals_around(mesh, result.moved);
  return result;
}

}  // namespace airclay
