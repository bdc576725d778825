// The config files and how they are read and written: one strictness for every section ("view",
// "pen"). config/airclay.json is read first, then the user's ($XDG_CONFIG_HOME/airclay/config.json,
// else ~/.config/airclay/config.json); a later file overrides the fields it names.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace airclay::app {

std::string user_config_path();  // empty when neither XDG_CONFIG_HOME nor HOME is set
std::vector<std::filesystem::path> config_files();  // those that exist, in reading order

// The file's JSON object; an empty object where the file does not exist. Throws InputError naming
// the file where it exists but is not valid JSON or not an object.
nlohmann::json read_config_object(const std::filesystem::path& path);

// Lets `edit` change the file's `section` (an object, made when missing), keeps everything else and
// writes the file through a temporary (its folder made when missing). A file that exists but cannot
// be read as a JSON object is refused (InputError), never replaced: it is the user's.
void edit_config_section(const std::filesystem::path& path, const std::string& section,
                         const std::function<void(nlohmann::json&)>& edit);

}  // namespace airclay::app
