#include "input/pen/pen_kalman.hpp"

#include <cmath>

namespace airclay {

void PenKalman::predict(double t, const Eigen::Vector3d& u, Motion motion) {
  const double dt = t - t_;
  if (dt <= 0) return;
  t_ = t;
  // x' = A x + B (u - b): position += v dt + (u - b) dt^2 / 2, velocity += (u - b) dt; b stays. Without
  // the sensor (or standing still) there is no u and b does not enter.
  const bool sensed = motion == Motion::Sensed;
  const Eigen::Vector3d a = sensed ? Eigen::Vector3d(u - x_.tail<3>()) : Eigen::Vector3d::Zero();
  x_.segment<3>(0) += x_.segment<3>(3) * dt + 0.5 * a * dt * dt;
  x_.segment<3>(3) += a * dt;
  Eigen::Matrix<double, 9, 9> f = Eigen::Matrix<double, 9, 9>::Identity();
  f.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  if (sensed) {
    f.block<3, 3>(0, 6) = -0.5 * dt * dt * Eigen::Matrix3d::Identity();
    f.block<3, 3>(3, 6) = -dt * Eigen::Matrix3d::Identity();
  }
  // Q of white-noise acceleration: sigma^2 [dt^3/3, dt^2/2; dt^2/2, dt] per axis; b a random walk.
  const double sigma = motion == Motion::Sensed  ? options_.sensor_acceleration_sigma
                       : motion == Motion::Still ? options_.still_acceleration_sigma
                                                 : options_.acceleration_sigma;
  const double s2 = sigma * sigma;
  Eigen::Matrix<double, 9, 9> q = Eigen::Matrix<double, 9, 9>::Zero();
  q.block<3, 3>(0, 0) = s2 * dt * dt * dt / 3 * Eigen::Matrix3d::Identity();
  q.block<3, 3>(0, 3) = q.block<3, 3>(3, 0) = s2 * dt * dt / 2 * Eigen::Matrix3d::Identity();
  q.block<3, 3>(3, 3) = s2 * dt * Eigen::Matrix3d::Identity();
  q.block<3, 3>(6, 6) = std::pow(options_.bias_sigma, 2) * dt * Eigen::Matrix3d::Identity();
  p_ = f * p_ * f.transpose() + q;
}

double PenKalman::measure_position(double t, const glm::dvec3& tip) {
  const Eigen::Vector3d z(tip.x, tip.y, tip.z);
  if (!started_) {
    x_.setZero();
    x_.head<3>() = z;
    p_.setZero();
    for (int k = 0; k < 3; ++k) {
      p_(k, k) = std::pow(options_.measurement_sigma[k], 2);
      p_(k + 3, k + 3) = 1e6;
      p_(k + 6, k + 6) = std::pow(options_.initial_bias_sigma, 2);
    }
    t_ = t;
    started_ = true;
    motion_ = Motion::Unsensed;
    return 0;
  }
  predict(t, acceleration_, motion_);
  // K = P H^T (H P H^T + R)^-1 with H = [I 0 0].
  Eigen::Matrix3d s = p_.block<3, 3>(0, 0);
  for (int k = 0; k < 3; ++k) s(k, k) += std::pow(options_.measurement_sigma[k], 2);
  const Eigen::Matrix3d s_inverse = s.inverse();
  const Eigen::Vector3d innovation = z - x_.head<3>();
  const Eigen::Matrix<double, 9, 3> gain = p_.block<9, 3>(0, 0) * s_inverse;
  x_ += gain * innovation;
  p_ -= gain * p_.block<3, 9>(0, 0);
  return innovation.dot(s_inverse * innovation) + std::log(s.determinant());
}

void PenKalman::measure_acceleration(double t, const glm::dvec3& acceleration) {
  if (!started_) return;
  const Eigen::Vector3d a(acceleration.x, acceleration.y, acceleration.z);
  // Samples of a continuous acceleration: over the interval since the last one, their mean (a held
  // sample put a square's corner, an impulse, half a sample late: a millimetre at 240 mm/s, measured).
  predict(t, motion_ == Motion::Sensed ? Eigen::Vector3d(0.5 * (acceleration_ + a)) : a,
          motion_ == Motion::Unsensed ? Motion::Sensed : motion_);
  acceleration_ = a;
  motion_ = Motion::Sensed;
}

void PenKalman::measure_still(double t) {
  if (!started_) return;
  predict(t, Eigen::Vector3d::Zero(), Motion::Still);
  motion_ = Motion::Still;
  acceleration_.setZero();
  // z = v = 0 with R = still_velocity_sigma^2: H = [0 I 0].
  Eigen::Matrix3d s = p_.block<3, 3>(3, 3);
  for (int k = 0; k < 3; ++k) s(k, k) += std::pow(options_.still_velocity_sigma, 2);
  const Eigen::Matrix<double, 9, 3> gain = p_.block<9, 3>(0, 3) * s.inverse();
  x_ -= gain * x_.segment<3>(3);
  p_ -= gain * p_.block<3, 9>(3, 0);
}

glm::dvec3 PenKalman::position_at(double t) const {
  const double dt = std::max(0.0, t - t_);
  const Eigen::Vector3d a = motion_ == Motion::Sensed ? Eigen::Vector3d(acceleration_ - x_.tail<3>()) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = x_.head<3>() + x_.segment<3>(3) * dt + 0.5 * a * dt * dt;
  return {p[0], p[1], p[2]};
}

}  // namespace airclay
