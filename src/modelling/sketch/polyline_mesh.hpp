// The polyline mesh of the thesis (section 2.3) as a polygon mesh to look at or save: one polygon a
// network face, through the points sampled along its curves, and tubes along the curves to draw
// the network itself.
#pragma once

#include "core/mesh.hpp"
#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_faces.hpp"

namespace airclay {

// `segments` points a curve (the base mesh's), shared by the faces on either side.
Mesh polyline_mesh(const CurveNetwork& network, const std::vector<NetworkFace>& faces, int segments);

// The curves whose sharp mark is `sharp` as open tubes of the given radius (8 sides, a ring at every
// curve point), to draw the network.
Mesh curve_tubes(const CurveNetwork& network, double radius_mm, bool sharp);
// One such tube around a polyline (a stroke under way, a picked curve).
Mesh polyline_tube(const std::vector<glm::dvec3>& points, double radius_mm);
// Tubes around several polylines in one mesh (the loops a skin would join).
Mesh polyline_tubes(const std::vector<std::vector<glm::dvec3>>& lines, double radius_mm);

}  // namespace airclay
