#include "core/json_text.hpp"

#include <iterator>

#include "core/error.hpp"

namespace airclay {
namespace {

template <class Input>
nlohmann::json parse_bounded(Input&& input, const std::string& where) {
  // The parser itself keeps its stack on the heap; the callback stops it at the first value too deep,
  // before the value it builds is.
  const nlohmann::json::parser_callback_t bounded = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth)
      throw InputError(where + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(std::forward<Input>(input), bounded);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where + ": not valid JSON (" + json_error_text(e) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    throw InputError(where + ": a number out of range (" + json_error_text(e) + ")");
  }
}

}  // namespace

std::string json_error_text(const std::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0)
    if (const auto end = what.find("] "); end != std::string::npos) what.erase(0, end + 2);
  // JSON_DIAGNOSTICS puts the path in parentheses first; an empty "()" is the document itself.
  if (what.rfind("(", 0) == 0)
    if (const auto close = what.find(") "); close != std::string::npos)
      what = (close == 1 ? std::string("the document") : what.substr(1, close - 1)) + ": " + what.substr(close + 2);
  return what;
}

nlohmann::json parse_json(const std::string& text, const std::string& where) { return parse_bounded(text, where); }

nlohmann::json parse_json(std::istream& in, const std::string& where) { return parse_bounded(in, where); }

}  // namespace airclay
