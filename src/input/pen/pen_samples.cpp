#include "input/pen/pen_samples.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>  // its flags only: the functions are opencv_io's

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <future>
#include <random>

#include "input/pen/opencv_io.hpp"
#include "input/pen/pen_tracker.hpp"

namespace airclay {

const char* to_string(PenQuality q) {
  switch (q) {
    case PenQuality::Tracked: return "tracked";
    case PenQuality::Predicted: return "predicted";
    case PenQuality::Lost: return "lost";
  }
  return "?";
}

std::optional<PenSample> PenFusion::inertial(const InertialSample& in) {
  if (!gate_.admit(in)) return std::nullopt;
  buttons_ = in.buttons;
  // Still by the sensor unit and not moving by the cameras: a slow, smooth stroke (80 mm in 3 s
  // accelerates 0.05 m/s^2, the accelerometer's noise) looks still to the sensors alone, and the
  // zero-velocity updates held it 40 mm back (measured on the rig's drawn line).
  const bool still = still_.update(in) && !cameras_see_motion(in.t);
  still_now_ = still;
  // The hand's acceleration as the cameras see it, kGravityDelaySeconds back, where their fit is best
  // (none while still, or when the cameras stopped).
  std::optional<OrientationFilter::HandAcceleration> hand;
  if (!still && in.t - last_seen_ <= kGravityDelaySeconds)
    if (const auto a = camera_acceleration_.at(in.t - kGravityDelaySeconds))
      hand = OrientationFilter::HandAcceleration{in.t - kGravityDelaySeconds, glm::transpose(world_to_camera_) * *a / 1000.0};
  orientation_.update(in, still, hand);
  // Gravity and north as the orientation filter saw them measure its error; then its turn toward
  // them is its own (the Kalman filter's orientation does not move with it). After a gap in the
  // sensor stream the orientation filter starts from them afresh: what the Kalman filter knew of its
  // error is gone.
  const OrientationFilter::Correction& c = orientation_.last_correction();
  if (c.restarted) {
    kalman_.forget_orientation();
  } else {
    if (c.weight > 0)
      kalman_.measure_orientation(in.t, world_to_camera_ * c.difference,
                                  std::pow(options_.kalman.gravity_north_sigma, 2) / c.weight);
    kalman_.turn_nominal(world_to_camera_ * c.turn);
  }
  if (still) {  // standing still: a zero-velocity update, no acceleration to integrate
    kalman_.measure_still(in.t);
  } else if (orientation_.started()) {
    // The hand's acceleration: the specific force turned into the world, gravity taken off, into the
    // cameras' frame, in mm/s^2 - the Kalman filter's control input between camera frames.
    const glm::dvec3 force = orientation_.orientation() * in.accel;
    kalman_.measure_acceleration(in.t, world_to_camera_ * (force - glm::dvec3(0, 0, 9.81)) * 1000.0,
                                 world_to_camera_ * force * 1000.0);
  }
  if (!kalman_.started() || in.t - last_seen_ > options_.coast_seconds || in.t < last_seen_) return std::nullopt;
  PenSample s;
  s.t = in.t;
  // Tracked while the cameras saw the pen a moment ago (a frame or two at 30 Hz), then predicted.
  s.quality = in.t - last_seen_ <= kBetweenFramesSeconds ? PenQuality::Tracked : PenQuality::Predicted;
  s.tip = kalman_.position_at(in.t);
  s.buttons = buttons_, s.still = still_now_, s.between_frames = true;
  if (orientation_.started()) s.orientation = orientation(), s.sensor_orientation = orientation_.orientation();
  return s;
}

glm::dquat PenFusion::orientation() const {
  // The orientation filter's, turned by the Kalman filter's estimate of its error (cameras' frame).
  const glm::dquat nominal = orientation_.orientation();
  if (!kalman_.orientation_started()) return nominal;
  return glm::normalize(rotation_from_vector(glm::transpose(world_to_camera_) * kalman_.orientation_error()) * nominal);
}

glm::dvec3 PenFusion::sensor_axis() const { return world_to_camera_ * (orientation_.orientation() * glm::dvec3(0, 0, 1)); }

double PenFusion::axis_variance(const TipEstimate& seen) const {
  // Across the axis: its LEDs' noise over their spread along it.
  const glm::dvec3& r = options_.kalman.measurement_sigma;
  const double led_var = led_var_ > 0 ? led_var_ : (r.x * r.x + r.y * r.y + r.z * r.z) / 3;
  return led_var / seen.spread_mm2;
}

glm::dmat3 PenFusion::axis_covariance(const TipEstimate& seen) const {
  // Each LED's noise per camera axis as the tip's measurement sigma has it (stereo depth 3-4x the
  // image plane), scaled to the LEDs' noise measured; across the axis, over their spread along it.
  const glm::dvec3& r = options_.kalman.measurement_sigma;
  const double mean = (r.x * r.x + r.y * r.y + r.z * r.z) / 3;
  const double scale = (led_var_ > 0 ? led_var_ : mean) / mean / seen.spread_mm2;
  const glm::dmat3 led(glm::dvec3(r.x * r.x, 0, 0), glm::dvec3(0, r.y * r.y, 0), glm::dvec3(0, 0, r.z * r.z));
  const glm::dmat3 across = glm::dmat3(1.0) - glm::outerProduct(seen.axis, seen.axis);
  return across * led * across * scale;
}

namespace {

// Two estimates of one axis fused by their information across it (each its own covariance there):
// `own` and `other` (unit, cameras' frame), covariances in the same frame.
glm::dvec3 fuse_axes(const glm::dvec3& own, const glm::dmat3& own_covariance, const glm::dvec3& other,
                     const glm::dmat3& other_covariance) {
  const Eigen::Vector3d across = Eigen::Vector3d(own.x, own.y, own.z).unitOrthogonal();
  const glm::dvec3 e1(across.x(), across.y(), across.z()), e2 = glm::cross(own, e1);
  auto in_plane = [&](const glm::dmat3& c) {
    const double floor = 1e-14;  // rad^2: never singular
    return Eigen::Matrix2d{{glm::dot(e1, c * e1) + floor, glm::dot(e1, c * e2)},
                           {glm::dot(e2, c * e1), glm::dot(e2, c * e2) + floor}};
  };
  const Eigen::Matrix2d own_information = in_plane(own_covariance).inverse();
  const Eigen::Matrix2d other_information = in_plane(other_covariance).inverse();
  const Eigen::Vector2d x(glm::dot(e1, other), glm::dot(e2, other));
  const Eigen::Vector2d f = (own_information + other_information).ldlt().solve(other_information * x);
  return glm::normalize(own + f.x() * e1 + f.y() * e2);
}

}  // namespace

TipEstimate PenFusion::aided(double t, const TipEstimate& seen) {
  if (!orientation_.started() || seen.spread_mm2 <= 0) return seen;
  const int leds = int(std::count(seen.visible.begin(), seen.visible.end(), true));
  // The orientation filter's, not the fused one: the carry turns axes by the gyroscope's integral, and
  // the fused orientation's steps with each camera axis misplaced those turns (pairs on the trembling
  // square 1.0-1.3x four with the filter's, up to 1.5x with the fused, measured).
  const glm::dquat orientation = orientation_.orientation();
  // Measured on frames with three or four LEDs, as running means: the LEDs' noise, from how far they
  // lie off their line (n rms^2 = (2n - 4) sigma^2 across it; the tip's measurement sigma until
  // then), and the orientation's error, from the sensor unit's pen axis (body z) against the cameras'
  // (a pen moving all the time leaves the orientation filter no quiet moment: 10-50 mrad off was
  // measured on the rolling, pivoting pen; a camera alignment that is off shows here too).
  if (leds >= 3) {
    const double sigma2 = leds * seen.rms_line_distance * seen.rms_line_distance / (2.0 * leds - 4.0);
    led_var_ = led_var_ < 0 ? sigma2 : 0.95 * led_var_ + 0.05 * sigma2;
    const glm::dvec3 body_axis = sensor_axis();
    const double off = std::acos(std::clamp(glm::dot(body_axis, seen.axis), -1.0, 1.0));
    orientation_var_ = 0.95 * orientation_var_ + 0.05 * off * off;
  }
  const double seen_var = axis_variance(seen);
  const glm::dmat3 camera_to_world = glm::transpose(world_to_camera_);
  const AxisCarry::Seen as_seen{t, camera_to_world * seen.axis, seen_var, orientation, orientation_.gyro_integral(), leds};
  if (leds >= 3) {
    axis_carry_.seen(as_seen);
    return seen;
  }
  const auto carried = axis_carry_.carried(t, orientation, orientation_.gyro_integral(),
                                           orientation_.gyro_bias_sigma(t), orientation_.gyro_noise(),
                                           std::max(0.003, std::sqrt(orientation_var_)));
  axis_carry_.seen(as_seen);  // after use: the carried axis is the past's alone
  if (!carried) return seen;
  TipEstimate e = seen;
  // The pair's own axis and the carried one, each weighed by its information across the axis: the
  // pair's is good across the view and poor in depth (LEDs 3-4 on the rig's pivoting pen: 0.19 and
  // 1.47 mrad), the carried one about alike both ways (1.39 and 1.56).
  e.axis = fuse_axes(seen.axis, axis_covariance(seen) * carried->noise_scale, world_to_camera_ * carried->axis,
                     world_to_camera_ * carried->covariance * camera_to_world);
  e.tip = seen.centroid - e.axis * seen.lever_mm;
  return e;
}

bool PenFusion::cameras_see_motion(double t) const {
  // The last camera tip against the first of the window, if the window is recent (frames stopped:
  // nothing to tell by).
  if (recent_tips_.size() < 2 || t - recent_tips_.back().first > kMotionWindowSeconds) return false;
  if (glm::length(recent_tips_.back().second - recent_tips_.front().second) > kMotionMm) return true;
  const std::size_t n = recent_tips_.size();
  if (n < 6) return false;
  double mean_t = 0;
  glm::dvec3 mean_p(0.0);
  for (const auto& [time, p] : recent_tips_) mean_t += time, mean_p += p;
  mean_t /= double(n), mean_p /= double(n);
  double spread = 0;
  glm::dvec3 slope(0.0);
  for (const auto& [time, p] : recent_tips_) spread += (time - mean_t) * (time - mean_t), slope += (time - mean_t) * (p - mean_p);
  if (!(spread > 0)) return false;
  slope /= spread;
  double residual = 0;  // mm^2, summed over the axes
  for (const auto& [time, p] : recent_tips_) {
    const glm::dvec3 off = p - (mean_p + slope * (time - mean_t));
    residual += glm::dot(off, off);
  }
  const double speed_sigma = std::sqrt(residual / (3.0 * double(n - 2)) / spread * 3.0);  // of |slope|, 3 axes
  return glm::length(slope) > std::max(kMotionSpeed, 5 * speed_sigma);
}

PenSample PenFusion::frame(double t, const std::optional<TipEstimate>& seen_raw) {
  const std::optional<TipEstimate> seen = seen_raw ? std::optional(aided(t, *seen_raw)) : std::nullopt;
  PenSample s;
  s.t = t;
  s.buttons = buttons_;
  s.still = still_now_;
  innovation_cost_ = 0;
  if (seen) {
    const glm::dvec3 tip = options_.bent_tip && orientation_.started()
                               ? options_.bent_tip->apply(seen->tip, orientation(), world_to_camera_)
                               : seen->tip;
    const PenKalman::Position position{tip, seen->exposure_skew, seen->assumed_velocity};
    const PenKalman::Gate gate{options_.gate_sigmas * options_.gate_sigmas, options_.gate_mm};
    std::optional<double> cost = kalman_.measure_position(t, position, gate);
    if (!cost && rejected_last_) {  // two in a row: the filter lost the pen
      kalman_.reset();
      cost = kalman_.measure_position(t, position, PenKalman::Gate{});
    }
    rejected_last_ = !cost;
    s.camera_tip = tip;
    s.leds = seen->visible;
    if (!cost) {
      ++rejected_;
      s.quality = PenQuality::Predicted, s.tip = kalman_.position_at(t), s.rejected = true;
    } else {
      innovation_cost_ = *cost;
      // Three or more LEDs: their axis measures the orientation across the pen (pairs' axes are partly
      // the carried one, made from the orientation).
      const int leds = int(std::count(seen->visible.begin(), seen->visible.end(), true));
      if (leds >= 3 && orientation_.started() && seen->spread_mm2 > 0)
        kalman_.measure_axis(t, seen->axis, sensor_axis(), axis_variance(*seen));
      last_seen_ = t;
      camera_acceleration_.add(t, seen->tip + seen->axis * options_.sensor_offset_mm);  // the sensor unit
      recent_tips_.emplace_back(t, tip);
      while (recent_tips_.front().first < t - kMotionWindowSeconds) recent_tips_.pop_front();
      s.quality = PenQuality::Tracked;
      s.tip = kalman_.position();
    }
  } else if (kalman_.started() && t - last_seen_ <= options_.coast_seconds) {
    s.quality = PenQuality::Predicted;
    s.tip = kalman_.position_at(t);
  } else {
    kalman_.reset();  // the stroke ends here; the next sighting starts afresh
    recent_tips_.clear();
    camera_acceleration_.clear();
  }
  if (orientation_.started()) s.orientation = orientation(), s.sensor_orientation = orientation_.orientation();
  return s;
}

namespace {
constexpr std::size_t kFramesAhead = 3;  // frame pairs decoding while one is tracked
}  // namespace

CameraSeries track_cameras(const PenRecording& recording) {
  CameraSeries series{recording.cameras, recording.bent_tip, {}, {}, recording.inertial, 0, {}};
  PenTracker tracker(recording.cameras, recording.pen);
  // A missing or corrupt frame is counted and reported by the caller once, not by OpenCV per frame.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  auto read_grey = [&](const std::filesystem::path& file) {
    const std::filesystem::path path = recording.folder / file;
    return std::filesystem::is_regular_file(path) ? opencv_io::read_image(path, cv::IMREAD_GRAYSCALE) : cv::Mat();
  };
  // The images are decoded ahead, each on a thread of its own, while the tracker works through the
  // pairs in order: decoding is most of a replay (a 1280 x 800 PNG takes 6 ms, tracking the pair 2).
  using Decoding = std::array<std::future<cv::Mat>, 2>;
  std::deque<Decoding> ahead;
  std::size_t next = 0;
  auto decode_ahead = [&] {
    for (; next < recording.frames.size() && ahead.size() < kFramesAhead; ++next) {
      const PenRecording::Frames& f = recording.frames[next];
      ahead.push_back({std::async(std::launch::async, read_grey, f.left), std::async(std::launch::async, read_grey, f.right)});
    }
  };
  for (const PenRecording::Frames& f : recording.frames) {
    decode_ahead();
    const cv::Mat left = ahead.front()[0].get(), right = ahead.front()[1].get();
    ahead.pop_front();
    std::optional<TipEstimate> seen;
    if (left.empty() || right.empty() || left.size() != recording.cameras.size || right.size() != recording.cameras.size) {
      if (series.unreadable++ == 0) series.first_unreadable = (recording.folder / (left.empty() ? f.left : f.right)).string();
    } else {
      seen = tracker.track({left, right, f.t_left, f.t_right});
    }
    series.t.push_back(f.t);
    series.seen.push_back(seen);
  }
  return series;
}

CameraSeries track_rig(const RigPath& path, const StereoCameras& cameras, const PenGeometry& pen, bool sensors) {
  CameraSeries series{cameras, std::nullopt, {}, {}, {}, 0, {}};
  if (sensors) series.inertial = synthetic_inertial(path, cameras);
  PenTracker tracker(cameras, pen);
  std::mt19937 rng(path.seed);
  RigPath all = path;
  all.lit = {true, true, true, true};
  tracker.track(render_pen_frames(cameras, pen, rig_pose(all, 0, cameras.world_to_camera), path.room, rng));
  const int count = int(std::lround(path.seconds * path.fps));
  for (int i = 0; i < count; ++i) {
    const double t_left = i / path.fps, t_right = t_left + path.camera_offset_s;
    FramePair frames = render_pen_frames(cameras, pen, rig_pose(path, t_left, cameras.world_to_camera),
                                         rig_pose(path, t_right, cameras.world_to_camera), path.room, rng);
    frames.t_left = t_left, frames.t_right = t_right;
    series.t.push_back(frames.t());
    series.seen.push_back(tracker.track(frames));
  }
  return series;
}

std::vector<PenSample> replay(const CameraSeries& series, const TrackOptions& options, TrackReport* report, double* cost) {
  TrackReport r;
  r.unreadable = series.unreadable, r.first_unreadable = series.first_unreadable;
  TrackOptions with_tip = options;
  if (series.bent_tip && !with_tip.bent_tip) with_tip.bent_tip = series.bent_tip;
  PenFusion fusion(series.cameras, with_tip);
  std::size_t next_inertial = 0;
  std::vector<PenSample> out;
  out.reserve(series.t.size());
  double sum = 0;
  for (std::size_t i = 0; i < series.t.size(); ++i) {
    // The sensor samples up to this frame, in their order (the faster stream).
    // (within a microsecond: streams clocked at 30 and 120 Hz meet at the same instants)
    for (; next_inertial < series.inertial.size() && series.inertial[next_inertial].t <= series.t[i] + 1e-6; ++next_inertial) {
      const std::optional<PenSample> between = fusion.inertial(series.inertial[next_inertial]);
      if (between && options.sensor_rate_samples && between->t < series.t[i] - 1e-6) out.push_back(*between);
    }
    ++r.frames;
    const PenSample s = fusion.frame(series.t[i], series.seen[i]);
    sum += fusion.innovation_cost();
    ++(s.quality == PenQuality::Tracked ? r.tracked : s.quality == PenQuality::Predicted ? r.predicted : r.lost);
    out.push_back(s);
  }
  r.between_frames = out.size() - r.frames;
  r.dropped_sensor_samples = fusion.dropped_samples();
  r.rejected_camera_tips = fusion.rejected_tips();
  if (report) *report = r;
  if (cost) *cost = sum;
  return out;
}

std::vector<PenSample> track_recording(const PenRecording& recording, const TrackOptions& options, TrackReport* report) {
  return replay(track_cameras(recording), options, report);
}

}  // namespace airclay
