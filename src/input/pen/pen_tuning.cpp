#include "input/pen/pen_tuning.hpp"

#include <cmath>
#include <functional>

#include "core/error.hpp"

namespace airclay {
namespace {

// Mean innovation cost per tracked frame of `options` over the series.
double mean_cost(const std::vector<const CameraSeries*>& series, const PenKalmanOptions& options, const StillOptions& still,
                 std::size_t* frames = nullptr) {
  double sum = 0;
  std::size_t n = 0;
  TrackOptions track;
  track.kalman = options;
  track.still = still;
  for (const CameraSeries* s : series) {
    double cost = 0;
    TrackReport report;
    replay(*s, track, &report, &cost);
    sum += cost;
    n += report.tracked;
  }
  if (frames) *frames = n;
  return n ? sum / double(n) : 0.0;
}

// Coordinate descent on log-spaced values: each parameter in turn tried at 2^(k/4) times its value,
// k = -24..24 (a factor 64 either way), the best kept; three rounds.
void descend(std::vector<double*> parameters, const std::function<double()>& cost) {
  for (int round = 0; round < 3; ++round) {
    for (double* p : parameters) {
      const double centre = *p;
      double best = centre, best_cost = cost();
      for (int k = -24; k <= 24; ++k) {
        if (k == 0) continue;
        *p = centre * std::exp2(k / 4.0);
        const double c = cost();
        if (c < best_cost) best = *p, best_cost = c;
      }
      *p = best;
    }
  }
}

}  // namespace

glm::dvec3 per_axis_deviation(const std::vector<glm::dvec3>& points) {
  if (points.empty()) return glm::dvec3(0.0);
  glm::dvec3 mean(0.0), var(0.0);
  for (const auto& p : points) mean += p / double(points.size());
  for (const auto& p : points) var += (p - mean) * (p - mean) / double(points.size());
  return glm::sqrt(var);
}

glm::dvec3 still_measurement_sigma(const CameraSeries& still) {
  std::vector<glm::dvec3> tips;
  for (const auto& seen : still.seen)
    if (seen) tips.push_back(seen->tip);
  if (tips.size() < 10)
    throw InputError("a still recording needs at least 10 tracked frames to measure the camera noise (it has " +
                     std::to_string(tips.size()) + ")");
  return per_axis_deviation(tips);
}

PenTuning tune_pen_filter(const std::vector<CameraSeries>& still, const std::vector<CameraSeries>& moving,
                          const PenKalmanOptions& start, const StillOptions& still_start) {
  if (still.empty()) throw InputError("tuning needs at least one still recording (the pen in a stand) for R");
  // R: the still recordings' spreads, pooled as a mean variance.
  glm::dvec3 variance(0.0);
  for (const CameraSeries& s : still) {
    const glm::dvec3 sigma = still_measurement_sigma(s);
    variance += sigma * sigma / double(still.size());
  }
  // Each moving recording also with its cameras blind 0.3 s in every second, as a hand over the LEDs
  // makes them: the first frame after each gap scores how the filter predicts through one. One-step
  // innovations alone chose a bias that wanders fast (900 mm/s^2/sqrt(s)), which follows the cameras a
  // little better and coasted 10 mm off in a 0.3 s gap, against 3 mm (measured on the rig's square).
  std::vector<CameraSeries> gapped;
  for (const CameraSeries& s : moving) {
    CameraSeries g = s;
    for (std::size_t i = 0; i < g.t.size(); ++i)
      if (std::fmod(g.t[i], 1.0) >= 0.6 && std::fmod(g.t[i], 1.0) < 0.9) g.seen[i].reset();
    gapped.push_back(std::move(g));
  }
  // Every recording on the cameras alone (its sensor stream left out, once), and those with sensors.
  std::vector<CameraSeries> blind;
  std::vector<const CameraSeries*> with_sensors;
  for (const auto* group : {&still, &moving, static_cast<const std::vector<CameraSeries>*>(&gapped)})
    for (const CameraSeries& s : *group) {
      blind.push_back(s);
      blind.back().inertial.clear();
      if (!s.inertial.empty()) with_sensors.push_back(&s);
    }
  std::vector<const CameraSeries*> all;
  for (const CameraSeries& s : blind) all.push_back(&s);
  PenTuning out;
  out.kalman = start;
  out.still = still_start;
  // The still detector's accelerometer noise: the still recordings' spread per axis, averaged (the
  // sensors are tuned first: the fused replays below use the detector).
  double accel_variance = 0;
  std::size_t accel_axes = 0;
  for (const CameraSeries& s : still) {
    if (s.inertial.size() < 10) continue;
    // The same spread as R's (per_axis_deviation), of the accelerometer's readings.
    std::vector<glm::dvec3> readings;
    for (const InertialSample& i : s.inertial) readings.push_back(i.accel);
    const glm::dvec3 sigma = per_axis_deviation(readings);
    accel_variance += glm::dot(sigma, sigma), accel_axes += 3;
  }
  if (accel_axes) out.still.accel_noise = std::sqrt(accel_variance / double(accel_axes));
  out.cameras_cost_before = mean_cost(all, start, still_start);
  if (!with_sensors.empty()) out.fused_cost_before = mean_cost(with_sensors, start, still_start);
  out.kalman.measurement_sigma = glm::max(glm::sqrt(variance), glm::dvec3(1e-3));  // a floor: never a zero R
  PenKalmanOptions& k = out.kalman;
  descend({&k.acceleration_sigma}, [&] { return mean_cost(all, k, out.still); });
  out.cameras_cost_after = mean_cost(all, k, out.still, &out.camera_frames);
  if (!with_sensors.empty()) {
    descend({&k.sensor_acceleration_sigma, &k.bias_sigma, &k.orientation_sigma}, [&] { return mean_cost(with_sensors, k, out.still); });
    out.fused_cost_after = mean_cost(with_sensors, k, out.still, &out.fused_frames);
  }
  return out;
}

}  // namespace airclay
