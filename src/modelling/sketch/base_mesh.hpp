// The base mesh of a network's surface: quads (and, at a face's reflex corners, triangles) over the
// polyline mesh's faces, triquadrified (triquadrify.hpp), sharing the vertices
// sampled along every curve (so neighbouring patches have no cracks), filled by discrete Coons
// patches and optionally relaxed by surface diffusion (see network_surface.hpp).
#pragma once

#include <vector>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_faces.hpp"

namespace airclay {

struct CurveSamples {
  std::vector<int> vertices;  // segments + 1, from the curve's `from` node to its `to` node
  std::vector<double> along;  // mm along the curve
};

struct BaseMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<int>> faces;  // quads, counter-clockwise seen from outside
  std::vector<char> on_curve;           // the vertex lies on a curve (fixed)
  std::vector<CurveSamples> curves;     // per network curve (empty where no face uses it)
  std::vector<int> face_of_quad;        // the network face each quad fills
  std::vector<std::pair<int, int>> face_vertices;  // per network face: its own vertices, [first, end)
  std::vector<char> keep_spacing;       // the vertex is in a face cut by chords: relaxed along the normal only
};

// Throws InputError when a face has fewer than two sides or `segments` is not even and >= 2.
BaseMesh build_base_mesh(const CurveNetwork& network, const std::vector<NetworkFace>& faces, int segments);

// Moves the free vertices to the minimum of the summed squared umbrella Laplacians (surface
// diffusion's steady state; scale-dependent weights, 1 / edge length on the points as they were). Curve vertices stay; their Laplacians count too except on sharp curves
// and on the border, so smooth curves are crossed smoothly. Only the vertices with `movable` set
// move (all free ones when it is empty).
void relax_base_mesh(BaseMesh& mesh, const CurveNetwork& network, const std::vector<char>& movable = {});

}  // namespace airclay
