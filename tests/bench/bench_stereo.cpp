// Stereo cost on this machine's device: frame time at 1280 x 720 for a 500k-triangle scene in mono,
// in stereo with both eyes in one multiview pass, and in stereo with two passes (anaglyph output, so
// the composite pass is included). The target: multiview at most 1.3x mono on the CPU
// rasterizer, two-pass about 2x. The grid is off: on lavapipe multiview is only correct for draws that
// need no clipping (docs/architecture.md), and the scene is framed so nothing is clipped.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "bench/synthetic_mesh.hpp"
#include "render/frame.hpp"

namespace airclay {
namespace {

struct Setup {
  HeadlessRenderer renderer{{{1280, 720}, 4, ""}};
  Scene scene;
  CameraState camera;
  Setup() {
    auto asset = std::make_shared<MeshAsset>();
    asset->mesh = bench::quad_torus(250'000);  // 500k triangles
    assign_object(scene.registry, scene.registry.create(), ObjectSpec{"torus", asset, Transform{}, {0.8f, 0.8f, 0.8f}, false});
    camera = default_camera(scene, 1280.0 / 720.0);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void run(benchmark::State& state, OutputMode mode, bool multiview) {
  Setup& s = setup();
  if (multiview) setenv("AIRCLAY_FORCE_MULTIVIEW", "1", 1);
  else unsetenv("AIRCLAY_FORCE_MULTIVIEW");
  ViewSettings view;
  view.stereo.mode = mode;
  view.stereo.multiview = multiview;
  RenderOptions options;
  options.grid = false;
  s.renderer.render(s.scene, s.camera, options, view);  // warm: uploads, eye images
  for (auto _ : state) benchmark::DoNotOptimize(s.renderer.render(s.scene, s.camera, options, view));
 state.SetLabel(std::string(mode == OutputMode::Mono ? "mono" : multiview ? "multiview" : "two-pass") + " on " + s.renderer.context().device_name() +
                 (s.renderer.last_frame().multiview == multiview || mode == OutputMode::Mono ? "" : " (fell back!)"));
}

void BM_Mono(benchmark::State& state) { run(state, OutputMode::Mono, false); }
void BM_StereoMultiview(benchmark::State& state) { run(state, OutputMode::AnaglyphDubois, true); }
void BM_StereoTwoPass(benchmark::State& state) { run(state, OutputMode::AnaglyphDubois, false); }
BENCHMARK(BM_Mono)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_StereoMultiview)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_StereoTwoPass)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
