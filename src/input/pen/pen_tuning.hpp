// Offline tuning of the pen's Kalman filter from recordings, as the thesis does (section 2.3.1: R can
// be measured, Q cannot, "hence we decided for an off line tuning"). R per camera axis is the spread of
// the camera tips of a recording of the pen held still in a stand. Q's sigmas are then chosen by
// maximum likelihood of the camera innovations over all the recordings: each camera tip against the
// filter's prediction of it, weighed by the predicted covariance S. Too small a Q and a moving stroke's
// innovations are far outside S; too large and S is wider than the innovations need. No ground truth
// is used, so real recordings tune it as well as the rig's.
#pragma once

#include <vector>

#include "input/pen/pen_samples.hpp"

namespace airclay {

struct PenTuning {
  PenKalmanOptions kalman;
  StillOptions still;  // accel_noise: the still recordings' accelerometer spread (when they have sensors)
  // Mean innovation cost per camera frame over all the recordings, with the starting options and tuned,
  // on the cameras alone and with the sensor unit (0 when no recording has a sensor stream).
  double cameras_cost_before = 0, cameras_cost_after = 0, fused_cost_before = 0, fused_cost_after = 0;
  std::size_t camera_frames = 0, fused_frames = 0;
};

// Per-axis standard deviation about the mean (population: divided by n; 0 for an empty set).
glm::dvec3 per_axis_deviation(const std::vector<glm::dvec3>& points);

// Standard deviation per camera axis of a still recording's camera tips. Throws InputError when fewer
// than 10 frames were tracked.
glm::dvec3 still_measurement_sigma(const CameraSeries& still);

// R from the still recordings (their frames pooled), then acceleration_sigma on every recording with
// its sensor stream left out, and sensor_acceleration_sigma and bias_sigma on those that have one.
PenTuning tune_pen_filter(const std::vector<CameraSeries>& still, const std::vector<CameraSeries>& moving,
                          const PenKalmanOptions& start = {}, const StillOptions& still_start = {});

}  // namespace airclay
