// Triquadrification (thesis section 2.3): a polyline-mesh face of n sides, non-planar and
// non-convex as drawn, cut by chords between its corners into quads, with one triangle where n is
// odd (more only where no quad fits, as in a dart's reflex corner). The cut is the one whose pieces
// have corner angles nearest a square's and an equilateral triangle's, found by dynamic programming
// over the chords (the polygon seen along its area vector); a chord must stay inside the face and
// every corner of every piece must turn less than 190 degrees (a T-junction is straight), so a
// reflex corner is always cut.
#pragma once

#include <optional>
#include <vector>

#include "core/math.hpp"

namespace airclay {

struct Triquadrified {
  std::vector<std::vector<int>> pieces;  // each its corners' indices, in the face's order
  std::vector<char> reflex;              // per corner of the face: it turns more than 200 degrees
};

// `sides[i]` runs from corner i to corner i + 1 (both included), counter-clockwise seen from
// outside. Consecutive corners of a piece that are not neighbours in the face are joined by a
// chord. Nothing when the face has fewer than three sides, no area to be seen along, or no cut
// whose pieces are all convex; and nothing to cut (more than one piece) when the face is folded
// (its outline strays from its plane by over 0.15 of the square root of its area), or as seen
// crosses itself or lies over one of
// `others` (the network's other nodes): it wraps round a hole.
std::optional<Triquadrified> triquadrify(const std::vector<std::vector<glm::dvec3>>& sides,
                                         const std::vector<glm::dvec3>& others = {});

}  // namespace airclay
