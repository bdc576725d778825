// The modelling tools on a curve network (thesis section 2.3, figure 2.19): hole creation (a loop
// drawn on the surface opens a hole in the face under it) and skinning (a tube between two loops,
// such as a vase's handle between two holes or a tower rising from a hole to a drawn ring).
#pragma once

#include <optional>
#include <vector>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/network_faces.hpp"

namespace airclay {

// The face (or hole, with `holes_too`) whose corners' centroid is nearest p. Throws InputError for a
// network without.
NetworkFace cycle_near(const CurveNetwork& network, const glm::dvec3& p, bool holes_too = true);

// The centroid of a face's (or hole's) corners: where cycle_near finds it again.
glm::dvec3 cycle_centre(const CurveNetwork& network, const NetworkFace& cycle);

// The face or hole a ray points at (a click for skinning): of the loops whose corners' centroid lies
// in front of the origin, the one the ray passes nearest for its size (the distance over the
// corners' mean distance from their centroid), if under 1. A hole is found by clicking into it, a
// face by clicking near its middle. None when the ray passes no loop's middle.
std::optional<NetworkFace> cycle_along_ray(const CurveNetwork& network, const glm::dvec3& origin, const glm::dvec3& direction);

// The stroke (closed) is fitted and laid onto the surface; it must lie inside one face. It is cut
// into as many arcs as the face has corners, each node joined to its corner by a bridge curve on
// the surface (the ring between loop and border becomes quads), and the loop's inside becomes a
// hole. Returns the loop's curves. Throws InputError for an open stroke, a stroke off the
// surface or across a face's border. `surface`: the network's surface when the caller holds one (the
// window's tool), else one is made at level 2 to lay the loop on.
std::vector<int> cut_hole(CurveNetwork& network, const std::vector<glm::dvec3>& stroke, const SketchOptions& options = {},
                          const SketchSurface* surface = nullptr);

struct SkinOptions {
  double bulge = 1.0;              // how far the tube leaves each loop along its normal, per loop distance
  std::vector<glm::dvec3> guide;   // optional: a drawn path from near the first loop to near the second
  double spacing_mm = 2.0;
};

// Curves from every node of loop a to a node of loop b (both must have as many), matched so the
// tube does not twist; each leaves a loop along the loop's normal (the side its face looked out of)
// and, with a guide, follows it. Returns the new curves. Throws InputError for loops with different
// numbers of nodes, or a loop given twice.
std::vector<int> skin_loops(CurveNetwork& network, const NetworkFace& a, const NetworkFace& b, const SkinOptions& options = {});

}  // namespace airclay
