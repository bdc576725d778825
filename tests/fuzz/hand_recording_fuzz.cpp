// libFuzzer harness: any bytes as a hand recording (JSON Lines of hand frames).
#include "fuzz_input.hpp"
#include "input/hand_recording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = airclay::fuzz::write_input("hands.jsonl", airclay::fuzz::as_text(data, size));
  airclay::fuzz::read_or_refuse([&] { airclay::read_hand_recording(file); });
  return 0;
}
