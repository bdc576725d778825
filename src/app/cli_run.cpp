#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/window_app.hpp"
#include "core/error.hpp"
#include "render/frame.hpp"
#include "render/png.hpp"
#include "scene/autosave.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"

namespace airclay::app {
namespace {

bool has_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

int run_headless(const Scene& loaded, const RunOptions& options, const Size& size) {
  namespace fs = std::filesystem;
  Scene scene = loaded;  // the systems run on a working copy, as in the window
  const fs::path out(options.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out)) throw InputError(out.string() + ": cannot create the output folder");
  HeadlessRenderer renderer({{size.width, size.height}, options.samples, options.device});
  SystemSchedule systems;
  systems.add("bounds", update_bounds_system);
  const CameraState camera = default_camera(scene, double(size.width) / size.height);
  const ViewSettings view = resolve_view_settings(scene, options.view);
  const int frames = options.frames < 0 ? 1 : options.frames;
  std::vector<double> frame_ms;
  std::vector<std::string> files;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    systems.run(scene, 1.0 / 60.0);
    const RgbaImage image = renderer.render(scene, camera, RenderOptions{}, view);
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", i);
    write_png(image, out / name);
    files.push_back((out / name).string());
  }
  if (options.json) {
    std::cout << nlohmann::json{{"frames", files},
                                {"frame_ms", frame_ms},
                                {"device", renderer.context().device_name()},
                                {"validation_messages", renderer.context().validation_messages()}}
                     .dump()
              << '\n';
  } else {
    std::cout << "airclay: rendered " << frames << " frame(s) of " << options.scene << " on "
              << renderer.context().device_name() << " to " << fs::absolute(out).string() << "/\n";
  }
  return validation_status(renderer.context().validation_messages());
}

}  // namespace

int run_app(RunOptions options) {
  const Size size = parse_size(options.size);
  if (options.frames < -1 || options.frames == 0) throw UsageError("--frames: expected a positive number of frames");
  std::optional<Recoverable> recovered;
  Scene scene;
  if (options.recover) {
    // The newest work a crashed window left, taken without asking.
    if (!options.scene.empty()) throw UsageError("--recover takes no scene: it opens the work the last crash left");
    const std::vector<Recoverable> left = find_recoverable(autosave_root());
    if (left.empty()) throw InputError("nothing to recover: no autosave of a crashed airclay in " + autosave_root().string());
    recovered = left.front();
    scene = recover_scene(*recovered);
    std::cerr << "airclay: recovered the work autosaved at " << recovered->info.saved_at << " ("
              << (recovered->info.document.empty() ? "not saved as a scene yet" : recovered->info.document.string()) << ")\n";
  } else {
    if (options.scene.empty()) options.scene = default_scene_path();
    scene = load_scene(options.scene);
  }
  if (!options.headless && !has_display()) {
    std::cerr << "airclay: no display (DISPLAY is not set): rendering headlessly instead\n";
    options.headless = true;
  }
  if (options.headless && !options.record.empty())
    throw UsageError("--record records the window's hands; it does nothing with --headless");
  if (options.headless && !options.hands.empty())
    throw UsageError("--hands plays in the window; for a headless picture use airclay replay --snapshot");
  if (options.headless && !options.pen.empty()) throw UsageError("--pen plays in the window; it does nothing with --headless");
  if (options.headless && !options.sketch.empty()) throw UsageError("--sketch draws in the window; it does nothing with --headless");
  if (options.headless) return run_headless(scene, options, size);
  WindowOptions window;
  window.opened = options.scene;
  window.recovered = recovered;
  window.width = size.width;
  window.height = size.height;
  window.frames = options.frames;
  window.vsync = !options.no_vsync;
  window.max_fps = options.max_fps;
  window.samples = options.samples;
  window.device = options.device;
  window.view = resolve_view_settings(scene, options.view);
  window.hands = options.hands;
  window.record = options.record;
  window.pen = options.pen;
  window.sketch = options.sketch;
  return run_window(std::move(scene), window);
}

}  // namespace airclay::app
