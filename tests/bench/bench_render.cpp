// Renderer baseline on this machine's device: load + upload + first frame, then steady frame time, at
// 1280 x 720, for bunny00.off (75k faces) and a 1M-face quad mesh.
#include <benchmark/benchmark.h>

#include "bench/synthetic_mesh.hpp"
#include "core/mesh_io.hpp"
#include "render/frame.hpp"
#include "scene/scene_file.hpp"

namespace airclay {
namespace {

Scene one_object(Mesh mesh) {
  Scene scene;
  auto asset = std::make_shared<MeshAsset>();
  asset->mesh = std::move(mesh);
  assign_object(scene.registry, scene.registry.create(), ObjectSpec{"m", asset, Transform{}, {0.8f, 0.8f, 0.8f}, false});
  return scene;
}

Scene load(int which) {
  if (which == 0) return load_scene(std::string(AIRCLAY_CGAL_DATA) + "/bunny00.off");
  return one_object(bench::quad_torus(1'000'000));
}
const char* label(int which) { return which == 0 ? "bunny00 (75k tris)" : "quad torus (1M quads)"; }

HeadlessRenderer& renderer() {
  static HeadlessRenderer r({{1280, 720}, 4, ""});
  return r;
}

// From the file (or generator) to the first finished frame, with a fresh scene renderer each time.
void BM_LoadUploadFirstFrame(benchmark::State& state) {
  auto& r = renderer();
  for (auto _ : state) {
    const Scene scene = load(int(state.range(0)));
    OffscreenTarget target(r.context(), {1280, 720}, r.context().clamp_samples(4));
    Viewer fresh(r.context(), target.format());
    fresh.render(target, scene, default_camera(scene, 1280.0 / 720.0), ViewSettings{}, RenderOptions{});
  }
  state.SetLabel(label(int(state.range(0))));
}
BENCHMARK(BM_LoadUploadFirstFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// A steady frame: everything uploaded, draw and read back.
void BM_FrameTime(benchmark::State& state) {
  auto& r = renderer();
  const Scene scene = load(int(state.range(0)));
  const CameraState camera = default_camera(scene, 1280.0 / 720.0);
  r.render(scene, camera, RenderOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(r.render(scene, camera, RenderOptions{}));
  state.SetLabel(std::string(label(int(state.range(0)))) + " on " + r.context().device_name());
}
BENCHMARK(BM_FrameTime)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
