// libFuzzer harness: any bytes as `airclay deform`'s selection files (vertex labels, vertex indices)
// and its handle transform.
#include "core/deformation_files.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = airclay::fuzz::write_input("selection.txt", airclay::fuzz::as_text(data, size));
  airclay::fuzz::read_or_refuse([&] { airclay::read_vertex_labels(file); });
  airclay::fuzz::read_or_refuse([&] { airclay::read_vertex_indices(file); });
  airclay::fuzz::read_or_refuse([&] { airclay::read_handle_transform(file); });
  return 0;
}
