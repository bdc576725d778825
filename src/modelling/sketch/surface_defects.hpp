// What is wrong with a sketch's surface, so that no broken result passes for a good one: a network
// face of fewer than three sides, a surface face without area, the surface crossing itself, a curve
// missed by more than the tolerance. Each with where it is, for a message and for the window to mark.
#pragma once

#include <string>
#include <vector>

#include "modelling/sketch/network_surface.hpp"

namespace airclay {

struct SurfaceDefect {
  std::string what;  // "crosses itself", ...: says what, the caller adds where
  glm::dvec3 where{0.0};
};

// The surface's curve tolerance: the interpolation is fitted, not exact (docs/sketching.md).
inline constexpr double kSurfaceCurveToleranceMm = 2.0;

// None: a surface to trust. Worst first: 2-sided faces, faces without area, crossings, curves missed.
std::vector<SurfaceDefect> surface_defects(const CurveNetwork& network, const SketchSurface& surface,
                                           double tolerance_mm = kSurfaceCurveToleranceMm);

// One line: the first defect with its place, and how many more there are.
std::string describe_defects(const std::vector<SurfaceDefect>& defects);

}  // namespace airclay
