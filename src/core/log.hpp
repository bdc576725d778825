// Minimal logging to standard error; `AIRCLAY_LOG=debug` shows debug lines.
#pragma once

#include <string_view>

namespace airclay::log {

void info(std::string_view message);
void warn(std::string_view message);
void debug(std::string_view message);

}  // namespace airclay::log
