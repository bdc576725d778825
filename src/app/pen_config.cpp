#include "app/pen_config.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/view_options.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace airclay::app {
namespace fs = std::filesystem;
namespace {

// The file's JSON object; an empty object when the file does not exist.
nlohmann::json read_object(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object()) throw InputError(path.string() + ": not a JSON object");
  return j;
}

}  // namespace

PenSettings load_config_pen_settings() {
  PenSettings s;
  for (const fs::path& file : {fs::path(AIRCLAY_CONFIG_DIR) / "airclay.json", fs::path(user_config_path())}) {
    if (file.empty() || !fs::exists(file)) continue;
    const nlohmann::json j = read_object(file);
    if (j.contains("pen")) s = pen_settings_from_json(j["pen"], s, file.string() + ": pen");
  }
  return s;
}

namespace {
// The file's JSON with a "pen" object in it (made when missing).
nlohmann::json with_pen_section(const fs::path& file) {
  nlohmann::json doc = read_object(file);
  if (!doc.contains("pen") || !doc["pen"].is_object()) doc["pen"] = nlohmann::json::object();
  return doc;
}
}  // namespace

void save_pen_calibration(const fs::path& file, const fs::path& cameras_json) {
  nlohmann::json doc = with_pen_section(file);
  if (!doc["pen"].contains("cameras") || !doc["pen"]["cameras"].is_object()) doc["pen"]["cameras"] = nlohmann::json::object();
  doc["pen"]["cameras"]["calibration"] = cameras_json.string();
  write_text_atomically(file, doc.dump(2) + "\n");
}

void save_pen_filter(const fs::path& file, const PenKalmanOptions& kalman, const StillOptions& still) {
  nlohmann::json doc = with_pen_section(file);
  const nlohmann::json tuned = to_json(kalman, still);
  for (const auto& [key, value] : tuned.items()) doc["pen"][key] = value;
  write_text_atomically(file, doc.dump(2) + "\n");
}

}  // namespace airclay::app
