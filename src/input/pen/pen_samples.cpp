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

std::vector<PenSample> track_recording(const PenRecording& recording, const TrackOptions& options, TrackReport* report) {
  TrackReport r;
  PenTracker tracker(recording.cameras, recording.pen);
  PenKalman kalman(options.kalman);
  OrientationFilter orientation;
  std::size_t next_inertial = 0;
  double last_seen = -1e300;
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
      orientation.update(recording.inertial[next_inertial]);
    ++r.frames;
    PenSample s;
    s.t = f.t;
    if (orientation.started()) s.orientation = orientation.orientation();
    const cv::Mat left = read_grey(f.left), right = read_grey(f.right);
    std::optional<TipEstimate> seen;
    if (left.empty() || right.empty() || left.size() != recording.cameras.size || right.size() != recording.cameras.size) {
      if (r.unreadable++ == 0) r.first_unreadable = (recording.folder / (left.empty() ? f.left : f.right)).string();
    } else {
      seen = tracker.track({left, right});
    }
    if (seen) {
      kalman.measure_position(f.t, seen->tip);
      last_seen = f.t;
      s.quality = PenQuality::Tracked;
      s.camera_tip = seen->tip;
      s.leds = seen->visible;
      s.tip = kalman.position();
      ++r.tracked;
    } else if (kalman.started() && f.t - last_seen <= options.coast_seconds) {
      s.quality = PenQuality::Predicted;
      s.tip = kalman.position_at(f.t);
      ++r.predicted;
    } else {
      kalman.reset();  // the stroke ends here; the next sighting starts afresh
      ++r.lost;
    }
    out.push_back(s);
  }
  if (report) *report = r;
  return out;
}

}  // namespace airclay
