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

}  // namespace airclay
