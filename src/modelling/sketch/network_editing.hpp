// Strokes into the curve network (thesis section 2.3, Interactive Surface Sketching): a stroke is
// fitted by a smoothing spline, its ends snap to nearby nodes (which move to the mean of the ends
// that met there) or curves, its crossings with curves become nodes, and a stroke drawn along a curve from one point of it to another redraws that part
// (oversketching). With a symmetry plane set, each stroke is added mirrored too.
#pragma once

#include <vector>

#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/stroke_fit.hpp"

namespace airclay {

struct SketchOptions {
  double snap_mm = 8;             // ends and crossings closer than this join
  double curve_spacing_mm = 2;    // the stored polylines' point spacing
  StrokeFitOptions fit;
};

struct StrokeEdit {
  // Curves the network gained (the stroke's pieces, and its mirror's, less those joined where it
  // settled free nodes): the pieces' indices do not outlive that.
  int added = 0;
  int redrawn = -1;  // the curve an oversketch changed, or -1
};

// A stroke that closes on itself: its ends within `snap_mm`, and at least four times that long.
bool is_closed_stroke(const std::vector<glm::dvec3>& points, double snap_mm);

// Throws InputError for a stroke with fewer than two distinct points or non-finite ones.
StrokeEdit add_stroke(CurveNetwork& network, const std::vector<glm::dvec3>& stroke, bool sharp,
                      const SketchOptions& options = {});

// Adds a curve given exactly (a saved network's): its ends join nodes within `snap_mm`, nothing
// else is changed. Returns the curve.
int add_exact_curve(CurveNetwork& network, std::vector<glm::dvec3> points, bool sharp, double snap_mm);

// Deletes the curve; a node left between just two curves that run on into each other is dissolved,
// joining them (the curve crossing there is gone); corners stay.
void delete_curve(CurveNetwork& network, int curve);

}  // namespace airclay
