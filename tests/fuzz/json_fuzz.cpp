// libFuzzer harness: any bytes through parse_json (every JSON reader's parser); a good document must
// come back no deeper than the bound.
#include "core/json_text.hpp"
#include "fuzz_input.hpp"

namespace {
int depth(const nlohmann::json& j) {
  int deepest = 0;
  if (j.is_structured())
    for (const auto& child : j) deepest = std::max(deepest, depth(child));
  return deepest + (j.is_structured() ? 1 : 0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  airclay::fuzz::read_or_refuse([&] {
    const nlohmann::json j = airclay::parse_json(std::string(airclay::fuzz::as_text(data, size)), "fuzz.json");
    if (depth(j) > airclay::kMaxJsonDepth + 1) __builtin_trap();
  });
  return 0;
}
