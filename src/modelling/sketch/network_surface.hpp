// The smooth surface of a curve network (thesis section 2.3): each face of the polyline mesh is
// triquadrified (cut by chords into quads and at most one triangle, triquadrify.hpp; each quad a
// grid, each triangle three quads around a centre), the base mesh interpolating the curves is
// filled by discrete bilinearly blended Coons patches and, by default, relaxed by the steady state
// of surface diffusion flow (the bi-Laplacian of the free vertices minimised with the curve vertices
// fixed; across a smooth curve the energy couples both sides, a sharp curve or a border cuts it).
// OpenSubdiv's Catmull-Clark then refines it with the sharp curves as infinitely sharp creases. To
// interpolate the curves, not just approximate them, the control points are fitted by progressive
// iterative approximation so that the limit surface passes through the base mesh, and again through
// the curve vertices one level before the last; the output lies on the limit surface. The curves
// are then met within a measured error (a few tenths of a millimetre on the assets at level 3).
#pragma once

#include <map>
#include <vector>

#include "core/mesh.hpp"
#include "modelling/sketch/curve_network.hpp"
#include "modelling/sketch/network_faces.hpp"

namespace airclay {

enum class SurfaceSmoother { Coons, Diffusion };

struct SurfaceOptions {
  int levels = 3;        // Catmull-Clark steps, 0 ... 6
  int segments = 4;      // base-mesh edges along every curve (even, >= 2)
  SurfaceSmoother smoother = SurfaceSmoother::Diffusion;
};
inline constexpr int kMaxSurfaceLevels = 6;

struct SketchSurface {
  NetworkFaces faces;
  Mesh base;
  Mesh surface;
  std::size_t crease_edges = 0;            // surface edges on sharp curves
  struct CurveEdge {
    int a, b, curve;                       // surface vertices, network curve
  };
  std::vector<CurveEdge> curve_edges;      // the surface's edges along the curves
  std::vector<int> face_of;                // per surface face: the network face it lies in
  double max_interpolation_error_mm = 0;   // of the curves' points from the surface's curve edges
  glm::dvec3 worst_interpolated_point{0.0};  // the curve point that is that far
  double rms_interpolation_error_mm = 0;
};

// Throws InputError for bad options, a network without faces, or faces that do not make a manifold
// (a curve bordering three faces, or walked twice in one direction, or a face through a node twice).
SketchSurface surface_network(const CurveNetwork& network, const SurfaceOptions& options = {});

// The surface kept up to date through a network's changes: the base mesh of a face is rebuilt only
// when its curves (points, direction, sharp marks) are new or a neighbour's are; the other faces keep
// their relaxed points and their fitted control points (at the base and one level before the last)
// and hold still while the rebuilt ones relax and fit, so away from a change the surface stays as it
// was. The refinement itself runs over the whole mesh (cheap next to the fits: docs/sketching.md).
class SurfaceBuilder {
 public:
  SketchSurface update(const CurveNetwork& network, const SurfaceOptions& options = {});
  std::size_t faces_rebuilt() const { return faces_rebuilt_; }  // by the last update

 private:
  // By a face's signature: its own base points as relaxed, and as fitted control points.
  struct FaceCache {
    std::vector<glm::dvec3> relaxed, control;
  };
  std::map<std::uint64_t, FaceCache> faces_;
  // A curve vertex's (curve hash, mm along) fitted control point at the base and one level before
  // the last.
  std::map<std::pair<std::uint64_t, double>, glm::dvec3> curve_control_, level_control_;
  int segments_ = -1, levels_ = -1;
  SurfaceSmoother smoother_ = SurfaceSmoother::Diffusion;
  std::size_t faces_rebuilt_ = 0;
};

}  // namespace airclay
