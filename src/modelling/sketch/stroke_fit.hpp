// A drawn stroke as a smooth curve (issue 8, thesis section 2.3): the pen's tip samples resampled
// evenly by arc length, then approximated by a cubic B-spline (clamped, uniform knots) fitted by
// penalised least squares (Eilers and Marx's P-spline: the squared distances to the samples plus a
// small penalty on the control points' second differences, so noise and tremor do not bend it). The
// control points double until every sample lies within `tolerance_mm` of the curve.
#pragma once

#include <vector>

#include "core/math.hpp"

namespace airclay {

struct StrokeFitOptions {
  double tolerance_mm = 1.0;  // every (resampled) sample within this of the curve
  double spacing_mm = 2.0;    // resampling step
  double smoothing = 1e-3;    // the penalty's weight, relative to the samples per control point
  int max_control_points = 512;
};

class StrokeCurve {
 public:
  StrokeCurve() = default;
  explicit StrokeCurve(std::vector<glm::dvec3> control_points);
  const std::vector<glm::dvec3>& control_points() const { return control_; }
  glm::dvec3 at(double u) const;  // u in [0, 1]: from the stroke's start to its end
  std::vector<glm::dvec3> sample(int count) const;

 private:
  std::vector<glm::dvec3> control_;
};

struct StrokeFit {
  StrokeCurve curve;
  double max_deviation_mm = 0;  // of the resampled samples from the curve
  double rms_deviation_mm = 0;
  double length_mm = 0;         // of the resampled polyline
};

// Evenly spaced points along the polyline through `points` (first and last kept), consecutive
// duplicates dropped. Throws InputError for a non-finite coordinate or one past kMaxStrokeCoordinate,
// or a stroke that would take more than kMaxStrokeSamples samples (200 m at the default spacing: a
// stroke is drawn within reach).
std::vector<glm::dvec3> resample_stroke(const std::vector<glm::dvec3>& points, double spacing_mm);
constexpr int kMaxStrokeSamples = 100'000;
constexpr double kMaxStrokeCoordinate = 1e9;  // mm

// Throws InputError for fewer than two distinct points or a non-finite coordinate.
StrokeFit fit_stroke(const std::vector<glm::dvec3>& points, const StrokeFitOptions& options = {});

}  // namespace airclay
