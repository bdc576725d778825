// libFuzzer harness: any bytes as a scene file, beside two small meshes its objects may name
// ("cube.obj", "prism.off").
#include "fuzz_input.hpp"
#include "scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool meshes = [] {
    for (const char* name : {"cube.obj", "prism.off"})
      std::filesystem::copy_file(std::filesystem::path(AIRCLAY_ASSET_DIR) / name, airclay::fuzz::scratch_folder() / name,
                                 std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)meshes;
  const auto file = airclay::fuzz::write_input("scene.json", airclay::fuzz::as_text(data, size));
  airclay::fuzz::read_or_refuse([&] { airclay::load_scene(file); });
  return 0;
}
