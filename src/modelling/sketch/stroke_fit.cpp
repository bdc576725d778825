#include "modelling/sketch/stroke_fit.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>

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

// Finite, and within a thousand kilometres: a drawing's cells and lengths stay well inside a double's
// and an index's range.
void check_finite(const std::vector<glm::dvec3>& points) {
  for (const glm::dvec3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError("a stroke point is not a finite number");
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxStrokeCoordinate)
      throw InputError("a stroke point is more than 1000 km from the origin");
  }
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
  // A stroke is drawn within reach: one asking for more samples than 200 m of it is corrupt, said
  // before anything is allocated for it (a 1e9 mm stroke ran 13 s to bad_alloc).
  if (!(length / spacing <= kMaxStrokeSamples))
    throw InputError("a stroke " + std::to_string(std::llround(length / 1000)) + " m long would take more than " +
                     std::to_string(kMaxStrokeSamples) + " samples (strokes are drawn within reach)");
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
  // Evenly resampled: the samples' parameters are evenly spaced too (chord length). Each sample
  // touches four control points, so the normal equations are banded (seven diagonals): assembled and
  // solved in O(samples + control points) a round, where the dense m x n system took O(m n^2) time
  // and m n memory (a 400 m stroke asked for 800 MB).
  struct Row {
    int first;
    double w[4];
  };
  std::vector<Row> rows(std::size_t(m), Row{});
  for (int n = 4;; n = std::min(2 * n, options.max_control_points)) {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(std::size_t(16 * m + 9 * n));
    for (int i = 0; i < m; ++i) {
      Row& r = rows[std::size_t(i)];
      r.first = basis(n, m > 1 ? double(i) / (m - 1) : 0.0, r.w);
      for (int a = 0; a < 4; ++a) {
        rhs.row(r.first + a) += r.w[a] * p.row(i);
        for (int b = 0; b < 4; ++b) entries.emplace_back(r.first + a, r.first + b, r.w[a] * r.w[b]);
      }
    }
    // The penalty: lambda |D c|^2 with D's rows the second differences (1, -2, 1).
    const double lambda = options.smoothing * double(m) / n, second[3] = {1, -2, 1};
    for (int r = 0; r + 2 < n; ++r)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) entries.emplace_back(r + a, r + b, lambda * second[a] * second[b]);
    Eigen::SparseMatrix<double> normal(n, n);
    normal.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success) throw InputError("a stroke could not be fitted (its samples are degenerate)");
    const Eigen::MatrixXd c = solver.solve(rhs);
    std::vector<glm::dvec3> control(std::size_t(n), glm::dvec3(0.0));
    for (int j = 0; j < n; ++j) control[std::size_t(j)] = {c(j, 0), c(j, 1), c(j, 2)};
    double worst = 0, squares = 0;
    for (int i = 0; i < m; ++i) {
      const Row& r = rows[std::size_t(i)];
      glm::dvec3 on(0.0);
      for (int a = 0; a < 4; ++a) on += r.w[a] * control[std::size_t(r.first + a)];
      const double d2 = glm::dot(on - samples[std::size_t(i)], on - samples[std::size_t(i)]);
      worst = std::max(worst, d2), squares += d2;
    }
    fit.max_deviation_mm = std::sqrt(worst);
    fit.rms_deviation_mm = std::sqrt(squares / m);
    fit.curve = StrokeCurve(std::move(control));
    // n past m would interpolate noise; the tolerance or the cap ends it.
    if (fit.max_deviation_mm <= options.tolerance_mm || n >= options.max_control_points || n >= m) return fit;
  }
}

}  // namespace airclay
