#include "modelling/patch_transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "modelling/local_normals.hpp"

namespace airclay {

void transform_vertices(Mesh& mesh, const VertexSelection& selection, const glm::dmat4& model, const glm::dmat4& world) {
  const glm::dmat4 local = glm::inverse(model) * world * model;
  for (int i : selection) {
    auto& p = mesh.point(Mesh::VertexHandle(i));
    const glm::dvec4 q = local * glm::dvec4(p[0], p[1], p[2], 1.0);
    p = Vec3(q.x, q.y, q.z);
  }
  update_normals_around(mesh, selection);
}

glm::dmat4 about_centre(const glm::dvec3& centre, const glm::dquat& rotation, const glm::dvec3& scale,
                        const glm::dvec3& translation) {
  return glm::translate(glm::dmat4(1.0), centre + translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::dmat4(1.0), scale) * glm::translate(glm::dmat4(1.0), -centre);
}

}  // namespace airclay
