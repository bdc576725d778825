// The pen's settings in force: config/airclay.json's "pen", then the user's config's (the same files
// and order as the view settings, app/config_file.hpp). `airclay pen-tune` writes that section.
#pragma once

#include <filesystem>

#include "input/pen/pen_settings.hpp"

namespace airclay::app {

PenSettings load_config_pen_settings();

// Merges the tuned filter into `file`'s "pen" section (created when missing, other keys kept),
// atomically. Throws InputError when the file exists but is not a JSON object.
void save_pen_filter(const std::filesystem::path& file, const PenKalmanOptions& kalman, const StillOptions& still);
// Records `cameras_json` as the live cameras' calibration ("pen": "cameras": "calibration"), the same way.
void save_pen_calibration(const std::filesystem::path& file, const std::filesystem::path& cameras_json);

}  // namespace airclay::app
