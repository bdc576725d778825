// libFuzzer harness: any bytes as a mesh file of each format airclay reads (the first byte picks it).
#include "core/mesh_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".off", ".obj", ".ply", ".stl", ".gltf", ".glb"};
  const auto file = airclay::fuzz::write_input(std::string("input") + kExtensions[data[0] % 6], airclay::fuzz::as_text(data + 1, size - 1));
  airclay::fuzz::read_or_refuse([&] {
    airclay::Mesh mesh;
    airclay::read_mesh(file, mesh);
  });
  return 0;
}
