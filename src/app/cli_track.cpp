// `airclay track RECORDING -o OUT.jsonl`: the pen's PenSample stream from a recording
// (docs/file-formats.md); `airclay pen-rig -o FOLDER`: a synthetic recording with ground truth from the
// rig (and chessboard pairs); `airclay calibrate FOLDER -o cameras.json`: the cameras from those pairs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "app/pen_config.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "input/pen/opencv_io.hpp"
#include "input/pen/pen_samples.hpp"
#include "input/pen/stereo_calibration.hpp"

#include <opencv2/imgcodecs.hpp>  // its flags only: the functions are opencv_io's

namespace airclay::app {
namespace {

nlohmann::json to_json(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json sample_json(const PenSample& s) {
  nlohmann::json j{{"t", s.t}, {"quality", to_string(s.quality)}, {"leds", s.leds}, {"buttons", s.buttons},
                   {"rejected", s.rejected}, {"between_frames", s.between_frames}};
  j["tip"] = s.quality == PenQuality::Lost ? nlohmann::json(nullptr) : to_json(s.tip);
  j["camera_tip"] = s.camera_tip ? to_json(*s.camera_tip) : nlohmann::json(nullptr);
  auto quaternion = [](const std::optional<glm::dquat>& q) {
    return q ? nlohmann::json::array({q->w, q->x, q->y, q->z}) : nlohmann::json(nullptr);
  };
  j["orientation"] = quaternion(s.orientation);
  j["sensor_orientation"] = quaternion(s.sensor_orientation);
  return j;
}

// RMS distance to the truth at the same times, over the samples that have a position of that kind.
double rms_error(const std::vector<PenSample>& samples, const PenRecording& r, bool filtered) {
  double sum = 0;
  std::size_t n = 0;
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
  refuse_output_over_inputs(options.output, {options.recording});
  const PenRecording recording = read_pen_recording(options.recording);
  TrackReport report;
  TrackOptions track = load_config_pen_settings().track;
  track.sensor_rate_samples |= options.sensor_rate;
  const std::vector<PenSample> samples = track_recording(recording, track, &report);
  // Nothing tracked is a failed run: said, nothing written, no error statistics over no frames.
  if (report.tracked == 0)
    throw InputError(options.recording + ": the pen was not found in any of its " + std::to_string(report.frames) +
                     " frame pairs (nothing written)");
  std::ostringstream lines;
  for (const PenSample& s : samples) lines << sample_json(s).dump() << '\n';
  write_text_atomically(options.output, lines.str());
  if (report.dropped_sensor_samples)
    std::cerr << "airclay: warning: " << report.dropped_sensor_samples
              << " sensor samples dropped (not finite, out of order, saturated or an impossible jump)\n";
  if (report.rejected_camera_tips)
    std::cerr << "airclay: warning: " << report.rejected_camera_tips
              << " camera tips left out, too far from the filter's prediction to be the pen (their samples are predicted)\n";
  if (report.unreadable)
    std::cerr << "airclay: warning: " << report.unreadable << " frame pairs could not be read (first: " << report.first_unreadable
              << "); their samples are predicted or lost\n";
  if (options.json) {
    nlohmann::json j{{"output", options.output}, {"frames", report.frames}, {"tracked", report.tracked},
                     {"predicted", report.predicted}, {"lost", report.lost}, {"unreadable", report.unreadable},
                     {"dropped_sensor_samples", report.dropped_sensor_samples},
                     {"rejected_camera_tips", report.rejected_camera_tips}, {"between_frames", report.between_frames}};
    if (!recording.truth.empty()) {
      j["rms_error_camera_mm"] = rms_error(samples, recording, false);
      j["rms_error_filtered_mm"] = rms_error(samples, recording, true);
    }
    std::cout << j.dump() << '\n';
  }
  return 0;
}

int run_pen_rig(const PenRigCliOptions& options) {
  if (options.path != "static" && options.path != "square" && options.path != "poses" && options.path != "pivot" && options.path != "line")
    throw UsageError("--path must be static, square, poses, pivot or line, not '" + options.path + "'");
  if (!(options.depth >= 100 && options.depth <= 2000)) throw UsageError("--depth must be 100 to 2000 mm");
  if (!(options.seconds > 0 && options.seconds <= 60)) throw UsageError("--seconds must be above 0 and at most 60");
  RigPath path;
  path.kind = options.path;
  path.depth = options.depth;
  path.seconds = options.seconds;
  path.tremor_mm = options.tremor;
  if (!(options.rest >= 0 && options.rest < options.seconds)) throw UsageError("--rest must be at least 0 and less than --seconds");
  path.rest_seconds = options.rest;
  for (char c : options.occlude) {
    if (c == ',') continue;
    if (c < '1' || c > '4') throw UsageError("--occlude takes LED numbers 1 to 4, e.g. 1,3");
    path.lit[std::size_t(c - '1')] = false;
  }
  if (options.chessboards < 0 || options.chessboards > 100) throw UsageError("--chessboards must be 0 to 100");
  if (!(std::abs(options.camera_offset_ms) <= 50)) throw UsageError("--camera-offset-ms must be -50 to 50");
  path.camera_offset_s = options.camera_offset_ms / 1000;
  if (options.frames != "png" && options.frames != "pgm") throw UsageError("--frames must be png or pgm, not '" + options.frames + "'");
  write_synthetic_recording(options.output, path, StereoCameras::example(), {}, true, options.frames);
  if (options.chessboards > 0) {
    const std::filesystem::path folder = std::filesystem::path(options.output) / "calibration";
    std::filesystem::create_directories(folder);
    const std::vector<FramePair> views = chessboard_views(StereoCameras::example(), ChessboardSpec{}, options.chessboards);
    for (std::size_t i = 0; i < views.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%03zu.png", i);
      if (!opencv_io::write_image(folder / ("left_" + std::string(name)), views[i].left) ||
          !opencv_io::write_image(folder / ("right_" + std::string(name)), views[i].right))
        throw InputError(folder.string() + ": cannot be written");
    }
  }
  if (options.json)
    std::cout << nlohmann::json{{"output", options.output}, {"frames", int(std::lround(path.seconds * path.fps))}}.dump() << '\n';
  return 0;
}

}  // namespace airclay::app

namespace airclay::app {
namespace {

ChessboardSpec board_of(const std::string& board, double square) {
  ChessboardSpec spec;
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(board);
  if (!(in >> w >> x >> h) || x != 'x' || w < 2 || h < 2 || w > 50 || h > 50)
    throw UsageError("--board must be COLSxROWS of inner corners, e.g. 9x6, not '" + board + "'");
  if (!(square > 0) || !std::isfinite(square)) throw UsageError("--square must be a positive number of mm");
  spec.inner_corners = cv::Size(w, h);
  spec.square_mm = square;
  return spec;
}

}  // namespace

int run_calibrate(const CalibrateCliOptions& options) {
  const ChessboardSpec board = board_of(options.board, options.square);
  if (!std::filesystem::is_directory(options.folder))
    throw InputError(options.folder + ": not a folder of chessboard pairs (left_*.png and right_*.png)");
  refuse_output_over_inputs(options.output, {options.folder});
  refuse_output_over_inputs(options.config, {options.folder, options.output}, "--config");
  std::vector<std::filesystem::path> lefts;
  for (const auto& entry : std::filesystem::directory_iterator(options.folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("left_", 0) == 0 && entry.path().extension() == ".png") lefts.push_back(entry.path());
  }
  std::sort(lefts.begin(), lefts.end());
  std::vector<FramePair> pairs;
  for (const auto& left : lefts) {
    const auto right = left.parent_path() / ("right_" + left.filename().string().substr(5));
    FramePair p{opencv_io::read_image(left, cv::IMREAD_GRAYSCALE), opencv_io::read_image(right, cv::IMREAD_GRAYSCALE)};
    if (p.left.empty() || p.right.empty()) throw InputError((p.left.empty() ? left : right).string() + ": cannot be read");
    const cv::Mat& first = pairs.empty() ? p.left : pairs.front().left;
    auto size = [](const cv::Mat& m) { return std::to_string(m.cols) + " x " + std::to_string(m.rows); };
    if (p.left.size() != first.size()) throw InputError(left.string() + ": " + size(p.left) + ", not the first pair's " + size(first));
    if (p.right.size() != p.left.size()) throw InputError(right.string() + ": " + size(p.right) + ", not its left image's " + size(p.left));
    pairs.push_back(std::move(p));
  }
  std::string why;
  const auto c = calibrate_stereo(pairs, board, &why);
  if (!c) throw InputError(options.folder + ": " + (pairs.empty() ? "no left_*.png / right_*.png pairs" : why));
  write_camera_file(options.output, c->cameras);
  // The views left out, named (pairs in file-name order).
  nlohmann::json rejected = nlohmann::json::array();
  std::string names;
  for (const auto& v : c->rejected_views) {
    const std::string name = lefts[std::size_t(v.pair)].filename().string();
    rejected.push_back({{"left", name}, {"rms_px", v.rms_px}});
    names += (names.empty() ? "" : ", ") + name + " (" + std::to_string(v.rms_px).substr(0, 4) + " px)";
  }
  if (!names.empty()) std::cerr << "airclay: warning: views left out for their reprojection error: " << names << "\n";
  if (!options.config.empty()) {
    save_pen_calibration(options.config, std::filesystem::absolute(options.output));
    std::cerr << "airclay: " << options.config << ": the live cameras now use " << options.output << "\n";
  }
  if (options.json)
    std::cout << nlohmann::json{{"output", options.output},       {"pairs", pairs.size()},  {"pairs_used", c->pairs_used},
                                {"rms_left_px", c->rms_left},     {"rms_right_px", c->rms_right},
                                {"rms_stereo_px", c->rms_stereo}, {"baseline_mm", cv::norm(c->cameras.translation)},
                                {"rectified_row_rms_px", c->rectified_row_rms}, {"rejected", rejected}}
                     .dump()
              << '\n';
  else
    std::cout << "calibrated from " << c->pairs_used << " of " << pairs.size() << " pairs, reprojection error "
              << c->rms_stereo << " px\n";
  return 0;
}

}  // namespace airclay::app
