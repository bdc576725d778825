// Where the tests find their data (set by tests/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <string>

namespace airclay::test {

inline std::filesystem::path cgal(const std::string& name) { return std::filesystem::path(AIRCLAY_CGAL_DATA) / name; }
inline std::filesystem::path shared(const std::string& name) {
  return std::filesystem::path(AIRCLAY_SHARED_DATA) / name;
}
inline std::filesystem::path test_data(const std::string& name) {
  return std::filesystem::path(AIRCLAY_TEST_DATA) / name;
}
inline std::filesystem::path asset(const std::string& name) { return std::filesystem::path(AIRCLAY_ASSET_DIR) / name; }
// A fresh folder for one test's output files.
inline std::filesystem::path output_dir(const std::string& test) {
  const auto dir = std::filesystem::path(AIRCLAY_TEST_OUTPUT) / test;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace airclay::test
