#include "core/log.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

namespace airclay::log {
namespace {
std::mutex mutex;
bool debug_enabled() {
  static const bool on = [] {
    const char* v = std::getenv("AIRCLAY_LOG");
    return v && std::strcmp(v, "debug") == 0;
  }();
  return on;
}
void write(const char* level, std::string_view message) {
  std::lock_guard lock(mutex);
  std::cerr << "airclay: " << level << message << '\n';
}
}  // namespace

void info(std::string_view message) { write("", message); }
void warn(std::string_view message) { write("warning: ", message); }
void debug(std::string_view message) {
  if (debug_enabled()) write("debug: ", message);
}

}  // namespace airclay::log
