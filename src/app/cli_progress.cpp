#include "app/cli_progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace airclay::app {

CliProgress::CliProgress(std::string what, const std::atomic<double>& fraction)
    : what_(std::move(what)), fraction_(fraction) {
  if (!isatty(STDERR_FILENO)) return;
  printer_ = std::thread([this] {
    using namespace std::chrono_literals;
    const auto start = std::chrono::steady_clock::now();
    bool shown = false;
    while (!done_.load()) {
      std::this_thread::sleep_for(200ms);
      if (done_.load() || std::chrono::steady_clock::now() - start < 500ms) continue;
      std::fprintf(stderr, "\rairclay: %s %3d %%", what_.c_str(), int(100.0 * fraction_.load()));
      std::fflush(stderr);
      shown = true;
    }
    if (shown) std::fprintf(stderr, "\r%*s\r", int(what_.size()) + 16, "");
  });
}

CliProgress::~CliProgress() {
  done_ = true;
  if (printer_.joinable()) printer_.join();
}

}  // namespace airclay::app
