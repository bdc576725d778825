// The pen's orientation from its sensor unit (thesis section 2.3.1): a complementary filter. The
// gyroscope's rates, integrated, follow quick turns but drift with its bias; the accelerometer (gravity,
// when the pen is not accelerating much) and the magnetometer (north) give an absolute but noisy
// orientation. Each update turns the integrated orientation a fraction `gain` of the way toward the
// absolute one, so the drift is pulled back while the gyroscope keeps the short-term motion. The
// turn it takes, integrated, estimates the gyroscope's bias too (the integral term of Mahony's
// filter): without it the orientation sits bias x (1 / gain samples) off, and every milliradian of
// tilt leaks 10 mm/s^2 of gravity into the hand's acceleration.
//
// Frames: the sensor's body frame (as the unit reports) and a world frame with z up, x toward magnetic
// north (projected onto the horizontal), y west. The output maps body vectors to world vectors.
#pragma once

#include <deque>
#include <optional>

#include "core/math.hpp"
#include "input/pen/windowed_spread.hpp"

namespace airclay {

struct InertialSample {
  double t = 0;                       // s
  glm::dvec3 gyro{0.0};               // rad/s, body frame
  glm::dvec3 accel{0.0};              // m/s^2, body frame (specific force: +9.81 up when still)
  glm::dvec3 mag{0.0};                // any unit, body frame
  unsigned buttons = 0;               // the pen's buttons (bit 0 the tip switch, bit 1 the side button)
};

class OrientationFilter {
 public:
  // gain: the share of the way to the absolute orientation each sample; bias_seconds: about how long
  // the bias estimate takes to settle.
  explicit OrientationFilter(double gain = 0.02, double bias_seconds = 5.0) : gain_(gain), bias_seconds_(bias_seconds) {}

  // Gravity is trusted only while the accelerometer is quiet: each world axis's spread over the last
  // `quiet_seconds` under `quiet_accel` (m/s^2). The size of |a| alone does not see a sideways push: a
  // brisk square's half a g sideways is |a| 12 % above g, and it tilted the estimate 3 degrees (500
  // mm/s^2 of false acceleration in the position filter, measured). A hand's tremor (zero mean, 8 Hz)
  // passes; a stroke does not, and the bias-corrected gyroscope carries the orientation through it.
  double quiet_accel = 0.6, quiet_seconds = 0.25;

  // Takes one sample; the first with |a| within 5 % of g sets the orientation from gravity and north
  // alone (until then nothing has started). `still`: the still detector says the pen stands still, so
  // the gyroscope reads its bias alone: the bias is then their running mean (settled in a second,
  // where the integral term takes bias_seconds). `hand`: the sensor unit's acceleration where another
  // source knows it (the cameras), for a time up to history_seconds back: gravity is then taken from the
  // sample of that time, less it (see camera_acceleration.hpp).
  struct HandAcceleration {
    double t = 0;
    glm::dvec3 world{0.0};  // m/s^2, world frame
  };
  void update(const InertialSample& s, bool still = false, const std::optional<HandAcceleration>& hand = std::nullopt);
  double history_seconds = 0.3;
  glm::dquat orientation() const { return q_; }
  glm::dvec3 gyro_bias() const { return bias_; }  // rad/s, body frame
  // The gyroscope alone, integrated since the start (body frame, no correction toward gravity and
  // north) less the bias measured at rest only (gyro_bias_sigma says how well that is known): its
  // leftover bias is then one constant between still spells, which the cameras' axis carry fits. Not
  // less gyro_bias(), whose integral term a pen turning all the time pulls off (-0.025 rad/s per axis
  // for a +0.01 bias on the rig's rolling, pivoting pen, measured) and changes as it goes.
  glm::dquat gyro_integral() const { return gyro_integral_; }
  // How well the bias is known at time t (rad/s per axis): from the last still spell, the spread of
  // the gyroscope's readings over the root of their number, plus 0.1 mrad/s for each second since (it
  // wanders with temperature); 0.02 rad/s (a MEMS gyroscope's turn-on bias) before any still spell.
  double gyro_bias_sigma(double t) const;
  // The gyroscope's noise (rad/s per sample) as the last still spell measured it, 0.005 before one.
  double gyro_noise() const { return gyro_noise_; }
  bool started() const { return started_; }
  // What the last update made of gravity and north: the rotation (world frame, rotation vector, rad)
  // from the gyroscope's orientation to their absolute one, the trust it gave them (0 while the pen
  // accelerates or no absolute orientation could be made, to 1) and the turn it took toward them
  // (the part of its change that is not the gyroscope's). The Kalman filter, which carries this
  // filter's error in its state, takes the first as a measurement of that error and the turn off it.
  struct Correction {
    glm::dvec3 difference{0.0};
    double weight = 0;
    glm::dvec3 turn{0.0};
    bool restarted = false;  // a gap of a second or more: the orientation was set from them afresh
  };
  const Correction& last_correction() const { return correction_; }

  // The orientation gravity and north alone give (nothing when either is too small or they are parallel).
  static std::optional<glm::dquat> absolute(const glm::dvec3& accel, const glm::dvec3& mag);

 private:
  double gain_, bias_seconds_;
  glm::dquat q_{1, 0, 0, 0};
  glm::dvec3 bias_{0.0};
  glm::dvec3 still_bias_{0.0};  // the running mean of the still spells alone
  glm::dquat gyro_integral_{1, 0, 0, 0};
  Correction correction_;
  std::size_t still_samples_ = 0;  // in the current still spell
  glm::dvec3 still_m2_{0.0};       // its sum of squared deviations (Welford)
  double spell_sigma_ = -1, spell_end_ = 0, gyro_noise_ = 0.005;
  // The recent samples, their orientation as now estimated (each correction turns them too), for
  // gravity taken from a past sample.
  struct Past {
    double t;
    glm::dquat q;
    glm::dvec3 accel, mag;
  };
  std::deque<Past> past_;
  WindowedSpread recent_;  // the world-frame accelerometer over the last quiet_seconds
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace airclay
