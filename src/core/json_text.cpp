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
    throw InputError(where + ": not valid JSON (" + e.what() + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    throw InputError(where + ": a number out of range (" + e.what() + ")");
  }
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& where) { return parse_bounded(text, where); }

nlohmann::json parse_json(std::istream& in, const std::string& where) { return parse_bounded(in, where); }

}  // namespace airclay
