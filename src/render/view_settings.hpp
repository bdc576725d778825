// How the user sees the scene: the stereo output mode and its parameters, and the view layout. The
// same settings come from config/airclay.json, a scene's "settings.view", the command line and the
// application's keys and panel.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/stereo_camera.hpp"

namespace airclay {

// Values are the mode numbers composite.frag switches on.
enum class OutputMode {
  Mono = 0,
  AnaglyphRedBlue = 1,
  AnaglyphRedCyan = 2,
  AnaglyphDubois = 3,
  SideBySideFull = 4,  // each eye in its half at its own aspect (the output is two images side by side)
  SideBySideHalf = 5,  // each eye squeezed to half width (3D televisions)
  TopBottom = 6,       // each eye squeezed to half height, left on top
  Interlaced = 7,      // even rows left eye, odd rows right eye (passive polarised monitors)
};

enum class Layout { Single, OrthoCues };

struct StereoSettings {
  OutputMode mode = OutputMode::Mono;
  StereoMethod method = StereoMethod::OffAxis;
  bool multiview = true;      // both eyes in one pass where the device has VK_KHR_multiview
  bool swap_eyes = false;     // side-by-side, top-bottom, interlaced: right eye first (cross-eyed)
  double convergence_mm = 0;  // 0: automatic, just behind the scene, so the model is in front of the screen
  double eye_separation_mm = 0;  // 0: convergence / 30 (the thesis's rule)
  bool parallax_budget = true;   // reduce the separation so the parallax stays comfortable
  double max_crossed_mm = 0;     // 0: viewer distance / 30
  ViewingSetup setup;
};

struct ViewSettings {
  StereoSettings stereo;
  Layout layout = Layout::Single;
};

const std::vector<std::string>& output_mode_names();
std::string to_string(OutputMode mode);
OutputMode parse_output_mode(const std::string& name);  // throws UsageError listing the names
std::string to_string(Layout layout);
Layout parse_layout(const std::string& name);
bool is_stereo(OutputMode mode);

nlohmann::json to_json(const ViewSettings& settings);
// Reads the fields present in j over base; throws InputError naming the bad field.
ViewSettings view_settings_from_json(const nlohmann::json& j, ViewSettings base, const std::string& where);

}  // namespace airclay
