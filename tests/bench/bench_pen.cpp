// The pen's video chain per frame pair at 640 x 480 (the target: at least 120 pairs a second on
// one core), on frames from the synthetic rig (pen at 50 cm, all LEDs lit, sensor noise), and its parts:
// blobs in one frame, the rest (matching, triangulation, identification, tip).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <random>

#include "input/pen/axis_carry.hpp"
#include "input/pen/camera_acceleration.hpp"
#include "input/pen/orientation_filter.hpp"
#include "input/pen/pen_kalman.hpp"
#include "input/pen/pen_samples.hpp"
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

// The other cameras (StereoCameras::other_example): the live path's cost (frames in memory) at
// 1280 x 800 against its target of 240 pairs a second on
// one core.
void BM_PenFramePair1280x800(benchmark::State& state) {
  const StereoCameras cameras = StereoCameras::other_example();
  std::mt19937 rng(1);
  PenPose pose;
  pose.tip = {-20, 50, 500};
  pose.axis = glm::normalize(glm::dvec3(0.3, -1.0, 0.25));
  const FramePair f2 = render_pen_frames(cameras, PenGeometry{}, pose, RigOptions{}, rng);
  PenTracker tracker(cameras, PenGeometry{});
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(f2));
  state.counters["pairs_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["tracked"] = tracker.track(f2) ? 1.0 : 0.0;
}

// A recording replayed from its files at 1280 x 800 (the square, 30 pairs): decoding and tracking, the
// images decoded ahead on other threads. Argument 0: PNG frames, 1: PGM (against the target of 60 pairs
// a second, faster than real time).
void BM_PenReplay1280x800(benchmark::State& state) {
  const std::string format = state.range(0) == 0 ? "png" : "pgm";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("airclay_bench_replay_" + format);
  RigPath path;
  path.kind = "square", path.seconds = 1;
  write_synthetic_recording(folder, path, StereoCameras::other_example(), {}, false, format);
  const PenRecording recording = read_pen_recording(folder);
  std::size_t tracked = 0;
  for (auto _ : state) {
    const CameraSeries series = track_cameras(recording);
    tracked = std::size_t(std::count_if(series.seen.begin(), series.seen.end(), [](const auto& s) { return bool(s); }));
  }
  state.counters["pairs_per_s"] = benchmark::Counter(double(state.iterations() * recording.frames.size()), benchmark::Counter::kIsRate);
  state.counters["tracked"] = double(tracked);
  std::filesystem::remove_all(folder);
}

// The same pose in a room: ten lamps both cameras see and six glints (tests/unit/pen_room_test.cpp).
void BM_PenFramePairTenLamps(benchmark::State& state) {
  std::mt19937 rng(1);
  PenPose pose;
  pose.tip = {-20, 50, 500};
  pose.axis = glm::normalize(glm::dvec3(0.3, -1.0, 0.25));
  RigOptions room;
  room.ambient = room_lamps(10), room.glints = room_glints(6);
  const FramePair f = render_pen_frames(StereoCameras::example(), PenGeometry{}, pose, room, rng);
  PenTracker tracker(StereoCameras::example(), PenGeometry{});
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(f));
  state.counters["pairs_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["candidates"] = double(tracker.last_candidate_count());
  const auto tip = tracker.track(f);
  state.counters["leds"] = tip ? double(std::count(tip->visible.begin(), tip->visible.end(), true)) : 0.0;
}

void BM_PenBlobsOneFrame(benchmark::State& state) {
  const FramePair f = frames();
  for (auto _ : state) benchmark::DoNotOptimize(find_led_blobs(f.left));
}

// One filter update each (the target: under 20 us): a camera position, a sensor acceleration,
// the cameras' axis and gravity and north into the Kalman filter, an inertial sample into the
// complementary filter.
// One kind of measurement into a started filter at `rate` Hz, each with its time.
template <typename Measure>
void kalman_updates(benchmark::State& state, double rate, Measure measure) {
  PenKalman k;
  k.measure_position(0, glm::dvec3(0, 0, 500));
  double t = 0;
  for (auto _ : state) {
    t += 1.0 / rate;
    measure(k, t);
    benchmark::DoNotOptimize(k.position());
  }
}

void BM_PenKalmanPosition(benchmark::State& state) {
  kalman_updates(state, 30, [](PenKalman& k, double t) { k.measure_position(t, glm::dvec3(std::sin(t), std::cos(t), 500)); });
}

void BM_PenKalmanAcceleration(benchmark::State& state) {
  kalman_updates(state, 120, [](PenKalman& k, double t) {
    k.measure_acceleration(t, glm::dvec3(std::sin(t), 0, 0), glm::dvec3(std::sin(t), 9810, 0));
  });
}

void BM_PenKalmanAxis(benchmark::State& state) {
  kalman_updates(state, 30, [](PenKalman& k, double t) {
    k.measure_axis(t, glm::dvec3(0.001 * std::sin(t), 0, 1), glm::dvec3(0, 0, 1), 1e-6);
  });
}

void BM_PenKalmanGravityNorth(benchmark::State& state) {
  kalman_updates(state, 120, [](PenKalman& k, double t) { k.measure_orientation(t, glm::dvec3(0.001 * std::sin(t), 0, 0), 25e-6); });
}

void BM_PenOrientation(benchmark::State& state) {
  OrientationFilter f;
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    // with the hand's acceleration from the cameras, 0.1 s back (a search of the kept samples)
    f.update({t, glm::dvec3(0.1, 0.2, 0.3), glm::dvec3(0.1, 0.2, 9.8), glm::dvec3(20, 0, -40)}, false,
             OrientationFilter::HandAcceleration{t - 0.1, glm::dvec3(0.1, 0.0, 0.0)});
    benchmark::DoNotOptimize(f.orientation());
  }
}

// The hand's acceleration from the cameras: a frame added to a full 0.25 s window of 30 Hz tips (the
// cubic is fitted there, 30 Hz) and asked for at a sensor sample (120 Hz).
void BM_PenCameraAcceleration(benchmark::State& state) {
  CameraAcceleration fit;
  auto tip = [](int i) { return glm::dvec3(30 * std::cos(0.1 * i), 30 * std::sin(0.1 * i), 500); };
  int i = 0;
  for (; i < 8; ++i) fit.add(i / 30.0, tip(i));
  for (auto _ : state) {
    fit.add(i / 30.0, tip(i));
    benchmark::DoNotOptimize(fit.at(i / 30.0 - 0.1));
    ++i;
  }
}

void BM_PenCameraAccelerationAsked(benchmark::State& state) {
  CameraAcceleration fit;
  for (int i = 0; i < 8; ++i) fit.add(i / 30.0, glm::dvec3(30 * std::cos(0.1 * i), 30 * std::sin(0.1 * i), 500));
  for (auto _ : state) benchmark::DoNotOptimize(fit.at(7 / 30.0 - 0.1));
}

// The axis carried for a pair of LEDs with a full window: 5 s of frames with four LEDs (150) and
// 1.5 s of pairs (45), fitted twice (the pairs' scatter, then with it).
void BM_PenAxisCarry(benchmark::State& state) {
  AxisCarry carry;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);
  double t = 0;
  for (int i = 0; i < 195; ++i, t += 1.0 / 30) {
    const glm::dquat q = glm::angleAxis(0.1 * t, glm::dvec3(0, 1, 0));
    carry.seen({t, glm::normalize(q * glm::dvec3(0, 0, 1) + glm::dvec3(noise(rng), noise(rng), 0)), 1e-6, q, q, i < 150 ? 4 : 2});
  }
  const glm::dquat q = glm::angleAxis(0.1 * t, glm::dvec3(0, 1, 0));
  for (auto _ : state) benchmark::DoNotOptimize(carry.carried(t, q, q, 0.02, 0.005, 0.01));
}

}  // namespace
}  // namespace airclay

BENCHMARK(airclay::BM_PenAxisCarry);
BENCHMARK(airclay::BM_PenCameraAcceleration);
BENCHMARK(airclay::BM_PenCameraAccelerationAsked);
BENCHMARK(airclay::BM_PenKalmanPosition);
BENCHMARK(airclay::BM_PenKalmanAcceleration);
BENCHMARK(airclay::BM_PenKalmanAxis);
BENCHMARK(airclay::BM_PenKalmanGravityNorth);
BENCHMARK(airclay::BM_PenOrientation);
BENCHMARK(airclay::BM_PenFramePair)->Unit(benchmark::kMillisecond);
BENCHMARK(airclay::BM_PenFramePairTenLamps)->Unit(benchmark::kMillisecond);
BENCHMARK(airclay::BM_PenFramePair1280x800)->Unit(benchmark::kMillisecond);
BENCHMARK(airclay::BM_PenReplay1280x800)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(airclay::BM_PenBlobsOneFrame)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
