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

// The defaults are what `airclay pen-tune` found on the synthetic rig's recordings (config/airclay.json
// "pen": "kalman" holds the tuned values the application and `airclay track` use).
struct PenKalmanOptions {
  // mm/s^2 (Q): how fast the hand may change its velocity unseen - on the cameras alone.
  double acceleration_sigma = 340.0;
  // mm/s^2 (Q) with the sensor unit's acceleration as control input: its noise and what an orientation
  // error leaks of gravity; much smaller than the hand's own, which is the point of the fusion.
  double sensor_acceleration_sigma = 42.0;
  glm::dvec3 measurement_sigma{0.011, 0.014, 0.051};  // mm per camera axis (R): x, y, depth
  double bias_sigma = 80.0;        // mm/s^2 per sqrt(s): how fast the acceleration bias may wander
  double initial_bias_sigma = 200.0;  // mm/s^2
  // While the sensor unit says the pen stands still (StillDetector): the acceleration's Q, and the
  // zero-velocity update's sigma.
  double still_acceleration_sigma = 0.05;  // mm/s^2
  double still_velocity_sigma = 0.05;      // mm/s
};

class PenKalman {
 public:
  explicit PenKalman(PenKalmanOptions options = {}) : options_(options) {}

  // The camera's tip (mm, cameras' frame) at time t (s): predict to t, correct. Returns the
  // innovation's negative log-likelihood, nu^T S^-1 nu + log det S (0 for the first, which starts the
  // filter): summed over a recording, what offline tuning of Q and R minimises.
  double measure_position(double t, const glm::dvec3& tip);
  // The pen's acceleration (mm/s^2, cameras' frame, gravity removed) at time t: predict to t with it.
  void measure_acceleration(double t, const glm::dvec3& acceleration);
  // The sensor unit says the pen stands still at time t: predict to t, then a zero-velocity update.
  // Until the next acceleration the model is the still one (Q from still_acceleration_sigma).
  void measure_still(double t);

  bool started() const { return started_; }
  glm::dvec3 position() const { return {x_[0], x_[1], x_[2]}; }
  glm::dvec3 velocity() const { return {x_[3], x_[4], x_[5]}; }
  // The position predicted for time t (no update): what a renderer between samples shows.
  glm::dvec3 position_at(double t) const;
  // Forget everything (the pen left the view): the next position starts the filter again.
  void reset() { started_ = false; }

 private:
  // What drives the model between measurements: nothing known (the cameras alone), the sensor's
  // acceleration as control input, or a pen standing still.
  enum class Motion { Unsensed, Sensed, Still };
  void predict(double t, const Eigen::Vector3d& acceleration, Motion motion);

  PenKalmanOptions options_;
  Eigen::Matrix<double, 9, 1> x_ = Eigen::Matrix<double, 9, 1>::Zero();  // p, v, b
  Eigen::Matrix<double, 9, 9> p_ = Eigen::Matrix<double, 9, 9>::Identity();
  Eigen::Vector3d acceleration_ = Eigen::Vector3d::Zero();  // the last sensor acceleration, held
  Motion motion_ = Motion::Unsensed;
  double t_ = 0;
  bool started_ = false;
};

}  // namespace airclay
