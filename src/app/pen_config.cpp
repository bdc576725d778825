#include "app/pen_config.hpp"

#include "app/config_file.hpp"

namespace airclay::app {
namespace fs = std::filesystem;

PenSettings load_config_pen_settings() {
  PenSettings s;
  for (const fs::path& file : config_files()) {
    const nlohmann::json j = read_config_object(file);
    if (j.contains("pen")) s = pen_settings_from_json(j["pen"], s, file.string() + ": pen");
  }
  return s;
}

void save_pen_calibration(const fs::path& file, const fs::path& cameras_json) {
  edit_config_section(file, "pen", [&](nlohmann::json& pen) {
    if (!pen.contains("cameras") || !pen["cameras"].is_object()) pen["cameras"] = nlohmann::json::object();
    pen["cameras"]["calibration"] = cameras_json.string();
  });
}

void save_pen_filter(const fs::path& file, const PenKalmanOptions& kalman, const StillOptions& still) {
  edit_config_section(file, "pen", [&](nlohmann::json& pen) {
    const nlohmann::json tuned = to_json(kalman, still);  // named: items() of a temporary would dangle
    for (const auto& [key, value] : tuned.items()) pen[key] = value;
  });
}

}  // namespace airclay::app
