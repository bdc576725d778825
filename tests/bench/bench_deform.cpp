// Deformation against the named peer, CGAL 5.5's Surface_mesh_deformation (ARAP, cotangent weights), in
// the same run: set-up (factorisation) and the work per handle position, on the deformation survey's
// bar, cylinder, cactus and plane (their .sel regions and .def transforms), CGAL's dino (the 15 %
// lowest in x fixed, the 15 % highest the handle, moved up by a tenth of its size), elephant, camel,
// armadillo, refined elephant and the armadillo Loop-subdivided once (104k vertices) (the lowest tenth
// of the height fixed, the highest lifted by a fifth of it).
#include <benchmark/benchmark.h>

#include <CGAL/Surface_mesh_deformation.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "core/deformation_files.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_proxy.hpp"
#include "modelling/live_drag.hpp"
#include "peer/cgal_mesh.hpp"

#ifndef AIRCLAY_SHARED_DATA
#error "AIRCLAY_SHARED_DATA must name ../shared/data"
#endif

namespace airclay {
namespace {

struct Case {
  Mesh mesh;
  std::vector<int> labels;  // 0 fixed, 1 free, 2 handle
  glm::dmat4 transform{1.0};
};

const char* kNames[] = {"bar", "cylinder", "cactus", "plane", "dino", "elephant", "camel", "armadillo",
                        "refined_elephant", "armadillo_loop"};

// One Loop subdivision (OpenMesh's): CGAL's armadillo at 104k vertices.
Mesh loop_subdivided(const Mesh& mesh) {
  struct Traits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
  };
  using Tri = OpenMesh::TriMesh_ArrayKernelT<Traits>;
  Tri tri;
  for (auto v : mesh.vertices()) tri.add_vertex(mesh.point(v));
  for (auto f : mesh.faces()) {
    std::vector<Tri::VertexHandle> corners;
    for (auto v : mesh.fv_range(f)) corners.emplace_back(v.idx());
    tri.add_face(corners);
  }
  OpenMesh::Subdivider::Uniform::LoopT<Tri> loop;
  loop.attach(tri);
  loop(1);
  loop.detach();
  Mesh out;
  for (auto v : tri.vertices()) out.add_vertex(tri.point(v));
  for (auto f : tri.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    for (auto v : tri.fv_range(f)) corners.emplace_back(v.idx());
    out.add_face(corners);
  }
  return out;
}

Case load(int which) {
  Case c;
  const std::string name = kNames[which];
  if (which >= 5) {  // the lowest tenth of the height fixed, the highest lifted by a fifth
    c.mesh = name == "armadillo_loop" ? loop_subdivided(read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/armadillo.off"))
                                      : read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/" + name + ".off");
    const Bounds b = mesh_bounds(c.mesh);
    const double h = b.max[1] - b.min[1];
    for (auto v : c.mesh.vertices()) {
      const double y = c.mesh.point(v)[1];
      c.labels.push_back(y < b.min[1] + 0.1 * h ? 0 : y > b.max[1] - 0.1 * h ? 2 : 1);
    }
    c.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.2 * h, 0));
    return c;
  }
  if (name == "dino") {
    c.mesh = read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/dino.off");
    const Bounds b = mesh_bounds(c.mesh);
    const double w = b.max[0] - b.min[0];
    for (auto v : c.mesh.vertices()) {
      const double x = c.mesh.point(v)[0];
      c.labels.push_back(x < b.min[0] + 0.15 * w ? 0 : x > b.max[0] - 0.15 * w ? 2 : 1);
    }
    c.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.1 * w, 0));
    return c;
  }
  const std::string dir = std::string(AIRCLAY_SHARED_DATA) + "/deformation-survey/";
  c.mesh = read_mesh(dir + name + ".off");
  c.labels = read_vertex_labels(dir + name + ".sel");
  c.transform = read_handle_transform(dir + name + ".def");
  return c;
}

std::vector<int> with_label(const Case& c, int label) {
  std::vector<int> out;
  for (std::size_t v = 0; v < c.labels.size(); ++v)
    if (c.labels[v] == label) out.push_back(int(v));
  return out;
}

DeformationOptions options(bool detail, DeformationEnergy energy = DeformationEnergy::Bending,
                           DeformationSolver solver = DeformationSolver::Direct) {
  DeformationOptions o{energy};
  o.detail = detail;
  o.max_iterations = 10;
  o.tolerance = 0;  // exactly ten alternations, as CGAL's ten ARAP iterations
  o.solver = solver;
  return o;
}

// The application's model (total energy, detail constraints), solved directly or by CG.
DeformationOptions live_options(int solver) {
  return options(true, DeformationEnergy::Total, solver ? DeformationSolver::ConjugateGradient : DeformationSolver::Direct);
}
const char* kSolverNames[] = {"direct", "cg"};

void BM_AirclaySetup(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  const auto fixed = with_label(c, 0), handle = with_label(c, 2);
  for (auto _ : state) benchmark::DoNotOptimize(Deformer(c.mesh, fixed, handle, options(true)));
  state.SetLabel(kNames[state.range(0)]);
  state.counters["vertices"] = double(c.mesh.n_vertices());
}

void BM_AirclayLinearUpdate(benchmark::State& state) {  // one handle position, linear constraints
  const Case c = load(int(state.range(0)));
  const Deformer d(c.mesh, with_label(c, 0), with_label(c, 2), options(false));
  for (auto _ : state) benchmark::DoNotOptimize(d.deform(c.transform));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_AirclayDetailUpdate10(benchmark::State& state) {  // one handle position, ten alternations
  const Case c = load(int(state.range(0)));
  const Deformer d(c.mesh, with_label(c, 0), with_label(c, 2), options(true));
  for (auto _ : state) benchmark::DoNotOptimize(d.deform(c.transform));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_AirclayTotalSetup(benchmark::State& state) {  // the application's set-up, factorisation or CG's matrix
  const Case c = load(int(state.range(0)));
  const auto fixed = with_label(c, 0), handle = with_label(c, 2);
  for (auto _ : state) benchmark::DoNotOptimize(Deformer(c.mesh, fixed, handle, live_options(int(state.range(1)))));
  state.SetLabel(std::string(kNames[state.range(0)]) + " " + kSolverNames[state.range(1)]);
}

// One frame of a drag, as the deformation tool runs it: the handle a sixtieth further along its .def
// motion (back to the start every second), then kLiveAlternations detail alternations from the last frame.
void BM_AirclayLiveUpdate(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  const Deformer d(c.mesh, with_label(c, 0), with_label(c, 2), live_options(int(state.range(1))));
  DeformationDrag drag;
  int frame = 0;
  for (auto _ : state) {
    const double f = double(frame++ % 60 + 1) / 60;
    benchmark::DoNotOptimize(d.update(partial_motion(c.transform, f), drag, kLiveAlternations));
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + " " + kSolverNames[state.range(1)]);
}

using CgalMesh = peer::CgalMesh;
using CgalDeformation = CGAL::Surface_mesh_deformation<CgalMesh>;

void cgal_regions(const Case& c, CgalDeformation& d) {
  for (std::size_t v = 0; v < c.labels.size(); ++v)
    if (c.labels[v] != 0) d.insert_roi_vertex(CgalMesh::Vertex_index(std::uint32_t(v)));
  for (std::size_t v = 0; v < c.labels.size(); ++v)
    if (c.labels[v] == 2) d.insert_control_vertex(CgalMesh::Vertex_index(std::uint32_t(v)));
}

void set_targets(const Case& c, CgalDeformation& d) {
  for (std::size_t v = 0; v < c.labels.size(); ++v)
    if (c.labels[v] == 2) {
      const Vec3 p = c.mesh.point(Mesh::VertexHandle(int(v)));
      const glm::dvec3 q(c.transform * glm::dvec4(p[0], p[1], p[2], 1.0));
      d.set_target_position(CgalMesh::Vertex_index(std::uint32_t(v)), peer::Kernel::Point_3(q.x, q.y, q.z));
    }
}

void BM_CgalArapSetup(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  CgalMesh m = peer::to_cgal(c.mesh, false);
  for (auto _ : state) {
    CgalDeformation d(m);
    cgal_regions(c, d);
    benchmark::DoNotOptimize(d.preprocess());
  }
  state.SetLabel(kNames[state.range(0)]);
}

// CGAL's ARAP from the rest shape each run, `iterations` at most or to its relative energy change
// `tolerance`: the set-up and the reset are outside the time.
void time_cgal_deform(benchmark::State& state, unsigned iterations, double tolerance) {
  const Case c = load(int(state.range(0)));
  CgalMesh m = peer::to_cgal(c.mesh, false);
  CgalDeformation d(m);
  cgal_regions(c, d);
  d.preprocess();
  set_targets(c, d);
  for (auto _ : state) {
    d.deform(iterations, tolerance);
    state.PauseTiming();
    d.reset();  // back to the rest shape, so every run does the same work
    state.ResumeTiming();
  }
  state.SetLabel(kNames[state.range(0)]);
}

void BM_CgalArapDeform10(benchmark::State& state) { time_cgal_deform(state, 10, 0.0); }

// To convergence from rest (set-up excluded): ours to a largest vertex move of 1e-5 of the size, CGAL's
// ARAP to its relative energy change of 1e-6; the alternations it took are a counter.
void BM_AirclayConverged(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  DeformationOptions o;
  o.detail = true;
  o.tolerance = 1e-5;
  o.max_iterations = 500;
  const Deformer d(c.mesh, with_label(c, 0), with_label(c, 2), o);
  DeformationReport report;
  for (auto _ : state) benchmark::DoNotOptimize(d.deform(c.transform, &report));
  state.counters["alternations"] = report.iterations;
  state.SetLabel(kNames[state.range(0)]);
}

void BM_CgalArapConverged(benchmark::State& state) { time_cgal_deform(state, 500, 1e-6); }

// One frame of a drag through the proxy (LiveDrag, as the deformation tool runs it on a mesh above
// kProxyAbove vertices): the handle a sixtieth further along its lift each frame, back to the start
// every second.
void BM_AirclayProxyFrame(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  DeformationOptions o;
  o.detail = true;
  LiveDrag live(std::make_shared<const ProxyDeformer>(c.mesh, with_label(c, 0), with_label(c, 2), o), nullptr);
  int frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(live.frame(partial_motion(c.transform, double(frame++ % 60 + 1) / 60)));
  state.SetLabel(kNames[state.range(0)]);
  state.counters["vertices"] = double(c.mesh.n_vertices());
}

void BM_AirclayProxySetup(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  DeformationOptions o;
  o.detail = true;
  for (auto _ : state) benchmark::DoNotOptimize(ProxyDeformer(c.mesh, with_label(c, 0), with_label(c, 2), o));
  state.SetLabel(kNames[state.range(0)]);
}

// The hand stops: a 60-frame lift at 60 Hz through the proxy, then the handle held, frames still at
// 60 Hz for 3 s; counters: the time from the stop after which every frame's shape is within 1 % of the
// size of the full solve converged (1e-6), at the worst vertex and on average (0: from the stop), the
// worst vertex's distance at the end, and the slowest still frame. One run (real time: the full
// solve's steps run on their own thread).
void BM_AirclayStopToOnePercent(benchmark::State& state) {
  const Case c = load(int(state.range(0)));
  DeformationOptions o;
  o.detail = true;
  const auto fixed = with_label(c, 0), handle = with_label(c, 2);
  DeformationOptions tight = o;
  tight.tolerance = 1e-6;
  tight.max_iterations = 500;
  const std::vector<Vec3> exact = Deformer(c.mesh, fixed, handle, tight).deform(c.transform);
  const Bounds b = mesh_bounds(c.mesh);
  const double size = glm::length(to_glm(b.size()));
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  for (auto _ : state) {
    LiveDrag live(std::make_shared<const ProxyDeformer>(c.mesh, fixed, handle, o), std::make_shared<const Deformer>(c.mesh, fixed, handle, o));
    auto at_60_hz = [](Clock::time_point t) { std::this_thread::sleep_until(t + std::chrono::microseconds(16667)); };
    for (int k = 1; k <= 60; ++k) {
      const auto t = Clock::now();
      live.frame(partial_motion(c.transform, k / 60.0));
      at_60_hz(t);
    }
    const auto stop = Clock::now();
    // For 3 s after the stop: from when on every frame is within 1 % (worst vertex; mean).
    double worst_from = 0, mean_from = 0, slowest = 0, worst = 0, mean = 0;
    while (ms(stop) < 3000) {
      const auto t = Clock::now();
      const std::vector<Vec3>& shown = live.frame(c.transform);
      slowest = std::max(slowest, ms(t));
      worst = mean = 0;
      for (std::size_t v = 0; v < exact.size(); ++v) {
        const double d = (shown[v] - exact[v]).norm() / size;
        worst = std::max(worst, d), mean += d / double(exact.size());
      }
      if (mean >= 0.01) mean_from = ms(stop);
      if (worst >= 0.01) worst_from = ms(stop);
      at_60_hz(t);
    }
    state.counters["ms_to_1pct_worst"] = worst_from;  // 3000 or so: not within 1 % by then
    state.counters["ms_to_1pct_mean"] = mean_from;
    state.counters["worst_after_3s"] = worst;
    state.counters["slowest_still_frame_ms"] = slowest;
  }
  state.SetLabel(kNames[state.range(0)]);
}

void BM_CgalArapDeform2(benchmark::State& state) { time_cgal_deform(state, 2, 0.0); }

BENCHMARK(BM_AirclayProxyFrame)->DenseRange(7, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayProxySetup)->DenseRange(7, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayStopToOnePercent)->DenseRange(7, 9)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalArapDeform2)->DenseRange(7, 9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayConverged)->DenseRange(4, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalArapConverged)->DenseRange(4, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclaySetup)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalArapSetup)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayLinearUpdate)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayDetailUpdate10)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalArapDeform10)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayTotalSetup)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayTotalSetup)->ArgsProduct({{7, 8, 9}, {0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayLiveUpdate)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {0}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
