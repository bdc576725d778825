// The curve network file (design.md's `CURVES`, JSON, millimetres):
//   {"format": "airclay-curves", "version": 1,
//    "nodes": [[x,y,z], ...],                                    (optional)
//    "node_axes": [[x,y,z] | null, ...],                         (optional, with nodes: set by tools)
//    "curves": [{"points": [[x,y,z], ...], "sharp": bool, "nodes": [a, b]}],
//    "strokes": [{"points": [[x,y,z], ...], "sharp": bool}],     (optional, drawn strokes)
//    "symmetry": {"point": [x,y,z], "normal": [x,y,z]},          (optional)
//    "holes": [[curve, ...] | {"near": [x,y,z]}],                 (optional)
//    "hole_loops": [{"points": [[x,y,z], ...]}],                  (optional, the hole tool)
//    "skins": [{"from": [x,y,z], "to": [x,y,z], "guide": [[x,y,z], ...], "bulge": 1}],  (optional)
//    "flipped": false,                                           (optional, the surface's sides swapped)
//    "snap_mm": 8, "fit_tolerance_mm": 1}                        (optional, the strokes' snapping and fit)
// "curves" are taken as they are: with "nodes" they end at those nodes, without, their ends join
// nodes within snap_mm. "strokes" are then drawn in order through the sketching tool (fitted,
// snapped, crossings joined, mirrored by the symmetry plane). A hole is the set of curves around the
// face left open, or the face whose corners' centroid is nearest a point. Then the hole tool cuts
// each loop into the face under it, and skinning joins the loops (faces or holes) nearest "from"
// and "to" by a tube, along the guide if there is one. Writing gives nodes, curves
// with their nodes, holes as curve sets and the symmetry: read back, the same network.
#pragma once

#include <filesystem>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_editing.hpp"

namespace airclay {

// Throws InputError with the file and the place for anything malformed.
CurveNetwork read_curve_network(const std::filesystem::path& path, SketchOptions options = {});
CurveNetwork parse_curve_network(const std::string& text, const std::string& where, SketchOptions options = {});

// The file's curves and strokes as drawn strokes, in order (for drawing a file in the application).
struct DrawnStroke {
  std::vector<glm::dvec3> points;
  bool sharp = false;
};
std::vector<DrawnStroke> read_drawn_strokes(const std::filesystem::path& path);

std::string curve_network_json(const CurveNetwork& network);
void write_curve_network(const CurveNetwork& network, const std::filesystem::path& path);  // atomically

}  // namespace airclay
