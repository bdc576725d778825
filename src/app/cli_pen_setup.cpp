// `airclay pen-align REC -o cameras.json`: the cameras' world_to_camera from the pen held still in a
// few directions; `airclay pen-tip REC -o cameras.json [--line --offset MM]`: the bent tip from the pen
// pivoting on it, or from a level line drawn with it (input/pen/pen_setup, bent_tip). Both write the recording's cameras.json with the result in it.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/output_paths.hpp"
#include "input/pen/pen_setup.hpp"

namespace airclay::app {
namespace {

// The recording and its camera series; a recording without a sensor stream cannot do either step.
std::pair<PenRecording, CameraSeries> open_recording(const std::string& folder, const std::string& output, const char* step) {
  refuse_output_over_inputs(output, {folder});
  PenRecording r = read_pen_recording(folder);
  if (r.inertial.empty()) throw InputError(folder + ": has no sensors.jsonl (the " + std::string(step) + " needs the sensor unit)");
  CameraSeries s = track_cameras(r);
  if (s.unreadable) std::cerr << "airclay: warning: " << s.unreadable << " frame pairs could not be read\n";
  return {std::move(r), std::move(s)};
}

}  // namespace

int run_pen_align(const PenSetupCliOptions& options) {
  auto [recording, series] = open_recording(options.recording, options.output, "alignment");
  const std::vector<AxisPair> pairs = still_axis_pairs(series);
  const auto a = align_cameras_to_world(pairs);
  if (!a)
    throw InputError(options.recording + ": " + std::to_string(pairs.size()) +
                     " still frames, not in directions 10 degrees apart: hold the pen still in three or more directions");
  StereoCameras cameras = recording.cameras;
  cameras.world_to_camera = a->world_to_camera;
  write_camera_file(options.output, cameras, recording.pen, recording.bent_tip);
  if (options.json)
    std::cout << nlohmann::json{{"output", options.output}, {"still_frames", a->pairs}, {"spread_deg", a->spread_degrees},
                                {"rms_deg", a->rms_degrees}}
                     .dump()
              << '\n';
  return 0;
}

int run_pen_tip(const PenSetupCliOptions& options) {
  if (options.line && !(options.offset_mm > 0 && options.offset_mm < 200))
    throw UsageError("--line needs --offset: the bent tip's distance from the pen's axis in mm (above 0, under 200)");
  if (!options.line && options.offset_mm != 0) throw UsageError("--offset goes with --line (the pivot finds the offset itself)");
  auto [recording, series] = open_recording(options.recording, options.output, "bent-tip calibration");
  const std::vector<PivotSample> samples = pivot_samples(series);
  nlohmann::json report{{"output", options.output}, {"frames", samples.size()}};
  BentTip tip;
  if (options.line) {
    const auto c = calibrate_bent_tip_along_line(samples, recording.cameras.world_to_camera, options.offset_mm);
    if (!c)
      throw InputError(options.recording + ": " + std::to_string(samples.size()) +
                       " frames show no line: draw at least 30 mm along a level line, the bent tip pointing along it");
    if (std::abs(c->tilt_degrees) > 10)
      throw InputError(options.recording + ": the line slopes " + std::to_string(int(std::lround(c->tilt_degrees))) +
                       " degrees: draw it level (the calibration takes the tip's direction as horizontal)");
    tip = c->tip;
    report.update({{"method", "line"}, {"line_mm", c->line_mm}, {"tilt_deg", c->tilt_degrees}, {"spread_deg", c->spread_degrees}});
  } else {
    const auto c = calibrate_bent_tip(samples, recording.cameras.world_to_camera);
    if (!c)
      throw InputError(options.recording + ": " + std::to_string(samples.size()) +
                       " frames do not fix the bent tip: hold it on one point and roll and tilt the pen about it");
    tip = c->tip;
    report.update({{"method", "pivot"}, {"rms_residual_mm", c->rms_residual}});
  }
  write_camera_file(options.output, recording.cameras, recording.pen, tip);
  report.update({{"offset_mm", tip.offset_mm}, {"angle_deg", glm::degrees(tip.angle)}});
  if (options.json) std::cout << report.dump() << '\n';
  return 0;
}

}  // namespace airclay::app
