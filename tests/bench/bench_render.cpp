// Renderer baseline on this machine's device: load + upload + first frame, then steady frame time, at
// 1280 x 720, for bunny00.off (75k faces) and a 1M-face quad mesh.
#include <benchmark/benchmark.h>

#include "bench/synthetic_mesh.hpp"
#include "core/mesh_io.hpp"
#include "modelling/magnet.hpp"
#include "render/mesh_geometry.hpp"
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

// What the window pays on top of the sculpt kernel for every changed frame: the whole mesh is
// re-triangulated for the GPU (the renderer uploads a changed mesh in full).
void BM_SculptGeometryRebuild100k(benchmark::State& state) {
  const Mesh mesh = bench::quad_torus(100000);
  for (auto _ : state) benchmark::DoNotOptimize(build_mesh_geometry(mesh));
  state.counters["vertices"] = double(mesh.n_vertices());
}
BENCHMARK(BM_SculptGeometryRebuild100k)->Unit(benchmark::kMillisecond);

// A sculpt stroke as the window runs it: carve, then a frame (re-upload and draw) at 1280 x 720.
void BM_SculptStrokeFrame100k(benchmark::State& state) {
  auto& r = renderer();
  Scene scene = one_object(bench::quad_torus(100000));
  MeshAsset& asset = *scene.registry.get<MeshComponent>(scene.objects().front())->asset;
  const CameraState camera = default_camera(scene, 1280.0 / 720.0);
  r.render(scene, camera, RenderOptions{});
  size_t i = 0;
  for (auto _ : state) {
    const double a = 0.002 * double(i++);
    apply_magnet(asset.mesh, glm::dmat4(1.0), SphereRegion{{130 * std::cos(a), 8, -130 * std::sin(a)}, 8},
                 MagnetMode::Sculpt);
    ++asset.revision;
    benchmark::DoNotOptimize(r.render(scene, camera, RenderOptions{}));
  }
  state.SetLabel("on " + r.context().device_name());
}
BENCHMARK(BM_SculptStrokeFrame100k)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
