// Math types shared by the scene and the renderer (GLM, double precision in the scene) and the
// conversions to and from the mesh's point type.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/mesh.hpp"

namespace airclay {

inline glm::dvec3 to_glm(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 to_vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// A rotation as its rotation vector (axis times angle, the angle in [0, pi]: the shorter way round)
// and back: the small-angle form in which filters carry orientation errors.
glm::dvec3 rotation_vector(const glm::dquat& q);
glm::dquat rotation_from_vector(const glm::dvec3& v);

// An affine matrix as translation * rotation * scale (a mirror as a negative x scale). False where no
// such product makes it to 1e-9 of its size (a shear, a perspective row, a zero scale): files from
// other tools carry such matrices, the scene's transforms cannot.
bool decompose_trs(const glm::dmat4& m, glm::dvec3& translation, glm::dquat& rotation, glm::dvec3& scale);

}  // namespace airclay
