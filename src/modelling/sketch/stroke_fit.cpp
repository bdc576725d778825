#include "modelling/sketch/stroke_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace airclay {
namespace {

// The cubic B-spline basis of n control points on clamped uniform knots at u: the first index and
// its four weights.
int basis(int n, double u, double w[4]) {
  const int spans = n - 3;
  const double x = std::clamp(u, 0.0, 1.0) * spans;
  const int span = std::min(int(x), spans - 1);
  // Knots: 0 (x4), 1..spans-1, spans (x4), in units of the span.
  auto knot = [&](int i) { return double(std::clamp(i - 3, 0, spans)); };
  // Cox-de Boor for degree 3 on the span [knot(span + 3), knot(span + 4)).
  const int k = span + 3;
  double left[4], right[4], n_[4];
  n_[0] = 1;
  for (int j = 1; j <= 3; ++j) {
    left[j] = x - knot(k + 1 - j);
    right[j] = knot(k + j) - x;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double denominator = right[r + 1] + left[j - r];
      const double temp = denominator > 0 ? n_[r] / denominator : 0.0;
      n_[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n_[j] = saved;
  }
  for (int j = 0; j < 4; ++j) w[j] = n_[j];
  return span;  // control points span .. span + 3
}

void check_finite(const std::vector<glm::dvec3>& points) {
  for (const glm::dvec3& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError("a stroke point is not a finite number");
}

}  // namespace

StrokeCurve::StrokeCurve(std::vector<glm::dvec3> control_points) : control_(std::move(control_points)) {
  if (control_.size() < 4) throw InputError("a stroke curve needs at least 4 control points");
}

glm::dvec3 StrokeCurve::at(double u) const {
  double w[4];
  const int first = basis(int(control_.size()), u, w);
  glm::dvec3 p(0.0);
  for (int j = 0; j < 4; ++j) p += w[j] * control_[std::size_t(first + j)];
  return p;
}

std::vector<glm::dvec3> StrokeCurve::sample(int count) const {
  std::vector<glm::dvec3> out;
  for (int i = 0; i < count; ++i) out.push_back(at(count > 1 ? double(i) / (count - 1) : 0.0));
  return out;
}

std::vector<glm::dvec3> resample_stroke(const std::vector<glm::dvec3>& points, double spacing) {
  check_finite(points);
  std::vector<glm::dvec3> distinct;
  for (const glm::dvec3& p : points)
    if (distinct.empty() || glm::length(p - distinct.back()) > 1e-9) distinct.push_back(p);
  if (distinct.size() < 2) return distinct;
  double length = 0;
  for (std::size_t i = 1; i < distinct.size(); ++i) length += glm::length(distinct[i] - distinct[i - 1]);
  // A stroke is drawn within reach: one asking for more samples than a kilometre's is corrupt, said
  // before anything is allocated for it (a 1e9 mm stroke ran 13 s to bad_alloc).
  if (!(length / spacing <= kMaxStrokeSamples))
    throw InputError("a stroke " + std::to_string(std::llround(length)) + " mm long would take more than " +
                     std::to_string(kMaxStrokeSamples) + " samples at " + std::to_string(spacing) + " mm");
  const int steps = std::max(1, int(std::ceil(length / spacing)));
  const double step = length / steps;
  std::vector<glm::dvec3> out{distinct.front()};
  double along = 0;  // arc length at distinct[i]
  std::size_t i = 0;
  for (int s = 1; s < steps; ++s) {
    const double target = s * step;
    while (i + 1 < distinct.size() && along + glm::length(distinct[i + 1] - distinct[i]) < target)
      along += glm::length(distinct[i + 1] - distinct[i]), ++i;
    const double piece = glm::length(distinct[i + 1] - distinct[i]);
    out.push_back(distinct[i] + (distinct[i + 1] - distinct[i]) * ((target - along) / piece));
  }
  out.push_back(distinct.back());
  return out;
}

StrokeFit fit_stroke(const std::vector<glm::dvec3>& points, const StrokeFitOptions& options) {
  const std::vector<glm::dvec3> samples = resample_stroke(points, options.spacing_mm);
  if (samples.size() < 2) throw InputError("a stroke needs at least two distinct points");
  const int m = int(samples.size());
  StrokeFit fit;
  for (int i = 1; i < m; ++i) fit.length_mm += glm::length(samples[std::size_t(i)] - samples[std::size_t(i - 1)]);
  Eigen::MatrixXd p(m, 3);
  for (int i = 0; i < m; ++i) p.row(i) << samples[std::size_t(i)].x, samples[std::size_t(i)].y, samples[std::size_t(i)].z;
  // Evenly resampled: the samples' parameters are evenly spaced too (chord length).
  for (int n = 4;; n = std::min(2 * n, options.max_control_points)) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n);
    for (int i = 0; i < m; ++i) {
      double w[4];
      const int first = basis(n, m > 1 ? double(i) / (m - 1) : 0.0, w);
      for (int j = 0; j < 4; ++j) a(i, first + j) = w[j];
    }
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(std::max(0, n - 2), n);
    for (int r = 0; r + 2 < n; ++r) d(r, r) = 1, d(r, r + 1) = -2, d(r, r + 2) = 1;
    const double lambda = options.smoothing * double(m) / n;
    const Eigen::MatrixXd c = (a.transpose() * a + lambda * d.transpose() * d).ldlt().solve(a.transpose() * p);
    std::vector<glm::dvec3> control(std::size_t(n), glm::dvec3(0.0));
    for (int j = 0; j < n; ++j) control[std::size_t(j)] = {c(j, 0), c(j, 1), c(j, 2)};
    const Eigen::MatrixXd residual = a * c - p;
    fit.max_deviation_mm = residual.rowwise().norm().maxCoeff();
    fit.rms_deviation_mm = std::sqrt(residual.rowwise().squaredNorm().mean());
    fit.curve = StrokeCurve(std::move(control));
    // n past m would interpolate noise; the tolerance or the cap ends it.
    if (fit.max_deviation_mm <= options.tolerance_mm || n >= options.max_control_points || n >= m) return fit;
  }
}

}  // namespace airclay
