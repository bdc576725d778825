// Coordinates a rounding apart made equal, for a Boolean that the inputs as given leave undecidable.
//
// A model turned by quarter turns in another tool (or by a rotation matrix: cos(pi/2) = 6e-17)
// arrives with faces a rounding off the planes they were built in: its x = 0 face has corners at
// x = 0, 5.6e-17 and 1.1e-16. Against a neighbour at x = 0 the contact is then not coplanar but a
// crossing at an angle of 1e-16, whose points no floating-point construction places consistently.
// Snapping makes such values one: on each axis the coordinates of both meshes are sorted, and every
// run of values within the tolerance (16 eps times the largest coordinate: a few units in the last
// place of the models' size) of its first becomes one value within the tolerance of each member: the
// decimal of the fewest digits there (at most nine: -1, 0, 0.5, 0.3), else the member of the fewest
// mantissa bits. A lone value moves only to such a decimal, so a value a file wrote in full stays as
// it is. The faces are then exactly coplanar and the exact machinery decides the contact.
// Only vertices of faces whose box meets the other mesh's box take part (the rest of each mesh stays
// as given, to the bit). Nothing moves by more than the tolerance; a mesh an edge of which would
// collapse is left as given.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/mesh.hpp"

namespace airclay {

struct RoundingSnap {
  Mesh a, b;
  std::size_t moved = 0;  // coordinates changed, over both meshes
  double tolerance = 0;   // the largest change allowed
};

// The largest move: 16 eps times the largest coordinate of either mesh (0 where not finite).
double rounding_tolerance(const Mesh& a, const Mesh& b);

// Whether two of the points, at distinct places by name, lie within the tolerance of each other in
// every coordinate: the trace of faces a rounding off coplanar (a crossing point 1e-16 from a vertex).
bool points_a_rounding_apart(const std::vector<Vec3>& points, double tolerance);

// nullopt where no coordinate moves (or every one that would belongs to a mesh whose edge would
// collapse: then nothing is gained).
std::optional<RoundingSnap> snap_rounding_apart(const Mesh& a, const Mesh& b);

}  // namespace airclay
