// The Kalman filter of the thesis (section 2.3.1, equations 2.1-2.4) on the pen: state
// x = (position, velocity, acceleration bias, orientation error), a constant-velocity model driven by
// white-noise acceleration (process noise Q from `acceleration_sigma`), the camera's tip estimate as
// the measurement z = H x + v (R per axis: stereo depth is noisier than the image plane). Sources arrive
// asynchronously, each with its time: the filter predicts to that time, then corrects. The sensor
// unit's acceleration (gravity removed, rotated into the cameras' frame by the orientation filter)
// enters as the control input B (u - b) between camera frames, which keeps the estimate moving with the
// pen while the cameras are slower; b, estimated from the camera positions, absorbs an accelerometer's
// bias and what is left of the orientation's gravity leak (0.004 rad leak 40 mm/s^2: without b the fused
// position drifted by 4 mm on a pen held still, measured).
//
// The orientation is in the state as an error (an indirect, feed-forward Kalman filter: the
// complementary orientation filter is the nominal, the state holds the small rotation theta, cameras'
// frame, that takes it to the truth). theta turns the specific force the acceleration was made from
// (a = u - b + theta x s), so the camera positions see it during a stroke, where the accelerometer's
// gravity is no use; and the cameras' pen axis (three or more LEDs) measures it directly, across the
// pen. What the orientation filter turns itself by (toward gravity and north) is taken off theta.
#pragma once

#include <Eigen/Dense>

#include <limits>
#include <optional>

#include "core/math.hpp"

namespace airclay {

// The defaults are what `airclay pen-tune` found on the synthetic rig's recordings (config/airclay.json
// "pen": "kalman" holds the tuned values the application and `airclay track` use).
struct PenKalmanOptions {
  // mm/s^2 (Q): how fast the hand may change its velocity unseen - on the cameras alone.
  double acceleration_sigma = 286.0;
  // mm/s^2 (Q) with the sensor unit's acceleration as control input: its noise and what an orientation
  // error leaks of gravity; much smaller than the hand's own, which is the point of the fusion.
  double sensor_acceleration_sigma = 8.8;
  glm::dvec3 measurement_sigma{0.011, 0.015, 0.049};  // mm per camera axis (R): x, y, depth
  double bias_sigma = 28.0;        // mm/s^2 per sqrt(s): how fast the acceleration bias may wander
  double initial_bias_sigma = 200.0;  // mm/s^2
  // rad per sqrt(s): how fast the orientation filter's error wanders (its gyroscope's noise and the
  // bias it has not found), and how far off it may be when the filter starts (rad).
  double orientation_sigma = 2.4e-3;
  double initial_orientation_sigma = 0.02;
  // rad per sample: how far gravity and north's orientation (accelerometer and magnetometer, one
  // sensor sample) is from the truth while the pen is quiet; divided by the orientation filter's trust.
  double gravity_north_sigma = 5e-3;
  // rad: the cameras' axis is trusted no better than this (its LEDs' noise over their spread says less;
  // blob shapes and the sensor's mounting on the pen add what it does not see).
  double axis_floor_sigma = 0.5e-3;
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
  // The same with what the cameras' exposures add: two cameras exposing apart see a moving tip at
  // two times, and the tracker aligns them to the pair's time with the velocity it assumed; the tip is
  // then off by skew (v - assumed_velocity) for the pen's true velocity v, which the state holds
  // (H = [I skew 0 0]). A tip beyond `gate` is not taken (the filter only predicts to t): nothing is
  // returned, and last_distance2() says how far it was.
  struct Position {
    glm::dvec3 tip{0.0};
    glm::dmat3 skew{0.0};
    glm::dvec3 assumed_velocity{0.0};
  };
  // Beyond the gate: the innovation's squared Mahalanobis distance above `distance2` and its length
  // above `mm` (the filter's own uncertainty is no floor: early in a stroke it is overconfident).
  struct Gate {
    double distance2 = std::numeric_limits<double>::infinity();
    double mm = 0;
  };
  std::optional<double> measure_position(double t, const Position& seen, const Gate& gate);
  double last_distance2() const { return last_distance2_; }
  // The pen's acceleration (mm/s^2, cameras' frame, gravity removed) at time t, and the specific force
  // it was made from (the same frame and unit, gravity in): predict to t with it.
  void measure_acceleration(double t, const glm::dvec3& acceleration, const glm::dvec3& specific_force);
  // The cameras' pen axis at time t (unit, cameras' frame) against the orientation filter's (its body z
  // in the cameras' frame), `variance` rad^2 per direction across the axis: predict to t, correct theta
  // (two of its three components: the roll about the axis is not seen). An axis more than
  // `kMaxAxisOff` from the filter's is not taken (the linearised model would not hold; LEDs told
  // wrongly). Returns whether it was taken.
  bool measure_axis(double t, const glm::dvec3& seen, const glm::dvec3& nominal, double variance);
  // Gravity and north's absolute orientation at time t, as the rotation from the orientation filter's
  // (rotation vector, cameras' frame), `variance` rad^2 per axis: predict to t, correct theta.
  void measure_orientation(double t, const glm::dvec3& difference, double variance);
  // The orientation filter turned itself by `rotation` (rotation vector, cameras' frame): its error
  // changes by as much.
  void turn_nominal(const glm::dvec3& turn);
  static constexpr double kMaxAxisOff = 0.1;  // rad
  static constexpr double kOrientationGate = 3.0;  // innovation sigmas
  // The sensor unit says the pen stands still at time t: predict to t, then a zero-velocity update.
  // Until the next acceleration the model is the still one (Q from still_acceleration_sigma).
  void measure_still(double t);

  bool started() const { return started_; }
  glm::dvec3 position() const { return {x_[0], x_[1], x_[2]}; }
  glm::dvec3 velocity() const { return {x_[3], x_[4], x_[5]}; }
  // theta: the rotation (cameras' frame) from the orientation filter's orientation to the filter's.
  glm::dvec3 orientation_error() const { return {x_[9], x_[10], x_[11]}; }
  // The position predicted for time t (no update): what a renderer between samples shows.
  glm::dvec3 position_at(double t) const;
  // Forget the pen's motion (it left the view): the next position starts the filter again. The
  // orientation's error is the orientation filter's, not the cameras': it is kept, its uncertainty
  // growing, and gravity and north go on measuring it (a pen lost while the orientation filter was
  // 0.2 rad off came back with the fused orientation as far off, and the cameras' axis refused).
  void reset() { started_ = false; }
  // The orientation filter started afresh (a gap in the sensor stream): theta is unknown again.
  void forget_orientation();
  // Whether theta is estimated (since the first camera position).
  bool orientation_started() const { return orientation_started_; }

 private:
  // What drives the model between measurements: nothing known (the cameras alone), the sensor's
  // acceleration as control input, or a pen standing still.
  enum class Motion { Unsensed, Sensed, Still };
  static constexpr int kStates = 12;
  using State = Eigen::Matrix<double, kStates, 1>;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;
  void predict(double t, const Eigen::Vector3d& acceleration, const Eigen::Vector3d& specific_force, Motion motion);
  // A measurement of three consecutive states (from `first`): the Kalman gain and the update.
  void correct_block(int first, const Eigen::Vector3d& innovation, const Eigen::Matrix3d& s_inverse);
  // The hand's acceleration the model takes from a sensor acceleration u and its specific force s.
  Eigen::Vector3d sensed_acceleration(const Eigen::Vector3d& u, const Eigen::Vector3d& s) const;

  PenKalmanOptions options_;
  State x_ = State::Zero();  // p, v, b, theta
  Covariance p_ = Covariance::Identity();
  // The last sensor acceleration and its specific force, held.
  Eigen::Vector3d acceleration_ = Eigen::Vector3d::Zero(), specific_force_ = Eigen::Vector3d::Zero();
  Motion motion_ = Motion::Unsensed;
  double t_ = 0;
  bool started_ = false, orientation_started_ = false;
  double last_distance2_ = 0;
  // While the positions are not started: theta's uncertainty grows to time t.
  void coast_orientation(double t);
};

}  // namespace airclay
