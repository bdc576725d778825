#include "core/message_text.hpp"

#include <cstdio>

namespace airclay {

std::string printable(std::string_view text, std::size_t limit) {
  std::string out;
  const std::size_t kept = std::min(text.size(), limit);
  out.reserve(kept + 32);
  for (std::size_t i = 0; i < kept; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += char(c);
    }
  }
  if (kept < text.size()) out += " ... (" + std::to_string(text.size() - kept) + " more bytes)";
  return out;
}

}  // namespace airclay
