// libFuzzer harness: any bytes as a JSON file through parse_json (every reader's parser): a bad file
// must end in InputError, a good one in a value no deeper than the bound.
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/json_text.hpp"

namespace {
int depth(const nlohmann::json& j) {
  int deepest = 0;
  if (j.is_structured())
    for (const auto& child : j) deepest = std::max(deepest, depth(child));
  return deepest + (j.is_structured() ? 1 : 0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json j = airclay::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (depth(j) > airclay::kMaxJsonDepth + 1) __builtin_trap();
  } catch (const airclay::InputError&) {
  }
  return 0;
}
