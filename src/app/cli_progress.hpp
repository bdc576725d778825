// Progress of long CLI work on stderr: "airclay: boolean 45 %" rewritten in place about five times a
// second, only where stderr is a terminal (pipes and logs stay clean) and only once the work has run
// for half a second; the line is cleared when the work ends.
#pragma once

#include <atomic>
#include <string>
#include <thread>

namespace airclay::app {

class CliProgress {
 public:
  // `fraction` is read from another thread while the work (on this one) writes it.
  CliProgress(std::string what, const std::atomic<double>& fraction);
  ~CliProgress();
  CliProgress(const CliProgress&) = delete;
  CliProgress& operator=(const CliProgress&) = delete;

 private:
  std::string what_;
  const std::atomic<double>& fraction_;
  std::atomic<bool> done_{false};
  std::thread printer_;
};

}  // namespace airclay::app
