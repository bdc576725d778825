// JSON from files, parsed with its nesting bounded: a document nested a million deep is an error
// naming its file, not a stack overflow in whatever walks or frees the value.
#pragma once

#include <nlohmann/json.hpp>

#include <istream>
#include <string>

namespace airclay {

constexpr int kMaxJsonDepth = 64;

// The JSON value in `text` (or the stream); `where` (the file, and line) begins each message. Throws
// InputError for a syntax error, a document nested deeper than kMaxJsonDepth, or a number out of
// range (1e400).
nlohmann::json parse_json(const std::string& text, const std::string& where);
nlohmann::json parse_json(std::istream& in, const std::string& where);

// An nlohmann exception's message as a reader's: without the "[json.exception.type_error.302] " tag,
// with the value's JSON path first ("/objects/0/rotation: type must be array, but is string").
std::string json_error_text(const std::exception& e);

}  // namespace airclay
