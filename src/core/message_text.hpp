// Text from files and arguments on its way into a one-line message: control characters (a terminal's
// escape sequences, newlines) shown escaped, and the whole cut to a sane length.
#pragma once

#include <string>
#include <string_view>

namespace airclay {

// `text` with bytes below 0x20 and 0x7f written as \n, \t, \r or \xHH, and at most `limit` bytes of it
// kept (then " ... (N more bytes)"). UTF-8 above 0x7f is kept as it is.
std::string printable(std::string_view text, std::size_t limit = 400);

}  // namespace airclay
