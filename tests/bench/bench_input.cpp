// Per-frame cost of the gesture and pose recognisers on a two-hand stream at the sensor's 300 Hz
// (issue 4's budget for recognisers plus interaction systems: 0.5 ms a frame).
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/synthetic_mesh.hpp"
#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "input/simulated_hand.hpp"
#include "interaction/hand_tools.hpp"
#include "modelling/magnet.hpp"
#include "scene/scene_file.hpp"
#include "scene/systems.hpp"

namespace airclay {
namespace {

HandFrame two_hands(int i) {
  HandFrame f;
  f.t = i / 300.0;
  for (int id = 1; id <= 2; ++id) {
    Hand h;
    h.id = id;
    h.side = id == 1 ? HandSide::Left : HandSide::Right;
    const double a = f.t * 2 * M_PI * (id == 1 ? 0.8 : -1.1);
    h.palm_position = {id == 1 ? -100.0 : 100.0, 250, 50};
    for (int k = 0; k < 5; ++k) {
      Finger finger;
      finger.type = FingerType(k);
      finger.tip = h.palm_position + glm::dvec3(30 * std::cos(a) + 10 * k, 30 * std::sin(a), -70);
      finger.extended = k == 1 || (id == 2 && k == 2);
      h.fingers.push_back(finger);
    }
    f.hands.push_back(h);
  }
  return f;
}

void BM_RecognisersPerFrame(benchmark::State& state) {
  GestureRecognizer gestures;
  PoseTracker poses;
  std::vector<HandFrame> frames;
  for (int i = 0; i < 3000; ++i) frames.push_back(two_hands(i));  // 10 s of sensor frames
  size_t i = 0, recognised = 0;
  for (auto _ : state) {
    HandFrame f = frames[i % frames.size()];
    f.t += 10.0 * double(i / frames.size());  // keep time increasing across loops
    recognised += gestures.update(f).size();
    poses.update(f);
    ++i;
  }
  state.counters["gestures_per_frame"] = double(recognised) / double(i);
}
BENCHMARK(BM_RecognisersPerFrame)->Unit(benchmark::kMicrosecond);

// Two hands that each capture an object of the default scene (the cube and the prism) with the space
// key, then hold a fist and move it in a slow circle: recognisers, grab system and local-edit
// bookkeeping, per 300 Hz frame.
HandFrame two_holding_hands(int i) {
  HandFrame f;
  f.t = i / 300.0;
  const glm::dvec3 tips[2] = {{-120, 230, 10}, {-20, 225, 50}};  // inside the cube, inside the prism
  for (int id = 1; id <= 2; ++id) {
    Hand h;
    h.id = id;
    h.side = id == 1 ? HandSide::Left : HandSide::Right;
    const double a = f.t * 2 * M_PI * 0.5;
    const glm::dvec3 drift = i < 30 ? glm::dvec3(0.0) : glm::dvec3(20 * std::sin(a), 10 * std::cos(a) - 10, 0);
    const glm::dvec3 tip = tips[id - 1] + drift;
    h.palm_position = tip + glm::dvec3(15, 15, 75);
    for (int k = 0; k < 5; ++k) {
      Finger finger;
      finger.type = FingerType(k);
      finger.tip = k == 1 ? tip : h.palm_position + glm::dvec3(10 * k - 20, -12, -25);
      finger.extended = i < 30 && k == 1;  // pointing, then a fist
      h.fingers.push_back(finger);
    }
    f.hands.push_back(h);
  }
  if (i == 10) f.keys = {"space"};  // both fingertips are in their objects: both capture
  return f;
}

// The hand tools over the default scene, seen from the default camera.
struct HandToolsOnTheDefaultScene {
  Scene scene = load_scene(std::string(AIRCLAY_ASSET_DIR) + "/default_scene.json");
  CommandStack commands;
  HandTools tools;
  HandToolsOnTheDefaultScene() {
    update_bounds_system(scene, 0);
    tools.set_view_camera(CameraState{});
  }
};

void BM_HandToolsPerFrame(benchmark::State& state) {
  HandToolsOnTheDefaultScene bench;
  auto& [scene, commands, tools] = bench;
  std::vector<HandFrame> frames;
  for (int i = 0; i < 3000; ++i) frames.push_back(two_holding_hands(i));
  for (int i = 0; i < 40; ++i) tools.update(frames[i], scene, commands);  // capture
  if (tools.held().size() != 2) state.SkipWithError("the two hands did not capture two objects");
  size_t i = 40;
  for (auto _ : state) {
    HandFrame f = frames[40 + (i - 40) % (frames.size() - 40)];
    f.t = i / 300.0;
    tools.update(std::move(f), scene, commands);
    ++i;
  }
  state.counters["held"] = double(tools.held().size());
}
BENCHMARK(BM_HandToolsPerFrame)->Unit(benchmark::kMicrosecond);

// One frame of a window drawing 10 frames a second with the simulated hand holding the cube in a
// fist and moving it: the frames a 120 Hz sensor would give in that tenth of a second (12), each
// through the recognisers and the hand tools (issue 29's budget: 0.5 ms a window frame).
void BM_WindowFrameOfSimulatedHandAtTenFramesASecond(benchmark::State& state) {
  HandToolsOnTheDefaultScene bench;
  auto& [scene, commands, tools] = bench;
  SimulatedHandState hand;
  hand.tip = {-120, 230, 10};  // inside the default scene's cube
  hand.keys = {"space"};
  double t = 0;
  for (const HandFrame& f : simulated_hand_frames(hand, -1, t)) tools.update(f, scene, commands);
  hand.keys.clear();
  hand.pose = HandPose::Fist;
  for (int k = 0; k < 5; ++k, t += 0.1)
    for (const HandFrame& f : simulated_hand_frames(hand, t, t + 0.1)) tools.update(f, scene, commands);
  if (tools.held().size() != 1) state.SkipWithError("the simulated hand did not capture the cube");
  std::size_t frames = 0;
  for (auto _ : state) {
    hand.tip.x = -120 + 20 * std::sin(t);
    for (const HandFrame& f : simulated_hand_frames(hand, t, t + 0.1)) {
      tools.update(f, scene, commands);
      ++frames;
    }
    t += 0.1;
  }
  state.counters["hand_frames_per_window_frame"] = double(frames) / double(state.iterations());
}
BENCHMARK(BM_WindowFrameOfSimulatedHandAtTenFramesASecond)->Unit(benchmark::kMicrosecond);

// One sculpt update on a mesh of about 100k vertices: the magnet over every vertex, then the normals
// of what moved. The sphere slides along the surface so every update carves something.
void BM_SculptUpdate100k(benchmark::State& state) {
  Mesh mesh = bench::quad_torus(100000);
  size_t i = 0, moved = 0;
  for (auto _ : state) {
    const double a = 0.002 * double(i++);
    const SphereRegion sphere{{130 * std::cos(a), 8, -130 * std::sin(a)}, 8};  // just above the outer rim
    moved += apply_magnet(mesh, glm::dmat4(1.0), sphere, MagnetMode::Sculpt).moved.size();
  }
  state.counters["vertices"] = double(mesh.n_vertices());
  state.counters["moved_per_update"] = double(moved) / double(i);
  state.counters["updates_per_s"] = benchmark::Counter(double(i), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SculptUpdate100k)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
