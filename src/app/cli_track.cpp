// `airclay track RECORDING -o OUT.jsonl`: the pen's PenSample stream from a recording (docs/pen-recording.md),
// and `airclay pen-rig -o FOLDER`: a synthetic recording with ground truth from the rig.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "input/pen/pen_samples.hpp"

namespace airclay::app {
namespace {

nlohmann::json to_json(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json sample_json(const PenSample& s) {
  nlohmann::json j{{"t", s.t}, {"quality", to_string(s.quality)}, {"leds", s.leds}};
  j["tip"] = s.quality == PenQuality::Lost ? nlohmann::json(nullptr) : to_json(s.tip);
  j["camera_tip"] = s.camera_tip ? to_json(*s.camera_tip) : nlohmann::json(nullptr);
  j["orientation"] = s.orientation ? nlohmann::json::array({s.orientation->w, s.orientation->x, s.orientation->y, s.orientation->z})
                                   : nlohmann::json(nullptr);
  return j;
}

// RMS distance to the truth at the same times, over the samples that have a position of that kind.
double rms_error(const std::vector<PenSample>& samples, const PenRecording& r, bool filtered, std::size_t& n) {
  double sum = 0;
  n = 0;
  std::size_t k = 0;
  for (const PenSample& s : samples) {
    while (k < r.truth.size() && r.truth[k].t < s.t - 1e-9) ++k;
    if (k >= r.truth.size() || std::abs(r.truth[k].t - s.t) > 1e-9) continue;
    const std::optional<glm::dvec3> p = filtered ? (s.quality == PenQuality::Tracked ? std::optional(s.tip) : std::nullopt) : s.camera_tip;
    if (!p) continue;
    sum += std::pow(glm::length(*p - r.truth[k].tip), 2);
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : 0.0;
}

}  // namespace

int run_track(const TrackCliOptions& options) {
  const PenRecording recording = read_pen_recording(options.recording);
  TrackReport report;
  const std::vector<PenSample> samples = track_recording(recording, {}, &report);
  std::ostringstream lines;
  for (const PenSample& s : samples) lines << sample_json(s).dump() << '\n';
  write_atomically(options.output, [&](const std::filesystem::path& tmp) { return bool(std::ofstream(tmp) << lines.str()); });
  if (report.unreadable)
    std::cerr << "airclay: warning: " << report.unreadable << " frame pairs could not be read (first: " << report.first_unreadable
              << "); their samples are predicted or lost\n";
  if (options.json) {
    nlohmann::json j{{"output", options.output}, {"frames", report.frames}, {"tracked", report.tracked},
                     {"predicted", report.predicted}, {"lost", report.lost}, {"unreadable", report.unreadable}};
    if (!recording.truth.empty()) {
      std::size_t raw_n = 0, filtered_n = 0;
      j["rms_error_camera_mm"] = rms_error(samples, recording, false, raw_n);
      j["rms_error_filtered_mm"] = rms_error(samples, recording, true, filtered_n);
    }
    std::cout << j.dump() << '\n';
  }
  return report.tracked > 0 ? 0 : 1;
}

int run_pen_rig(const PenRigCliOptions& options) {
  if (options.path != "static" && options.path != "square")
    throw UsageError("--path must be static or square, not '" + options.path + "'");
  if (!(options.depth >= 100 && options.depth <= 2000)) throw UsageError("--depth must be 100 to 2000 mm");
  if (!(options.seconds > 0 && options.seconds <= 60)) throw UsageError("--seconds must be above 0 and at most 60");
  RigPath path;
  path.kind = options.path;
  path.depth = options.depth;
  path.seconds = options.seconds;
  path.tremor_mm = options.tremor;
  for (char c : options.occlude) {
    if (c == ',') continue;
    if (c < '1' || c > '4') throw UsageError("--occlude takes LED numbers 1 to 4, e.g. 1,3");
    path.lit[std::size_t(c - '1')] = false;
  }
  write_synthetic_recording(options.output, path);
  if (options.json)
    std::cout << nlohmann::json{{"output", options.output}, {"frames", int(std::lround(path.seconds * path.fps))}}.dump() << '\n';
  return 0;
}

}  // namespace airclay::app
