// libFuzzer harness: any bytes as a curve network (`airclay surface`'s input), read as a network and
// as drawn strokes.
#include "fuzz_input.hpp"
#include "modelling/sketch/network_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = airclay::fuzz::write_input("curves.json", airclay::fuzz::as_text(data, size));
  airclay::fuzz::read_or_refuse([&] { airclay::read_curve_network(file); });
  airclay::fuzz::read_or_refuse([&] { airclay::read_drawn_strokes(file); });
  return 0;
}
