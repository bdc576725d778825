// Strokes to smooth curves (modelling/sketch/stroke_fit): resampling, the P-spline fit within its
// tolerance, denoising of a trembling stroke, bad input.
#include <gtest/gtest.h>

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

TEST(StrokeFit, BadStrokesAreRefused) {
  EXPECT_THROW(fit_stroke({}), InputError);
  EXPECT_THROW(fit_stroke({{1, 2, 3}, {1, 2, 3}}), InputError);
  EXPECT_THROW(fit_stroke({{0, 0, 0}, {std::nan(""), 0, 0}}), InputError);
  EXPECT_THROW(StrokeCurve({{0, 0, 0}, {1, 0, 0}}), InputError);
}

}  // namespace
}  // namespace airclay
