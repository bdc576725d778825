// What a local tool shows where the hand is: the selection plane on the palm or the sphere on the
// fingertip (scene space, mm). The renderer draws them as cues.
#pragma once

#include "core/math.hpp"

namespace airclay {

struct ToolShape {
  enum class Kind { Plane, Sphere } kind = Kind::Sphere;
  glm::dvec3 center{0.0};
  glm::dvec3 normal{0, 1, 0};  // plane: the side it selects
  double radius = 0;           // sphere: its radius; plane: half the side of the square drawn
  bool active = false;         // acting this frame (selecting, carving)
  bool warning = false;        // a place something is wrong (a sketch's surface crossing itself): red
};

}  // namespace airclay
