#include "scene/components.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace airclay {

glm::dmat4 Transform::matrix() const {
  // A quarter turn made by a quaternion has entries a rounding off 0 and ±1 (cos(pi/4)^2 is not 1/2
  // in doubles), which leaves faces that should meet flush a rounding off coplanar. Entries that
  // close are snapped: the turn is then exact, and no other rotation moves by more than 1e-15.
  glm::dmat4 r = glm::mat4_cast(rotation);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      double& e = r[c][k];
      if (std::abs(e) < 1e-15) e = 0.0;
      else if (std::abs(std::abs(e) - 1.0) < 1e-15) e = e < 0 ? -1.0 : 1.0;
    }
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation);
  m *= r;
  return glm::scale(m, scale);
}

}  // namespace airclay
