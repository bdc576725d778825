// `airclay pen-tune --still REC [--still REC...] [REC...] -o CONFIG`: the Kalman filter's Q and R
// tuned offline from recordings (input/pen/pen_tuning), written into CONFIG's "pen" section.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/pen_config.hpp"
#include "core/error.hpp"
#include "core/output_paths.hpp"
#include "input/pen/pen_tuning.hpp"

namespace airclay::app {

int run_pen_tune(const PenTuneCliOptions& options) {
  if (options.still.empty()) throw UsageError("pen-tune needs at least one --still recording (the pen in a stand)");
  std::vector<std::filesystem::path> recordings(options.still.begin(), options.still.end());
  recordings.insert(recordings.end(), options.moving.begin(), options.moving.end());
  refuse_output_over_inputs(options.output, recordings);
  auto series = [](const std::vector<std::string>& folders) {
    std::vector<CameraSeries> out;
    for (const std::string& f : folders) {
      std::cerr << "airclay: tracking " << f << "\n";
      out.push_back(track_cameras(read_pen_recording(f)));
      if (out.back().unreadable)
        std::cerr << "airclay: warning: " << out.back().unreadable << " frame pairs of " << f << " could not be read\n";
    }
    return out;
  };
  const std::vector<CameraSeries> still = series(options.still), moving = series(options.moving);
  const PenSettings current = load_config_pen_settings();
  const PenTuning tuning = tune_pen_filter(still, moving, current.track.kalman, current.track.still);
  save_pen_filter(options.output, tuning.kalman, tuning.still);
  if (options.json) {
    nlohmann::json j = to_json(tuning.kalman, tuning.still);
    j["output"] = options.output;
    j["camera_frames"] = tuning.camera_frames;
    j["fused_frames"] = tuning.fused_frames;
    j["cameras_cost"] = {{"before", tuning.cameras_cost_before}, {"after", tuning.cameras_cost_after}};
    j["fused_cost"] = {{"before", tuning.fused_cost_before}, {"after", tuning.fused_cost_after}};
    std::cout << j.dump() << '\n';
  }
  return 0;
}

}  // namespace airclay::app
