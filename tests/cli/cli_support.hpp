// Running the airclay binary from a test: its exit status, standard output and standard error.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "unit/test_paths.hpp"

namespace airclay::test {

struct Result {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline Result run(const std::string& args, const std::string& env_prefix = "") {
  static int counter = 0;
  // One folder per test and call: ctest runs the tests of this file in parallel processes.
  const auto dir = test::output_dir(std::string("cli_run_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                                    "_" + std::to_string(counter++));
  const std::string cmd = env_prefix + std::string(AIRCLAY_BINARY) + " " + args + " >" + (dir / "out").string() + " 2>" +
                          (dir / "err").string();
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  return r;
}

inline size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

}  // namespace airclay::test
