// Booleans against the named peer, CGAL 5.5's corefinement (Epick), in the same run: two unit
// spheres offset by (0.5, 0.3, 0.2), triangulated cube-spheres of about 8k, 32k, 131k and 524k
// triangles each (CGAL gets the same triangles); and quad spheres, where airclay keeps the quads and
// CGAL gets a triangulated copy (its triangulation timed apart).
#include <benchmark/benchmark.h>

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <array>
#include <cmath>
#include <functional>

#include "heap_peak.hpp"
#include "modelling/boolean.hpp"
#include "modelling/rounding_snap.hpp"
#include "modelling/self_intersection.hpp"
#include "peer/cgal_mesh.hpp"

namespace airclay {
namespace {

using peer::CgalMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

// A unit sphere from a cube's faces cut into n x n quads (triangulated when asked), centred at c.
Mesh cube_sphere(int n, Vec3 c, bool triangles) {
  Mesh m;
  std::map<std::array<long, 3>, Mesh::VertexHandle> index;
  auto vertex = [&](std::array<double, 3> p) {
    const std::array<long, 3> key{std::lround(p[0] * n), std::lround(p[1] * n), std::lround(p[2] * n)};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return index[key] = m.add_vertex(Vec3(p[0] / l, p[1] / l, p[2] / l) + c);
  };
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      int u = (axis + 1) % 3, w = (axis + 2) % 3;
      if (sign < 0) std::swap(u, w);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          Mesh::VertexHandle q[4];
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            std::array<double, 3> p{};
            p[axis] = sign;
            p[u] = -1 + 2.0 * (i + di[k]) / n;
            p[w] = -1 + 2.0 * (j + dj[k]) / n;
            q[k] = vertex(p);
          }
          if (triangles) {
            m.add_face(q[0], q[1], q[2]);
            m.add_face(q[0], q[2], q[3]);
          } else {
            m.add_face(q[0], q[1], q[2], q[3]);
          }
        }
    }
  return m;
}

CgalMesh to_cgal(const Mesh& m) { return peer::to_cgal(m, false); }

int side_for(std::int64_t triangles) { return int(std::lround(std::sqrt(double(triangles) / 12.0))); }

void label(benchmark::State& state, const Mesh& a) {
  state.counters["faces_each"] = double(a.n_faces());
}

// One more run, untimed, for the most heap the work holds at once.
void peak_memory(benchmark::State& state, const std::function<void()>& fn) {
  state.counters["peak_MiB"] = double(bench::peak_heap_bytes(fn)) / (1024.0 * 1024.0);
}

void BM_AirclayBooleanAllFour_Triangles(benchmark::State& state) {
  const int n = side_for(state.range(0));
  const Mesh a = cube_sphere(n, Vec3(0, 0, 0), true), b = cube_sphere(n, Vec3(0.5, 0.3, 0.2), true);
  for (auto _ : state) benchmark::DoNotOptimize(boolean_all(a, b));
  label(state, a);
  peak_memory(state, [&] { benchmark::DoNotOptimize(boolean_all(a, b)); });
}

void BM_AirclayUnion_Triangles(benchmark::State& state) {
  const int n = side_for(state.range(0));
  const Mesh a = cube_sphere(n, Vec3(0, 0, 0), true), b = cube_sphere(n, Vec3(0.5, 0.3, 0.2), true);
  for (auto _ : state) benchmark::DoNotOptimize(boolean(a, b, BooleanOp::Union));
  label(state, a);
  peak_memory(state, [&] { benchmark::DoNotOptimize(boolean(a, b, BooleanOp::Union)); });
}

void BM_CgalCorefineUnion_Triangles(benchmark::State& state) {
  const int n = side_for(state.range(0));
  const CgalMesh a = to_cgal(cube_sphere(n, Vec3(0, 0, 0), true)), b = to_cgal(cube_sphere(n, Vec3(0.5, 0.3, 0.2), true));
  for (auto _ : state) {
    state.PauseTiming();
    CgalMesh a2 = a, b2 = b, out;  // corefinement changes its inputs
    state.ResumeTiming();
    benchmark::DoNotOptimize(PMP::corefine_and_compute_union(a2, b2, out));
  }
  state.counters["faces_each"] = double(a.number_of_faces());
  CgalMesh a2 = a, b2 = b;
  peak_memory(state, [&] {
    CgalMesh out;
    benchmark::DoNotOptimize(PMP::corefine_and_compute_union(a2, b2, out));
  });
}

// The peer for all four results: CGAL's corefinement asked for the four outputs at once (one
// corefinement, four meshes), for its time and its peak beside ours.
void cgal_all_four(CgalMesh& a, CgalMesh& b) {
  CgalMesh out[4];
  const std::array<boost::optional<CgalMesh*>, 4> outputs{&out[0], &out[1], &out[2], &out[3]};
  const std::array<bool, 4> made = PMP::corefine_and_compute_boolean_operations(a, b, outputs);
  benchmark::DoNotOptimize(made);
}

void BM_CgalCorefineAllFour_Triangles(benchmark::State& state) {
  const int n = side_for(state.range(0));
  const CgalMesh a = to_cgal(cube_sphere(n, Vec3(0, 0, 0), true)), b = to_cgal(cube_sphere(n, Vec3(0.5, 0.3, 0.2), true));
  for (auto _ : state) {
    state.PauseTiming();
    CgalMesh a2 = a, b2 = b;  // corefinement changes its inputs
    state.ResumeTiming();
    cgal_all_four(a2, b2);
  }
  state.counters["faces_each"] = double(a.number_of_faces());
  CgalMesh a2 = a, b2 = b;
  peak_memory(state, [&] { cgal_all_four(a2, b2); });
}

void BM_AirclayBooleanAllFour_Quads(benchmark::State& state) {
  const int n = int(std::lround(std::sqrt(double(state.range(0)) / 6.0)));
  const Mesh a = cube_sphere(n, Vec3(0, 0, 0), false), b = cube_sphere(n, Vec3(0.5, 0.3, 0.2), false);
  for (auto _ : state) benchmark::DoNotOptimize(boolean_all(a, b));
  label(state, a);
  peak_memory(state, [&] { benchmark::DoNotOptimize(boolean_all(a, b)); });
}

void BM_AirclayUnion_Quads(benchmark::State& state) {
  const int n = int(std::lround(std::sqrt(double(state.range(0)) / 6.0)));
  const Mesh a = cube_sphere(n, Vec3(0, 0, 0), false), b = cube_sphere(n, Vec3(0.5, 0.3, 0.2), false);
  for (auto _ : state) benchmark::DoNotOptimize(boolean(a, b, BooleanOp::Union));
  label(state, a);
  peak_memory(state, [&] { benchmark::DoNotOptimize(boolean(a, b, BooleanOp::Union)); });
}

// CGAL works on triangles: the triangulation is part of its cost on the quad spheres.
void cgal_triangulated_quads(benchmark::State& state, const std::function<void(CgalMesh&, CgalMesh&)>& boolean) {
  const int n = int(std::lround(std::sqrt(double(state.range(0)) / 6.0)));
  const CgalMesh a = to_cgal(cube_sphere(n, Vec3(0, 0, 0), false)), b = to_cgal(cube_sphere(n, Vec3(0.5, 0.3, 0.2), false));
  auto run = [&](CgalMesh& a2, CgalMesh& b2) {
    PMP::triangulate_faces(a2);
    PMP::triangulate_faces(b2);
    boolean(a2, b2);
  };
  for (auto _ : state) {
    state.PauseTiming();
    CgalMesh a2 = a, b2 = b;
    state.ResumeTiming();
    run(a2, b2);
  }
  state.counters["faces_each"] = double(a.number_of_faces());
  CgalMesh a2 = a, b2 = b;
  peak_memory(state, [&] { run(a2, b2); });
}

void BM_CgalTriangulateAndCorefineUnion_Quads(benchmark::State& state) {
  cgal_triangulated_quads(state, [](CgalMesh& a, CgalMesh& b) {
    CgalMesh out;
    benchmark::DoNotOptimize(PMP::corefine_and_compute_union(a, b, out));
  });
}

void BM_CgalTriangulateAndCorefineAllFour_Quads(benchmark::State& state) { cgal_triangulated_quads(state, cgal_all_four); }

// What a Boolean the inputs leave undecided pays before it is tried again: coordinates a rounding
// apart made one (modelling/rounding_snap.hpp). Here nothing moves: every coordinate is looked at.
void BM_RoundingSnap_Quads(benchmark::State& state) {
  const int n = int(std::lround(std::sqrt(double(state.range(0)) / 6.0)));
  const Mesh a = cube_sphere(n, Vec3(0, 0, 0), false), b = cube_sphere(n, Vec3(0.5, 0.3, 0.2), false);
  for (auto _ : state) benchmark::DoNotOptimize(snap_rounding_apart(a, b));
  label(state, a);
}
BENCHMARK(BM_RoundingSnap_Quads)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// What `airclay boolean` adds before the Boolean: checking that the inputs do not cross themselves.
void BM_SelfIntersectionCheck_Triangles(benchmark::State& state) {
  const Mesh a = cube_sphere(side_for(state.range(0)), Vec3(0, 0, 0), true);
  for (auto _ : state) benchmark::DoNotOptimize(find_self_intersection(a));
  label(state, a);
}

BENCHMARK(BM_SelfIntersectionCheck_Triangles)->Arg(131072)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayBooleanAllFour_Triangles)->Arg(8192)->Arg(32768)->Arg(131072)->Arg(524288)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayUnion_Triangles)->Arg(8192)->Arg(32768)->Arg(131072)->Arg(524288)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalCorefineUnion_Triangles)->Arg(8192)->Arg(32768)->Arg(131072)->Arg(524288)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalCorefineAllFour_Triangles)->Arg(8192)->Arg(32768)->Arg(131072)->Arg(524288)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayBooleanAllFour_Quads)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AirclayUnion_Quads)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalTriangulateAndCorefineUnion_Quads)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalTriangulateAndCorefineAllFour_Quads)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
