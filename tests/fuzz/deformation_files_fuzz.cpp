// libFuzzer harness: any bytes as `airclay deform`'s selection files (vertex labels, vertex indices)
// and its handle transform.
#include "core/deformation_files.hpp"
#include "core/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = airclay::fuzz::write_input("selection.txt", airclay::fuzz::as_text(data, size));
  try {
    airclay::read_vertex_labels(file);
  } catch (const airclay::InputError&) {
  }
  try {
    airclay::read_vertex_indices(file);
  } catch (const airclay::InputError&) {
  }
  try {
    airclay::read_handle_transform(file);
  } catch (const airclay::InputError&) {
  }
  return 0;
}
