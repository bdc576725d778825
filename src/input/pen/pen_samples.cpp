#include "input/pen/pen_samples.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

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

void PenFusion::inertial(const InertialSample& in) {
  orientation_.update(in);
  if (!orientation_.started()) return;
  // The hand's acceleration: the specific force turned into the world, gravity taken off, into the
  // cameras' frame, in mm/s^2 - the Kalman filter's control input between camera frames.
  const glm::dvec3 world = orientation_.orientation() * in.accel - glm::dvec3(0, 0, 9.81);
  kalman_.measure_acceleration(in.t, world_to_camera_ * world * 1000.0);
}

PenSample PenFusion::frame(double t, const std::optional<TipEstimate>& seen) {
  PenSample s;
  s.t = t;
  if (orientation_.started()) s.orientation = orientation_.orientation();
  if (seen) {
    const glm::dvec3 tip = options_.bent_tip && orientation_.started()
                               ? options_.bent_tip->apply(seen->tip, orientation_.orientation(), world_to_camera_)
                               : seen->tip;
    kalman_.measure_position(t, tip);
    last_seen_ = t;
    s.quality = PenQuality::Tracked;
    s.camera_tip = tip;
    s.leds = seen->visible;
    s.tip = kalman_.position();
  } else if (kalman_.started() && t - last_seen_ <= options_.coast_seconds) {
    s.quality = PenQuality::Predicted;
    s.tip = kalman_.position_at(t);
  } else {
    kalman_.reset();  // the stroke ends here; the next sighting starts afresh
  }
  return s;
}

std::vector<PenSample> track_recording(const PenRecording& recording, const TrackOptions& options, TrackReport* report) {
  TrackReport r;
  PenTracker tracker(recording.cameras, recording.pen);
  TrackOptions with_tip = options;
  if (recording.bent_tip && !with_tip.bent_tip) with_tip.bent_tip = recording.bent_tip;
  PenFusion fusion(recording.cameras, with_tip);
  std::size_t next_inertial = 0;
  std::vector<PenSample> out;
  // A missing or corrupt frame is counted and reported by the caller once, not by OpenCV per frame.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  auto read_grey = [&](const std::filesystem::path& file) {
    const std::filesystem::path path = recording.folder / file;
    return std::filesystem::is_regular_file(path) ? cv::imread(path.string(), cv::IMREAD_GRAYSCALE) : cv::Mat();
  };
  for (const PenRecording::Frames& f : recording.frames) {
    // The sensor samples up to this frame, in their order (the faster stream).
    for (; next_inertial < recording.inertial.size() && recording.inertial[next_inertial].t <= f.t; ++next_inertial)
      fusion.inertial(recording.inertial[next_inertial]);
    ++r.frames;
    const cv::Mat left = read_grey(f.left), right = read_grey(f.right);
    std::optional<TipEstimate> seen;
    if (left.empty() || right.empty() || left.size() != recording.cameras.size || right.size() != recording.cameras.size) {
      if (r.unreadable++ == 0) r.first_unreadable = (recording.folder / (left.empty() ? f.left : f.right)).string();
    } else {
      seen = tracker.track({left, right});
    }
    const PenSample s = fusion.frame(f.t, seen);
    ++(s.quality == PenQuality::Tracked ? r.tracked : s.quality == PenQuality::Predicted ? r.predicted : r.lost);
    out.push_back(s);
  }
  if (report) *report = r;
  return out;
}

}  // namespace airclay
