// libFuzzer harness: any bytes as a mesh file of each format airclay reads. A bad file must end in
// InputError (the one-line message the CLI prints); anything else - a crash, a sanitizer report, another
// exception, a hang past libFuzzer's timeout - is a finding. The first byte picks the format.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".off", ".obj", ".ply", ".stl", ".gltf", ".glb"};
  static const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("airclay_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (std::string("input") + kExtensions[data[0] % 6]);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  try {
    airclay::Mesh mesh;
    airclay::read_mesh(file, mesh);
  } catch (const airclay::InputError&) {
  }
  return 0;
}
