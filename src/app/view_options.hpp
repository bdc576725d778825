// The view settings in force: config/airclay.json, then the user's config
// ($XDG_CONFIG_HOME/airclay/config.json, else ~/.config/airclay/config.json), then the scene's
// "settings.view", then the command line. Later sources override the fields they name.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/config_file.hpp"
#include "render/view_settings.hpp"
#include "scene/scene.hpp"

namespace airclay::app {

struct ViewCliOptions {
  std::string stereo;  // empty: keep
  std::string layout;
  bool two_pass = false;
  bool swap_eyes = false;
  bool toe_in = false;
  bool no_parallax_budget = false;
  double convergence = 0;
  double eye_separation = 0;
};

void add_view_options(CLI::App& cmd, ViewCliOptions& options);

ViewSettings load_config_view_settings();  // defaults plus the user's config
ViewSettings resolve_view_settings(const Scene& scene, const ViewCliOptions& cli);
// Writes the settings into the user's config file's "view" (creating its folder), through a temporary;
// refuses (InputError) a config file that exists but is not a JSON object.
void save_user_view_settings(const ViewSettings& settings);

}  // namespace airclay::app
