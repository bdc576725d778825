// The pen's axis carried through a spell of two visible LEDs. Two LEDs give a short, noisy axis and
// the tip lies far along it; the sensor unit's gyroscope turns the axes seen before instead. What
// that needs is the gyroscope's bias, and the cameras measure it: the axes of the last second and a
// half, each turned by the gyroscope to the latest frame, spread apart by the bias left over, as
// each turn adds that bias (body frame) put in the world by the orientation along the way. A
// weighted least-squares fit, with the orientation filter's bias uncertainty as a prior, gives the
// axis at the latest frame (its noise averaged over the window, not one frame's) and that leftover
// bias, with their covariance; the carried axis is the fit's, turned on by the gyroscope less that
// bias. A trembling hand that never stands still (so the still detector never measures the bias) is
// carried as well as a still one, and a rolling pen (which shows every component of the bias) too.
// The pair's own axes join the window: a long spell of two LEDs is smoothed by the same fit.
#pragma once

#include <deque>
#include <optional>

#include "core/math.hpp"

namespace airclay {

class AxisCarry {
 public:
  // A frame's axis (world frame, unit), its variance per direction across it (rad^2), and the
  // orientation filter's orientation() and gyro_integral() at its time (the orientation is turned onto
  // the axis seen as it joins the window: only its roll about the pen is taken from it).
  struct Seen {
    double t = 0;
    glm::dvec3 axis{0.0};
    double variance = 0;
    glm::dquat orientation{1, 0, 0, 0}, gyro{1, 0, 0, 0};
    int leds = 4;
  };
  // Frames with three or more LEDs stay `anchor_seconds`, pairs `window_seconds`: a pair's axis may
  // be off by more than its noise (its two blobs' shapes), and a long spell of pairs must not drift
  // away from the axes seen before. Not longer: the fit's bias model is first order, and on a pen that
  // rolls all the time an anchor's carry turns through radians (LEDs 3-4 on the rig's pivot at 45 cm:
  // 2.4-2.7x four with 5 s, 2.1-2.3x with 3 s; 1.5 s lets a long spell of pairs drift, 2026-12-16).
  void seen(const Seen& s);
  void clear() { window_.clear(); }

  struct Carried {
    glm::dvec3 axis{0.0};  // world frame
    double variance = 0;   // rad^2 per direction across the axis (the mean of the two)
    glm::dmat3 covariance{0.0};  // rad^2, world frame, across the axis (each way)
    glm::dvec3 bias{0.0};  // rad/s, body frame: the gyroscope's leftover bias the fit found
    // How much noisier the pairs' axes in the window were than their variances said (their scatter
    // about the fit: chi-square per degree of freedom, at least 1; 1 with fewer than six): the
    // current pair's own axis is as much noisier.
    double noise_scale = 1;
  };
  // The axis at time t, where the orientation filter gives `orientation` and `gyro`. `bias_sigma`
  // (rad/s per axis): how well the bias is known without the cameras (the fit's prior); `gyro_noise`
  // (rad/s per sample at `sample_seconds`): its random walk; `orientation_sigma` (rad): how far the
  // orientation is off, which misplaces every turn's axis. Nothing when the window is empty or its
  // last frame more than `max_age` seconds old.
  std::optional<Carried> carried(double t, const glm::dquat& orientation, const glm::dquat& gyro, double bias_sigma,
                                 double gyro_noise, double orientation_sigma, double sample_seconds = 0.01) const;

  double window_seconds = 1.5, anchor_seconds = 3.0, max_age = 5.0;

 private:
  std::deque<Seen> window_;
};

}  // namespace airclay
