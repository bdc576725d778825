// Sketching (issue 8's target: the surface updated after adding one curve to a 50-curve network,
// subdivision level 3, under 50 ms): a globe of 54 curves (6 meridians, 4 rings: 30 faces), one
// stroke added across a face, the surface brought up to date. The network's parts timed apart.
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "core/error.hpp"
#include "interaction/sketch_tool.hpp"

#include "modelling/sketch/network_editing.hpp"
#include "modelling/sketch/stroke_fit.hpp"
#include "modelling/sketch/network_faces.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "unit/sketch_strokes.hpp"

namespace airclay {
namespace {

CurveNetwork globe() {
  CurveNetwork network;
  for (const auto& stroke : test::globe_strokes(80, 6, 4)) add_stroke(network, stroke, false);
  return network;
}

// From a node on the equator-side ring across a face to the next meridian's node a ring up.
std::vector<glm::dvec3> diagonal() {
  const double r = 80, lat0 = -M_PI / 2 + M_PI * 2 / 5, lat1 = -M_PI / 2 + M_PI * 3 / 5;
  const glm::dvec3 a(r * std::cos(lat0), r * std::sin(lat0), 0);
  const glm::dvec3 b(r * std::cos(lat1) * std::cos(M_PI / 3), r * std::sin(lat1), r * std::cos(lat1) * std::sin(M_PI / 3));
  std::vector<glm::dvec3> stroke;
  for (int i = 0; i <= 60; ++i) stroke.push_back(glm::normalize(a + (b - a) * (i / 60.0)) * r);  // along the sphere
  return stroke;
}

void BM_SketchAddCurveAndSurface(benchmark::State& state) {
  const CurveNetwork start = globe();
  const std::vector<glm::dvec3> stroke = diagonal();
  const SurfaceOptions options{int(state.range(0)), 4};
  std::size_t faces = 0;
  for (auto _ : state) {
    CurveNetwork network = start;
    add_stroke(network, stroke, false);
    const SketchSurface s = surface_network(network, options);
    faces = s.surface.n_faces();
  }
  state.counters["curves"] = double(start.curves().size());
  state.counters["faces"] = double(faces);
}
BENCHMARK(BM_SketchAddCurveAndSurface)->Arg(3)->Unit(benchmark::kMillisecond);

// The same through a SurfaceBuilder that surfaced the network before the stroke: only the faces
// around the new curve get a new base.
void BM_SketchAddCurveIncremental(benchmark::State& state) {
  const CurveNetwork start = globe();
  const std::vector<glm::dvec3> stroke = diagonal();
  const SurfaceOptions options{int(state.range(0)), 4};
  SurfaceBuilder warm;
  warm.update(start, options);
  std::size_t rebuilt = 0;
  for (auto _ : state) {
    state.PauseTiming();
    SurfaceBuilder builder = warm;
    CurveNetwork network = start;
    state.ResumeTiming();
    add_stroke(network, stroke, false);
    benchmark::DoNotOptimize(builder.update(network, options));
    rebuilt = builder.faces_rebuilt();
  }
  state.counters["faces_rebuilt"] = double(rebuilt);
}
BENCHMARK(BM_SketchAddCurveIncremental)->Arg(3)->Unit(benchmark::kMillisecond);

// The window's own path for the same curve: the stroke ends in the sketch tool (one command), the
// tool's background rebuild is polled for as each window frame polls, the surface goes into the
// scene and the preview's tubes are made again (range 1 = 0: timed to there, what the user waits
// for); then the tool's check of that surface (self-crossings, 2-sided faces, missed curves)
// follows in the background (range 1 = 1: timed until its defects are in too). What the window adds
// past this is drawing and uploading the mesh.
void draw_in(SketchTool& tool, Scene& scene, CommandStack& commands, const std::vector<glm::dvec3>& stroke) {
  tool.begin_stroke();
  for (const glm::dvec3& p : stroke) tool.add_point(p);
  tool.end_stroke(scene, commands);
}

void poll_while(SketchTool& tool, Scene& scene, bool (SketchTool::*busy)() const) {
  tool.poll(scene);
  while ((tool.*busy)()) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    tool.poll(scene);
  }
}

void BM_SketchToolAddCurveAsTheWindowDoes(benchmark::State& state) {
  Scene scene;
  CommandStack commands;
  SketchTool tool;
  tool.modes.levels = int(state.range(0));
  const bool until_checked = state.range(1) != 0;
  for (const auto& stroke : test::globe_strokes(80, 6, 4)) draw_in(tool, scene, commands, stroke);
  poll_while(tool, scene, &SketchTool::computing);
  const std::size_t curves = tool.network().curves().size();
  const std::vector<glm::dvec3> stroke = diagonal();
  for (auto _ : state) {
    draw_in(tool, scene, commands, stroke);
    poll_while(tool, scene, &SketchTool::rebuilding);
    benchmark::DoNotOptimize(tool.preview(scene));
    if (until_checked) poll_while(tool, scene, &SketchTool::computing);
    state.PauseTiming();
    poll_while(tool, scene, &SketchTool::computing);
    if (!tool.surface() || !tool.checked() || !tool.defects().empty()) state.SkipWithError("the globe's surface is missing or not sound");
    commands.undo(scene);
    poll_while(tool, scene, &SketchTool::computing);
    benchmark::DoNotOptimize(tool.preview(scene));
    state.ResumeTiming();
  }
  state.counters["curves"] = double(curves);
}
BENCHMARK(BM_SketchToolAddCurveAsTheWindowDoes)->ArgNames({"levels", "checked"})->Args({3, 0})->Args({3, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SketchAddStroke(benchmark::State& state) {
  const CurveNetwork start = globe();
  const std::vector<glm::dvec3> stroke = diagonal();
  for (auto _ : state) {
    CurveNetwork network = start;
    benchmark::DoNotOptimize(add_stroke(network, stroke, false));
  }
}
BENCHMARK(BM_SketchAddStroke)->Unit(benchmark::kMillisecond);

void BM_SketchFindFaces(benchmark::State& state) {
  CurveNetwork network = globe();
  add_stroke(network, diagonal(), false);
  for (auto _ : state) benchmark::DoNotOptimize(find_faces(network));
}
BENCHMARK(BM_SketchFindFaces)->Unit(benchmark::kMillisecond);

// A stroke's P-spline fit, `samples` 2 mm steps of a wandering 3D stroke with a 0.5 mm tremor, to
// 0.2 mm, through the banded normal equations (docs/benchmarks.md: against the dense m x n system
// they replaced, one fit each on 2026-12-25, 12 to 19 times faster).
void BM_SketchFitStroke(benchmark::State& state) {
  std::vector<glm::dvec3> points;
  for (int i = 0; i <= int(state.range(0)); ++i) {
    const double s = i * 2.0, a = s / 40.0;
    points.push_back({s * 0.3 + 30 * std::cos(a), 30 * std::sin(a), 20 * std::sin(a / 3) + 0.5 * std::sin(s / 3)});
  }
  StrokeFitOptions options;
  options.tolerance_mm = 0.2;
  std::size_t control = 0;
  for (auto _ : state) control = fit_stroke(points, options).curve.control_points().size();
  state.counters["control_points"] = double(control);
}
BENCHMARK(BM_SketchFitStroke)->Arg(500)->Arg(2000)->Arg(8000)->Arg(32000)->Unit(benchmark::kMillisecond);

// Issue 30's bound: a thousand scribbled strokes (thousands of curves, faces through their nodes
// many times) are surfaced or refused within about a second, never searched for minutes.
void BM_SketchScribbleRefused(benchmark::State& state) {
  CurveNetwork network;
  for (const auto& stroke : test::scribble_strokes(int(state.range(0)), 3)) add_stroke(network, stroke, false);
  bool refused = false;
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(find_faces(network));
    } catch (const InputError&) {
      refused = true;
    }
  }
  state.counters["curves"] = double(network.curves().size());
  state.counters["refused"] = refused;
}
BENCHMARK(BM_SketchScribbleRefused)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SketchScribbleStrokes(benchmark::State& state) {
  const auto strokes = test::scribble_strokes(int(state.range(0)), 3);
  std::size_t curves = 0;
  for (auto _ : state) {
    CurveNetwork network;
    for (const auto& stroke : strokes) add_stroke(network, stroke, false);
    curves = network.curves().size();
  }
  state.counters["curves"] = double(curves);
}
BENCHMARK(BM_SketchScribbleStrokes)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
