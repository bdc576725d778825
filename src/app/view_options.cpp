#include "app/view_options.hpp"

#include <filesystem>

#include "app/config_file.hpp"
#include "core/error.hpp"

namespace airclay::app {
namespace fs = std::filesystem;

void add_view_options(CLI::App& cmd, ViewCliOptions& o) {
  std::string modes;
  for (const auto& n : output_mode_names()) modes += (modes.empty() ? "" : "|") + n;
  cmd.add_option("--stereo", o.stereo, "output mode: " + modes);
  cmd.add_option("--layout", o.layout, "single|ortho-cues");
  cmd.add_flag("--two-pass", o.two_pass, "render the eyes in two passes instead of one multiview pass");
  cmd.add_flag("--swap-eyes", o.swap_eyes, "right eye first (cross-eyed side-by-side, swapped rows)");
  cmd.add_flag("--toe-in", o.toe_in, "toe-in cameras instead of off-axis (comparison only: vertical parallax)");
  cmd.add_flag("--no-parallax-budget", o.no_parallax_budget, "keep the eye separation even when parallax exceeds the budget");
  cmd.add_option("--convergence", o.convergence, "convergence distance in mm (default: just behind the scene)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--eye-separation", o.eye_separation, "eye separation in scene mm (default: convergence / 30)")
      ->check(CLI::PositiveNumber);
}

ViewSettings load_config_view_settings() {
  ViewSettings s;
  for (const fs::path& file : config_files()) {
    const nlohmann::json j = read_config_object(file);
    if (j.contains("view")) s = view_settings_from_json(j["view"], s, file.string() + ": view");
  }
  return s;
}

ViewSettings resolve_view_settings(const Scene& scene, const ViewCliOptions& cli) {
  ViewSettings s = load_config_view_settings();
  if (scene.settings.contains("view")) s = view_settings_from_json(scene.settings["view"], s, "scene settings.view");
  if (!cli.stereo.empty()) s.stereo.mode = parse_output_mode(cli.stereo);
  if (!cli.layout.empty()) s.layout = parse_layout(cli.layout);
  if (cli.two_pass) s.stereo.multiview = false;
  if (cli.swap_eyes) s.stereo.swap_eyes = true;
  if (cli.toe_in) s.stereo.method = StereoMethod::ToeIn;
  if (cli.no_parallax_budget) s.stereo.parallax_budget = false;
  if (cli.convergence > 0) s.stereo.convergence_mm = cli.convergence;
  if (cli.eye_separation > 0) s.stereo.eye_separation_mm = cli.eye_separation;
  return s;
}

void save_user_view_settings(const ViewSettings& settings) {
  const std::string path = user_config_path();
  if (path.empty()) throw InputError("cannot save the config: neither XDG_CONFIG_HOME nor HOME is set");
  edit_config_section(path, "view", [&](nlohmann::json& view) { view = to_json(settings); });
}

}  // namespace airclay::app
