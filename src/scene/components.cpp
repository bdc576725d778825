#include "scene/components.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace airclay {

glm::dmat4 Transform::matrix() const {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation);
  m *= glm::mat4_cast(rotation);
  return glm::scale(m, scale);
}

}  // namespace airclay
