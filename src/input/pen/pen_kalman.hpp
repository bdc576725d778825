// The Kalman filter of the thesis (section 2.3.1, equations 2.1-2.4) on the pen tip's position: state
// x = (position, velocity, acceleration bias), a constant-velocity model driven by white-noise
// acceleration (process noise Q from `acceleration_sigma`), the camera's tip estimate as the measurement
// z = H x + v (R per axis: stereo depth is noisier than the image plane). Sources arrive
// asynchronously, each with its time: the filter predicts to that time, then corrects. The sensor
// unit's acceleration (gravity removed, rotated into the cameras' frame by the orientation filter)
// enters as the control input B (u - b) between camera frames, which keeps the estimate moving with the
// pen while the cameras are slower; b, estimated from the camera positions, absorbs what a small error of
// the orientation leaks of gravity (0.004 rad leak 40 mm/s^2: without b the fused position drifted by
// 4 mm on a pen held still, measured).
#pragma once

#include <Eigen/Dense>

#include "core/math.hpp"

namespace airclay {

struct PenKalmanOptions {
  // mm/s^2: how fast the hand may change its velocity beyond what the sensor unit reports (Q). Small,
  // because the sensor's acceleration carries the motion: without it a quick stroke lags.
  double acceleration_sigma = 15.0;
  glm::dvec3 measurement_sigma{0.3, 0.3, 1.0};  // mm per camera axis (R): x, y, depth
  // With the sensor's acceleration as control input the model's uncertainty is smaller (Q scaled).
  double with_acceleration_scale = 0.25;
  double bias_sigma = 20.0;        // mm/s^2 per sqrt(s): how fast the acceleration bias may wander
  double initial_bias_sigma = 200.0;  // mm/s^2
};

class PenKalman {
 public:
  explicit PenKalman(PenKalmanOptions options = {}) : options_(options) {}

  // The camera's tip (mm, cameras' frame) at time t (s): predict to t, correct.
  void measure_position(double t, const glm::dvec3& tip);
  // The pen's acceleration (mm/s^2, cameras' frame, gravity removed) at time t: predict to t with it.
  void measure_acceleration(double t, const glm::dvec3& acceleration);

  bool started() const { return started_; }
  glm::dvec3 position() const { return {x_[0], x_[1], x_[2]}; }
  glm::dvec3 velocity() const { return {x_[3], x_[4], x_[5]}; }
  // The position predicted for time t (no update): what a renderer between samples shows.
  glm::dvec3 position_at(double t) const;
  // Forget everything (the pen left the view): the next position starts the filter again.
  void reset() { started_ = false; }

 private:
  void predict(double t, const Eigen::Vector3d& acceleration, bool with_acceleration);

  PenKalmanOptions options_;
  Eigen::Matrix<double, 9, 1> x_ = Eigen::Matrix<double, 9, 1>::Zero();  // p, v, b
  Eigen::Matrix<double, 9, 9> p_ = Eigen::Matrix<double, 9, 9>::Identity();
  Eigen::Vector3d acceleration_ = Eigen::Vector3d::Zero();  // the last sensor acceleration, held
  bool have_acceleration_ = false;
  double t_ = 0;
  bool started_ = false;
};

}  // namespace airclay
