#include "app/document.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "app/config_file.hpp"
#include "core/output_paths.hpp"
#include "scene/scene_file.hpp"

namespace airclay::app {
namespace fs = std::filesystem;

std::string Document::name() const {
  if (!path.empty()) return path.filename().string();
  if (!opened.empty()) return opened.filename().string() + " (not saved as a scene)";
  return "untitled";
}

fs::path Document::suggested_path() const {
  fs::path wanted = !path.empty()     ? path
                    : !opened.empty() ? fs::path(opened).replace_extension(".json")
                                      : fs::path("untitled.json");
  wanted = fs::absolute(wanted);
  if (why_not_saveable(wanted).empty()) return wanted;
  std::error_code ec;
  return fs::current_path(ec) / wanted.filename();
}

Document document_for(const fs::path& opened) {
  Document d;
  d.opened = fs::absolute(opened).lexically_normal();
  if (is_scene_path(opened)) d.path = d.opened;
  return d;
}

std::vector<fs::path> shipped_folders() {
  std::vector<fs::path> out{AIRCLAY_ASSET_DIR, AIRCLAY_CONFIG_DIR};
  if (const char* assets = std::getenv("AIRCLAY_ASSETS"); assets && *assets) out.emplace_back(assets);
  return out;
}

bool is_shipped(const fs::path& path) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(path), ec);
  for (const fs::path& folder : shipped_folders()) {
    const fs::path root = fs::weakly_canonical(folder, ec);
    if (root.empty()) continue;
    const auto [end, _] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
    if (end == root.end()) return true;
  }
  return false;
}

std::string why_not_saveable(const fs::path& path) {
  if (path.empty()) return "the scene is not in a scene file yet";
  if (!is_scene_path(path)) return path.filename().string() + " is not a scene file (.json): export other formats";
  if (is_shipped(path)) return path.string() + " is shipped with airclay";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path.string() + " is a folder";
  const fs::path folder = fs::absolute(path).parent_path();
  if (!fs::is_directory(folder, ec)) return "the folder " + folder.string() + " does not exist";
  if (::access(folder.c_str(), W_OK) != 0) return "the folder " + folder.string() + " is read-only";
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0) return path.string() + " is read-only";
  return "";
}

std::vector<fs::path> recent_files() {
  std::vector<fs::path> out;
  const std::string config = user_config_path();
  if (config.empty()) return out;
  try {
    const nlohmann::json doc = read_config_object(config);
    if (!doc.contains("recent") || !doc["recent"].is_object() || !doc["recent"].contains("files") ||
        !doc["recent"]["files"].is_array())
      return out;
    std::error_code ec;
    for (const auto& f : doc["recent"]["files"])
      if (f.is_string() && fs::exists(f.get<std::string>(), ec) && out.size() < 10) out.emplace_back(f.get<std::string>());
  } catch (const std::exception&) {
  }
  return out;
}

void remember_recent_file(const fs::path& path) {
  const std::string config = user_config_path();
  if (config.empty()) return;
  const std::string file = fs::absolute(path).lexically_normal().string();
  edit_config_section(config, "recent", [&](nlohmann::json& recent) {
    std::vector<std::string> files{file};
    if (recent.contains("files") && recent["files"].is_array())
      for (const auto& f : recent["files"])
        if (f.is_string() && f.get<std::string>() != file && files.size() < 10) files.push_back(f.get<std::string>());
    recent["files"] = files;
  });
}

}  // namespace airclay::app
