// The pen's video chain per frame pair at 640 x 480 (the target: at least 120 pairs a second on
// one core), on frames from the synthetic rig (pen at 50 cm, all LEDs lit, sensor noise), and its parts:
// blobs in one frame, the rest (matching, triangulation, identification, tip).
#include <benchmark/benchmark.h>

#include <random>

#include "input/pen/pen_tracker.hpp"

namespace airclay {
namespace {

FramePair frames() {
  std::mt19937 rng(5);
  PenPose pose;
  pose.tip = {-20, 50, 500};
  pose.axis = glm::normalize(glm::dvec3(0.3, -1.0, 0.25));
  return render_pen_frames(StereoCameras::example(), PenGeometry{}, pose, RigOptions{}, rng);
}

void BM_PenFramePair(benchmark::State& state) {
  const FramePair f = frames();
  PenTracker tracker(StereoCameras::example(), PenGeometry{});
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(f));
  state.counters["pairs_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PenBlobsOneFrame(benchmark::State& state) {
  const FramePair f = frames();
  for (auto _ : state) benchmark::DoNotOptimize(find_led_blobs(f.left));
}

}  // namespace
}  // namespace airclay

BENCHMARK(airclay::BM_PenFramePair)->Unit(benchmark::kMillisecond);
BENCHMARK(airclay::BM_PenBlobsOneFrame)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
