// Strokes to smooth curves (modelling/sketch/stroke_fit): resampling, the P-spline fit within its
// tolerance, denoising of a trembling stroke, bad input.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>
#include <random>

#include "core/error.hpp"
#include "modelling/sketch/stroke_fit.hpp"

namespace airclay {
namespace {

TEST(StrokeFit, ResamplesEvenlyByArcLength) {
  const std::vector<glm::dvec3> l = {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 30, 0}};
  const auto r = resample_stroke(l, 2.0);
  ASSERT_EQ(r.size(), 21u);  // 40 mm in 2 mm steps
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_NEAR(glm::length(r[i] - r[i - 1]), 2.0, 1.5) << i;  // the corner cuts one
  EXPECT_EQ(r.front(), l.front());
  EXPECT_EQ(r.back(), l.back());
}

TEST(StrokeFit, AStraightStrokeNeedsFourControlPointsAndTheEndsAreKept) {
  std::vector<glm::dvec3> line;
  for (int i = 0; i <= 50; ++i) line.push_back({i * 2.0, 0.5 * i, -i});
  const StrokeFit f = fit_stroke(line);
  EXPECT_EQ(f.curve.control_points().size(), 4u);
  EXPECT_LT(f.max_deviation_mm, 1e-6);
  EXPECT_LT(glm::length(f.curve.at(0) - line.front()), 1e-6);
  EXPECT_LT(glm::length(f.curve.at(1) - line.back()), 1e-6);
}

TEST(StrokeFit, ATremblingCircleIsFittedWithinToleranceAndCloserToTheTrueCircleThanItsSamples) {
  // Three quarters of a 50 mm circle drawn in 2 s at 120 Hz with 0.3 mm of 8 Hz tremor and 0.1 mm noise.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<glm::dvec3> drawn;
  const int count = 240;
  for (int i = 0; i < count; ++i) {
    const double t = i / 120.0, a = 1.5 * M_PI * i / (count - 1);
    const glm::dvec3 on(50 * std::cos(a), 50 * std::sin(a), 0);
    drawn.push_back(on + 0.3 * glm::dvec3(std::sin(2 * M_PI * 8 * t), std::cos(2 * M_PI * 8 * t), std::sin(2 * M_PI * 5 * t)) +
                    glm::dvec3(noise(rng), noise(rng), noise(rng)));
  }
  StrokeFitOptions options;
  options.tolerance_mm = 1.0;
  const StrokeFit f = fit_stroke(drawn, options);
  EXPECT_LE(f.max_deviation_mm, 1.0);
  EXPECT_LT(f.curve.control_points().size(), drawn.size() / 8) << "a curve, not the samples again";
  EXPECT_NEAR(f.length_mm, 1.5 * M_PI * 50, 6.0);
  double worst_curve = 0, worst_drawn = 0;
  for (const glm::dvec3& p : f.curve.sample(200)) worst_curve = std::max(worst_curve, std::abs(std::hypot(p.x, p.y) - 50) + std::abs(p.z));
  for (const glm::dvec3& p : drawn) worst_drawn = std::max(worst_drawn, std::abs(std::hypot(p.x, p.y) - 50) + std::abs(p.z));
  std::cout << "trembling circle: " << f.curve.control_points().size() << " control points, max deviation " << f.max_deviation_mm
            << " mm; off the true circle " << worst_curve << " mm (the samples " << worst_drawn << ")\n";
  EXPECT_LT(worst_curve, 0.6 * worst_drawn) << "the fit takes the tremor out";
}

TEST(StrokeFit, TheCurveIsAPartitionOfUnityAndInterpolatesItsEnds) {
  const StrokeCurve c({{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 0}, {6, 1, 2}, {7, 3, 3}});
  EXPECT_EQ(c.at(0), glm::dvec3(0, 0, 0));
  EXPECT_LT(glm::length(c.at(1) - glm::dvec3(7, 3, 3)), 1e-12);
  // A constant shift of every control point shifts every point by it: the weights sum to one.
  std::vector<glm::dvec3> shifted = c.control_points();
  for (auto& p : shifted) p += glm::dvec3(5, -1, 2);
  const StrokeCurve s(shifted);
  for (double u : {0.1, 0.33, 0.5, 0.77, 0.99}) EXPECT_LT(glm::length(s.at(u) - c.at(u) - glm::dvec3(5, -1, 2)), 1e-12) << u;
}

// The fit's banded normal equations against the dense least-squares system they stand for
// (A^T A + lambda D^T D) c = A^T p, built here row by row from the curve's own basis.
TEST(StrokeFit, TheBandedSolveIsTheDenseLeastSquaresSolution) {
  std::vector<glm::dvec3> drawn;
  for (int i = 0; i < 300; ++i) {
    const double a = 2 * M_PI * i / 299;
    drawn.push_back({40 * std::cos(a) + 0.4 * std::sin(9 * a), 40 * std::sin(a), 10 * std::sin(3 * a)});
  }
  StrokeFitOptions options;
  options.tolerance_mm = 0.05;  // several doublings
  const StrokeFit f = fit_stroke(drawn, options);
  const std::vector<glm::dvec3> samples = resample_stroke(drawn, options.spacing_mm);
  const int m = int(samples.size()), n = int(f.curve.control_points().size());
  ASSERT_GT(n, 16);
  // Column j of A: the curve through the unit control point j, at each sample's parameter.
  Eigen::MatrixXd a(m, n), p(m, 3);
  for (int j = 0; j < n; ++j) {
    std::vector<glm::dvec3> unit(std::size_t(n), glm::dvec3(0.0));
    unit[std::size_t(j)] = {1, 0, 0};
    const StrokeCurve basis(unit);
    for (int i = 0; i < m; ++i) a(i, j) = basis.at(double(i) / (m - 1)).x;
  }
  for (int i = 0; i < m; ++i) p.row(i) << samples[std::size_t(i)].x, samples[std::size_t(i)].y, samples[std::size_t(i)].z;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n - 2, n);
  for (int r = 0; r + 2 < n; ++r) d(r, r) = 1, d(r, r + 1) = -2, d(r, r + 2) = 1;
  const double lambda = options.smoothing * double(m) / n;
  const Eigen::MatrixXd dense = (a.transpose() * a + lambda * d.transpose() * d).ldlt().solve(a.transpose() * p);
  double worst = 0;
  for (int j = 0; j < n; ++j)
    worst = std::max(worst, glm::length(f.curve.control_points()[std::size_t(j)] - glm::dvec3(dense(j, 0), dense(j, 1), dense(j, 2))));
  EXPECT_LT(worst, 1e-8) << n << " control points";
}

// Strokes nobody draws within reach are refused before anything is allocated for them: a spike to 198 m
// (a fuzzed network's, which took minutes and gigabytes) and a point a billion kilometres away.
TEST(StrokeFit, StrokesBeyondReachAreRefused) {
  try {
    fit_stroke({{0, 0, 0}, {0, 0, 198'000}, {0, 0, 1}});
    ADD_FAILURE() << "a 396 m stroke was fitted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("396 m long"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_stroke({{0, 0, 0}, {1e15, 0, 0}}), InputError);
  EXPECT_THROW(fit_stroke({{1e12, 0, 0}, {1e12, 1, 0}}), InputError);
  const StrokeFit long_one = fit_stroke({{0, 0, 0}, {150'000, 0, 0}});  // 150 m: long, but within the bound
  EXPECT_LT(long_one.max_deviation_mm, 1e-6);
}

TEST(StrokeFit, BadStrokesAreRefused) {
  EXPECT_THROW(fit_stroke({}), InputError);
  EXPECT_THROW(fit_stroke({{1, 2, 3}, {1, 2, 3}}), InputError);
  EXPECT_THROW(fit_stroke({{0, 0, 0}, {std::nan(""), 0, 0}}), InputError);
  EXPECT_THROW(StrokeCurve({{0, 0, 0}, {1, 0, 0}}), InputError);
}

}  // namespace
}  // namespace airclay
