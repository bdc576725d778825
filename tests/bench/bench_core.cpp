// Mesh core: reading a real mesh, measuring it, building its faces (one pass against add_face) and the
// face BVH up to 1M faces.
#include <benchmark/benchmark.h>

#include "bench/synthetic_mesh.hpp"
#include "core/bvh.hpp"
#include "core/mesh_build.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"

namespace airclay {

static void BM_ReadBunny(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/bunny00.off"));
}
BENCHMARK(BM_ReadBunny)->Unit(benchmark::kMillisecond);

static void BM_MeshStatsBunny(benchmark::State& state) {
  const Mesh mesh = read_mesh(std::string(AIRCLAY_CGAL_DATA) + "/bunny00.off");
  for (auto _ : state) benchmark::DoNotOptimize(mesh_stats(mesh));
}
BENCHMARK(BM_MeshStatsBunny)->Unit(benchmark::kMillisecond);

static void BM_BvhBuild(benchmark::State& state) {
  const Mesh mesh = bench::quad_torus(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(FaceBvh(mesh));
  state.counters["faces"] = double(mesh.n_faces());
  state.counters["triangles"] = double(FaceBvh(mesh).triangle_count());
}
BENCHMARK(BM_BvhBuild)->Arg(75'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// A mesh's faces from a list of polygons: one pass (core/mesh_build) against OpenMesh's add_face, the
// peer, each with its normals (what a Boolean's result or a sketch surface needs).
static void BM_FacesInOnePass(benchmark::State& state) {
  const Mesh mesh = bench::quad_torus(std::size_t(state.range(0)));
  const PolygonFaces faces = polygon_faces_of(mesh);
  for (auto _ : state) {
    Mesh out;
    out.reserve(mesh.n_vertices(), mesh.n_edges(), mesh.n_faces());
    for (auto v : mesh.vertices()) out.add_vertex(mesh.point(v));
    add_polygon_faces(out, faces);
    benchmark::DoNotOptimize(out);
  }
  state.counters["faces"] = double(mesh.n_faces());
}
BENCHMARK(BM_FacesInOnePass)->Arg(28'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

static void BM_FacesByAddFace(benchmark::State& state) {
  const Mesh mesh = bench::quad_torus(std::size_t(state.range(0)));
  const PolygonFaces faces = polygon_faces_of(mesh);
  std::vector<Mesh::VertexHandle> corners;
  for (auto _ : state) {
    Mesh out;
    out.reserve(mesh.n_vertices(), mesh.n_edges(), mesh.n_faces());
    for (auto v : mesh.vertices()) out.add_vertex(mesh.point(v));
    for (std::size_t f = 0; f < faces.size(); ++f) {
      corners.clear();
      for (int v : faces[f]) corners.push_back(Mesh::VertexHandle(v));
      out.add_face(corners);
    }
    out.update_normals();
    benchmark::DoNotOptimize(out);
  }
  state.counters["faces"] = double(mesh.n_faces());
}
BENCHMARK(BM_FacesByAddFace)->Arg(28'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

static void BM_BvhRayCast(benchmark::State& state) {
  const Mesh mesh = bench::quad_torus(1'000'000);
  const FaceBvh bvh(mesh);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const double a = 0.001 * double(i++);
    Ray ray;
    ray.origin = Vec3(0, 500, 0);
    ray.direction = Vec3(100 * std::cos(a), -500, -100 * std::sin(a));
    hits += bvh.ray_cast(ray).has_value();
  }
  state.counters["hit_rate"] = double(hits) / double(i);
}
BENCHMARK(BM_BvhRayCast);

}  // namespace airclay

BENCHMARK_MAIN();
