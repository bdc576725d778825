// Where the tests find their data (set by tests/CMakeLists.txt).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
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
// A fresh folder for output files, inside a folder of the running test's own: ctest runs every test
// in a process of its own, two at a time, so tests must never share a folder they empty.
inline std::filesystem::path output_dir(const std::string& name) {
  std::string test = "no-test";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    test = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : test)
      if (c == '/') c = '_';
  }
  const auto dir = std::filesystem::path(AIRCLAY_TEST_OUTPUT) / test / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// How many times longer the tests wait for background work: AIRCLAY_TEST_SLOWDOWN (scripts/sanitize
// sets 10: the sanitizers slow the work, not the clock), 1 when unset.
inline int slowdown() {
  const char* v = std::getenv("AIRCLAY_TEST_SLOWDOWN");
  const int n = v ? std::atoi(v) : 1;
  return n > 0 ? n : 1;
}

}  // namespace airclay::test
