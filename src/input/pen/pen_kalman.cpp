#include "input/pen/pen_kalman.hpp"

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Vector3d to_eigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// exp([theta]x): the rotation whose rotation vector is theta.
Eigen::Matrix3d rotation(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  return angle < 1e-300 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

}  // namespace

Eigen::Vector3d PenKalman::sensed_acceleration(const Eigen::Vector3d& u, const Eigen::Vector3d& s) const {
  // The true specific force is exp(theta) s: the acceleration u made from s gains exp(theta) s - s.
  return u - x_.segment<3>(6) + rotation(x_.segment<3>(9)) * s - s;
}

void PenKalman::predict(double t, const Eigen::Vector3d& u, const Eigen::Vector3d& s, Motion motion) {
  const double dt = t - t_;
  if (dt <= 0) return;
  t_ = t;
  // x' = A x + B (u - b + theta x s): position += v dt + a dt^2 / 2, velocity += a dt; b and theta
  // stay. Without the sensor (or standing still) there is no u, and b and theta do not enter.
  const bool sensed = motion == Motion::Sensed;
  const Eigen::Vector3d a = sensed ? sensed_acceleration(u, s) : Eigen::Vector3d::Zero();
  x_.segment<3>(0) += x_.segment<3>(3) * dt + 0.5 * a * dt * dt;
  x_.segment<3>(3) += a * dt;
  Covariance f = Covariance::Identity();
  f.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  if (sensed) {
    // d a / d b = -I, d a / d theta = -[exp(theta) s]x (to first order in the step).
    const Eigen::Matrix3d da_dtheta = -cross_matrix(rotation(x_.segment<3>(9)) * s);
    f.block<3, 3>(0, 6) = -0.5 * dt * dt * Eigen::Matrix3d::Identity();
    f.block<3, 3>(3, 6) = -dt * Eigen::Matrix3d::Identity();
    f.block<3, 3>(0, 9) = 0.5 * dt * dt * da_dtheta;
    f.block<3, 3>(3, 9) = dt * da_dtheta;
  }
  // Q of white-noise acceleration: sigma^2 [dt^3/3, dt^2/2; dt^2/2, dt] per axis; b and theta random walks.
  const double sigma = motion == Motion::Sensed  ? options_.sensor_acceleration_sigma
                       : motion == Motion::Still ? options_.still_acceleration_sigma
                                                 : options_.acceleration_sigma;
  const double s2 = sigma * sigma;
  Covariance q = Covariance::Zero();
  q.block<3, 3>(0, 0) = s2 * dt * dt * dt / 3 * Eigen::Matrix3d::Identity();
  q.block<3, 3>(0, 3) = q.block<3, 3>(3, 0) = s2 * dt * dt / 2 * Eigen::Matrix3d::Identity();
  q.block<3, 3>(3, 3) = s2 * dt * Eigen::Matrix3d::Identity();
  q.block<3, 3>(6, 6) = std::pow(options_.bias_sigma, 2) * dt * Eigen::Matrix3d::Identity();
  q.block<3, 3>(9, 9) = std::pow(options_.orientation_sigma, 2) * dt * Eigen::Matrix3d::Identity();
  p_ = f * p_ * f.transpose() + q;
}

double PenKalman::measure_position(double t, const glm::dvec3& tip) { return *measure_position(t, Position{tip}, Gate{}); }

std::optional<double> PenKalman::measure_position(double t, const Position& seen, const Gate& gate) {
  const Eigen::Vector3d z = to_eigen(seen.tip);
  last_distance2_ = 0;
  if (!started_) {
    // theta as it was kept, or unknown the first time.
    coast_orientation(t);
    const Eigen::Vector3d theta = orientation_started_ ? Eigen::Vector3d(x_.segment<3>(9)) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d p_theta = orientation_started_ ? Eigen::Matrix3d(p_.block<3, 3>(9, 9))
                                                         : std::pow(options_.initial_orientation_sigma, 2) * Eigen::Matrix3d::Identity();
    x_.setZero();
    x_.head<3>() = z;
    x_.segment<3>(9) = theta;
    p_.setZero();
    for (int k = 0; k < 3; ++k) {
      p_(k, k) = std::pow(options_.measurement_sigma[k], 2);
      p_(k + 3, k + 3) = 1e6;
      p_(k + 6, k + 6) = std::pow(options_.initial_bias_sigma, 2);
    }
    p_.block<3, 3>(9, 9) = p_theta;
    t_ = t;
    started_ = orientation_started_ = true;
    motion_ = Motion::Unsensed;
    return 0;
  }
  predict(t, acceleration_, specific_force_, motion_);
  // H = [I skew 0 0].
  Eigen::Matrix3d skew;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) skew(r, c) = seen.skew[c][r];  // glm is column-major
  Eigen::Matrix<double, 3, kStates> h = Eigen::Matrix<double, 3, kStates>::Zero();
  h.block<3, 3>(0, 0).setIdentity();
  h.block<3, 3>(0, 3) = skew;
  const Eigen::Matrix<double, kStates, 3> p_ht = p_ * h.transpose();
  Eigen::Matrix3d s = h * p_ht;
  for (int k = 0; k < 3; ++k) s(k, k) += std::pow(options_.measurement_sigma[k], 2);
  const Eigen::Matrix3d s_inverse = s.inverse();
  const Eigen::Vector3d innovation = z - x_.head<3>() - skew * (x_.segment<3>(3) - to_eigen(seen.assumed_velocity));
  last_distance2_ = innovation.dot(s_inverse * innovation);
  if (!(last_distance2_ <= gate.distance2) && !(innovation.norm() <= gate.mm)) return std::nullopt;
  const Eigen::Matrix<double, kStates, 3> gain = p_ht * s_inverse;
  x_ += gain * innovation;
  p_ -= gain * h * p_;
  return last_distance2_ + std::log(s.determinant());
}

void PenKalman::correct_block(int first, const Eigen::Vector3d& innovation, const Eigen::Matrix3d& s_inverse) {
  // K = P H^T S^-1 with H picking states first..first+2: P's columns there.
  const Eigen::Matrix<double, kStates, 3> gain = p_.block<kStates, 3>(0, first) * s_inverse;
  x_ += gain * innovation;
  p_ -= gain * p_.block<3, kStates>(first, 0);
}

bool PenKalman::measure_axis(double t, const glm::dvec3& seen, const glm::dvec3& nominal, double variance) {
  if (!started_) return false;
  const Eigen::Vector3d z = to_eigen(glm::normalize(seen)), n = to_eigen(glm::normalize(nominal));
  predict(t, acceleration_, specific_force_, motion_);
  // The axis the state predicts: exp(theta) n; a small turn d of it, exp(d) exp(theta) n, moves it by
  // d x predicted. Measured in the plane across it (two unit vectors e1, e2 there): h = -E [p]x d.
  const Eigen::Vector3d predicted = rotation(x_.segment<3>(9)) * n;
  if (std::acos(std::clamp(z.dot(predicted), -1.0, 1.0)) > kMaxAxisOff) return false;
  const Eigen::Vector3d e1 = predicted.unitOrthogonal(), e2 = predicted.cross(e1);
  Eigen::Matrix<double, 2, 3> e;
  e.row(0) = e1.transpose(), e.row(1) = e2.transpose();
  const Eigen::Vector2d innovation = e * z;  // E predicted = 0
  Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
  h.block<2, 3>(0, 9) = -e * cross_matrix(predicted);
  const double r = std::max(variance, options_.axis_floor_sigma * options_.axis_floor_sigma);
  const Eigen::Matrix2d s = h * p_ * h.transpose() + r * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, kStates, 2> gain = p_ * h.transpose() * s.inverse();
  x_ += gain * innovation;
  p_ -= gain * h * p_;
  return true;
}

void PenKalman::forget_orientation() {
  x_.segment<3>(9).setZero();
  p_.block<3, kStates>(9, 0).setZero();
  p_.block<kStates, 3>(0, 9).setZero();
  p_.block<3, 3>(9, 9) = std::pow(options_.initial_orientation_sigma, 2) * Eigen::Matrix3d::Identity();
}

void PenKalman::coast_orientation(double t) {
  if (started_ || !orientation_started_ || t <= t_) return;
  p_.block<3, 3>(9, 9) += std::pow(options_.orientation_sigma, 2) * (t - t_) * Eigen::Matrix3d::Identity();
  t_ = t;
}

void PenKalman::measure_orientation(double t, const glm::dvec3& difference, double variance) {
  if (!orientation_started_) return;
  // Without positions only theta's block means anything; the rest starts afresh with them.
  if (started_) predict(t, acceleration_, specific_force_, motion_);
  else coast_orientation(t);
  // z = theta + v: H = [0 0 0 I]. An innovation far outside S (a push the quiet test missed) counts
  // for less: R grows with it beyond kOrientationGate (Huber's weight), never shut out altogether.
  const Eigen::Vector3d innovation = to_eigen(difference) - x_.segment<3>(9);
  Eigen::Matrix3d s = p_.block<3, 3>(9, 9) + variance * Eigen::Matrix3d::Identity();
  const double distance = std::sqrt(innovation.dot(s.inverse() * innovation));
  if (distance > kOrientationGate) s = p_.block<3, 3>(9, 9) + variance * (distance / kOrientationGate) * Eigen::Matrix3d::Identity();
  correct_block(9, innovation, s.inverse());
}

void PenKalman::turn_nominal(const glm::dvec3& turn) {
  // truth = exp(theta) nominal = exp(theta) exp(-r) (exp(r) nominal).
  if (!orientation_started_) return;
  x_.segment<3>(9) = to_eigen(rotation_vector(rotation_from_vector(orientation_error()) * rotation_from_vector(-turn)));
}

void PenKalman::measure_acceleration(double t, const glm::dvec3& acceleration, const glm::dvec3& specific_force) {
  if (!started_) return;
  const Eigen::Vector3d a = to_eigen(acceleration), s = to_eigen(specific_force);
  // Samples of a continuous acceleration: over the interval since the last one, their mean (a held
  // sample put a square's corner, an impulse, half a sample late: a millimetre at 240 mm/s, measured).
  const bool averaged = motion_ == Motion::Sensed;
  predict(t, averaged ? Eigen::Vector3d(0.5 * (acceleration_ + a)) : a,
          averaged ? Eigen::Vector3d(0.5 * (specific_force_ + s)) : s,
          motion_ == Motion::Unsensed ? Motion::Sensed : motion_);
  acceleration_ = a;
  specific_force_ = s;
  motion_ = Motion::Sensed;
}

void PenKalman::measure_still(double t) {
  if (!started_) return;
  predict(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Motion::Still);
  motion_ = Motion::Still;
  acceleration_.setZero();
  specific_force_.setZero();
  // z = v = 0 with R = still_velocity_sigma^2: H = [0 I 0 0].
  Eigen::Matrix3d s = p_.block<3, 3>(3, 3);
  for (int k = 0; k < 3; ++k) s(k, k) += std::pow(options_.still_velocity_sigma, 2);
  correct_block(3, -x_.segment<3>(3), s.inverse());
}

glm::dvec3 PenKalman::position_at(double t) const {
  const double dt = std::max(0.0, t - t_);
  const Eigen::Vector3d a = motion_ == Motion::Sensed ? sensed_acceleration(acceleration_, specific_force_) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = x_.head<3>() + x_.segment<3>(3) * dt + 0.5 * a * dt * dt;
  return {p[0], p[1], p[2]};
}

}  // namespace airclay
