#include "app/config_file.hpp"

#include <cstdlib>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/input_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"

namespace airclay::app {
namespace fs = std::filesystem;

std::string user_config_path() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return (fs::path(xdg) / "airclay" / "config.json").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".config" / "airclay" / "config.json").string();
  return "";
}

std::vector<fs::path> config_files() {
  std::vector<fs::path> out;
  for (const fs::path& file : {fs::path(AIRCLAY_CONFIG_DIR) / "airclay.json", fs::path(user_config_path())})
    if (!file.empty() && fs::exists(file)) out.push_back(file);
  return out;
}

nlohmann::json read_config_object(const fs::path& path) {
  if (!fs::exists(path)) return nlohmann::json::object();
  std::ifstream in = open_input_file(path, "a config file");
  const nlohmann::json j = parse_json(in, path.string());
  if (!j.is_object()) throw InputError(path.string() + ": not a JSON object");
  return j;
}

void edit_config_section(const fs::path& path, const std::string& section, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = read_config_object(path);
  if (!doc.contains(section) || !doc[section].is_object()) doc[section] = nlohmann::json::object();
  edit(doc[section]);
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  write_text_atomically(path, doc.dump(2) + "\n");
}

}  // namespace airclay::app
