#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "core/error.hpp"

namespace airclay::app {

Size parse_size(const std::string& text) {
  Size s{0, 0};
  char x = 0;
  std::istringstream in(text);
  if (!(in >> s.width >> x >> s.height) || (x != 'x' && x != 'X') || !(in >> std::ws).eof() || s.width == 0 ||
      s.height == 0 || s.width > 16384 || s.height > 16384)
    throw UsageError("--size: expected WIDTHxHEIGHT between 1x1 and 16384x16384, got '" + text + "'");
  return s;
}

std::string default_scene_path() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("AIRCLAY_ASSETS")) return (fs::path(dir) / "default_scene.json").string();
  return (fs::path(AIRCLAY_ASSET_DIR) / "default_scene.json").string();
}

int validation_status(unsigned messages) {
  if (messages == 0) return 0;
  std::cerr << "airclay: the Vulkan validation layer reported " << messages << " message(s)\n";
  return 3;
}

}  // namespace airclay::app
