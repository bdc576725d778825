#include "input/pen/axis_carry.hpp"

#include <glm/gtc/quaternion.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

using Matrix23 = Eigen::Matrix<double, 2, 3>;
using Matrix25 = Eigen::Matrix<double, 2, 5>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

// The body-frame turn the gyroscope measured from `from` to `to`, put in the world by the orientation
// at `from`: what carries a world vector seen then to then.
glm::dquat world_turn(const glm::dquat& from_orientation, const glm::dquat& from_gyro, const glm::dquat& to_gyro) {
  return from_orientation * (glm::inverse(from_gyro) * to_gyro) * glm::inverse(from_orientation);
}

// The angle by which an orientation error misplaces a turn that carried axis `from` to `to`. Each
// frame's orientation is turned onto its seen axis, so what is left of its error is mostly its roll
// about the pen, and a roll error moves a carried axis only by the part of the turn that swings the
// pen (a turn about the pen itself moves none); the rest of the error (the seen axis's own, a pair's
// in depth) misplaces the whole turn, by a smaller share. On the rig's rolling, pivoting pen (12 runs,
// seeds 1-4 at 45-65 cm): the whole turn's angle gave LEDs 3-4 1.74x four on average, worst 2.38x;
// the swing alone 1.66x / 2.00x but LEDs 1-2 1.27x -> 1.37x; the swing and 0.3 of the whole 1.58x /
// 1.97x with LEDs 1-2 1.26x (0.15: 1.61x / 1.97x, 0.5: 1.61x / 2.02x). On seeds 5-8, not tuned on:
// LEDs 3-4 1.79x / 2.37x -> 1.53x / 1.88x, LEDs 1-2 1.30x / 1.62x -> 1.22x / 1.42x.
double misplacing_turn(const glm::dvec3& from, const glm::dvec3& to, const glm::dquat& turn) {
  constexpr double kWholeTurnShare = 0.3;
  return std::hypot(std::acos(std::clamp(glm::dot(from, to), -1.0, 1.0)), kWholeTurnShare * glm::angle(turn));
}

Eigen::Matrix3d eigen(const glm::dmat3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[c][r];
  return out;
}

Eigen::Vector3d eigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

glm::dvec3 any_perpendicular(const glm::dvec3& a) {
  const glm::dvec3 other = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(a, other));
}

// How a leftover bias b (body frame) moves an axis along a0, in the plane across it (rows e1, e2):
// the turn gains a spurious world rotation J b over the carry, which moves the axis by (J b) x a0.
Matrix23 bias_effect(const Matrix23& plane, const glm::dvec3& a0, const Eigen::Matrix3d& J) {
  Eigen::Matrix3d minus_cross;  // u -> u x a0
  minus_cross << 0, a0.z, -a0.y, -a0.z, 0, a0.x, a0.y, -a0.x, 0;
  return plane * minus_cross * J;
}

}  // namespace

void AxisCarry::seen(const Seen& s) {
  if (!window_.empty() && s.t <= window_.back().t) window_.clear();  // time ran back: a new recording
  window_.push_back(s);
  // Its orientation turned the least way that puts its pen axis (body z) on the axis seen: a turn the
  // gyroscope measured is then misplaced only by the roll's error, and only as far as the pen swings.
  Seen& added = window_.back();
  const glm::dvec3 body_axis = added.orientation * glm::dvec3(0, 0, 1), across = glm::cross(body_axis, added.axis);
  if (const double sine = glm::length(across); sine > 1e-12)
    added.orientation = glm::normalize(glm::angleAxis(std::atan2(sine, glm::dot(body_axis, added.axis)), across / sine) *
                                       added.orientation);
  std::erase_if(window_, [&](const Seen& w) { return w.t < s.t - (w.leds >= 3 ? anchor_seconds : window_seconds); });
}

std::optional<AxisCarry::Carried> AxisCarry::carried(double t, const glm::dquat& orientation, const glm::dquat& gyro,
                                                     double bias_sigma, double gyro_noise, double orientation_sigma,
                                                     double sample_seconds) const {
  if (window_.empty() || t - window_.back().t > max_age || t < window_.back().t) return std::nullopt;
  const Seen& last = window_.back();
  const std::size_t n = window_.size();
  // Every axis turned to the last frame's time. Its variance here: its own and its turn's (put in the
  // world by an orientation `orientation_sigma` off).
  std::vector<glm::dvec3> carried(n);
  std::vector<double> variance(n);
  glm::dvec3 mean(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dquat turn = world_turn(window_[i].orientation, window_[i].gyro, last.gyro);
    carried[i] = glm::normalize(turn * window_[i].axis);
    variance[i] = window_[i].variance + std::pow(orientation_sigma * misplacing_turn(window_[i].axis, carried[i], turn), 2);
    mean += carried[i] / variance[i];
  }
  const glm::dvec3 a0 = glm::normalize(mean), e1 = any_perpendicular(a0), e2 = glm::cross(a0, e1);
  Matrix23 plane;
  plane << e1.x, e1.y, e1.z, e2.x, e2.y, e2.z;
  // The spurious world rotation of carrying axis i to the last frame, per unit of bias: the
  // orientations along the way (trapezoids between frames) times the time.
  std::vector<Eigen::Matrix3d> R(n), J(n, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < n; ++i) R[i] = eigen(glm::mat3_cast(window_[i].orientation));
  for (std::size_t i = n - 1; i-- > 0;) J[i] = J[i + 1] + (R[i] + R[i + 1]) * (0.5 * (window_[i + 1].t - window_[i].t));
  // x_i = p + B_i b: unknowns p (the axis at the last frame, in the plane) and b, with the prior
  // b ~ N(0, bias_sigma^2). The pairs' variances widened by `pair_scale`.
  std::vector<Matrix25> rows(n);
  std::vector<Eigen::Vector2d> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    rows[i] << Eigen::Matrix2d::Identity(), bias_effect(plane, a0, J[i]);
    x[i] = plane * eigen(carried[i]);
  }
  struct Fit {
    Vector5 fit;
    Matrix5 covariance;
    double chi2_anchors = 0, chi2_pairs = 0;
    std::size_t pairs = 0;
  };
  auto solve = [&](double pair_scale) {
    Matrix5 normal = Matrix5::Zero();
    Vector5 rhs = Vector5::Zero();
    auto weight = [&](std::size_t i) { return 1.0 / (variance[i] * (window_[i].leds >= 3 ? 1.0 : pair_scale)); };
    for (std::size_t i = 0; i < n; ++i) {
      normal += rows[i].transpose() * rows[i] * weight(i);
      rhs += rows[i].transpose() * x[i] * weight(i);
    }
    normal.block<3, 3>(2, 2) += Eigen::Matrix3d::Identity() / (bias_sigma * bias_sigma);
    const Eigen::LDLT<Matrix5> solver(normal);
    Fit f{solver.solve(rhs), solver.solve(Matrix5::Identity())};
    for (std::size_t i = 0; i < n; ++i) {
      const double chi2 = (x[i] - rows[i] * f.fit).squaredNorm() * weight(i);
      if (window_[i].leds >= 3) f.chi2_anchors += chi2;
      else f.chi2_pairs += chi2, ++f.pairs;
    }
    return f;
  };
  // A pair's axis is noisier than its LEDs' noise says (their blobs' shapes, measured 2-3x on the
  // rig): how much, from the pairs' own scatter about a first fit; then fitted again with that.
  Fit f = solve(1.0);
  Carried out;
  if (f.pairs >= 6) {
    out.noise_scale = std::max(1.0, f.chi2_pairs / double(2 * f.pairs));
    f = solve(out.noise_scale);
  }
  const Vector5& fit = f.fit;
  Matrix5 covariance = f.covariance;
  // A fit worse than its variances say (an orientation error in a turn) widens them all.
  if (n >= 6) covariance *= std::max(1.0, (f.chi2_anchors + f.chi2_pairs) / double(2 * n - 2));
  // On from the last frame: the gyroscope's turn, less the spurious rotation of the bias over it.
  const double tau = t - last.t;
  const Eigen::Vector3d bias = fit.tail<3>();
  const Eigen::Matrix3d forward = (R.back() + eigen(glm::mat3_cast(orientation))) * (0.5 * tau);
  const Eigen::Vector3d spurious = forward * bias;
  const glm::dquat turn = world_turn(last.orientation, last.gyro, gyro);
  const glm::dvec3 at_last = glm::normalize(a0 + fit(0) * e1 + fit(1) * e2);
  glm::dvec3 axis = turn * at_last;
  const double swing_on = misplacing_turn(at_last, axis, turn);
  if (const double angle = spurious.norm(); angle > 0)
    axis = glm::angleAxis(-angle, glm::dvec3(spurious.x(), spurious.y(), spurious.z()) / angle) * axis;
  out.axis = glm::normalize(axis);
  out.bias = {bias.x(), bias.y(), bias.z()};
  // Its variance: the fit's at the end of the carry, the gyroscope's random walk, and the turn's.
  Matrix25 G;
  G << Eigen::Matrix2d::Identity(), -bias_effect(plane, a0, forward);
  const Eigen::Matrix2d in_plane = G * covariance * G.transpose() +
                                   (gyro_noise * gyro_noise * tau * sample_seconds + std::pow(orientation_sigma * swing_on, 2)) *
                                       Eigen::Matrix2d::Identity();
  out.variance = 0.5 * in_plane.trace();
  // In the world, turned on with the axis (the plane is across a0 at the last frame).
  const Eigen::Matrix<double, 3, 2> across = eigen(glm::mat3_cast(turn)) * plane.transpose();
  const Eigen::Matrix3d world = across * in_plane * across.transpose();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.covariance[c][r] = world(r, c);
  return out;
}

}  // namespace airclay
