// Per-frame cost of the gesture and pose recognisers on a two-hand stream at the sensor's 300 Hz
// (issue 4's budget for recognisers plus interaction systems: 0.5 ms a frame).
#include <benchmark/benchmark.h>

#include <cmath>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"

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

}  // namespace
}  // namespace airclay

BENCHMARK_MAIN();
