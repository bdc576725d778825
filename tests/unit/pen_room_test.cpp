// The pen's video chain in a room, on the synthetic rig: lamps both cameras see, glints one camera
// sees, a blinking source, more blobs than LEDs and brighter than them, a decoy of four lights at a
// pen's spacings. The pen writes a small loop at half a metre; the truth is the rig's pose.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "input/pen/pen_tracker.hpp"

namespace airclay {
namespace {

glm::dvec3 tilted_axis() { return glm::normalize(glm::dvec3(0.3, -1.0, 0.25)); }

PenPose pose_at(int frame) {  // a loop 30 mm across, one turn in two seconds at 30 Hz
  PenPose p;
  const double a = 2 * M_PI * frame / 60.0;
  p.tip = glm::dvec3(-30 + 15 * std::cos(a), 60 + 15 * std::sin(a), 500 + 10 * std::sin(2 * a));
  p.axis = tilted_axis();
  return p;
}

struct Outcome {
  int tracked = 0, frames = 0;
  double rms = 0, worst = 0;
  std::string last_failure;
};

// `frames` frames of the loop; `room(frame)` gives that frame's clutter.
template <class Room>
Outcome run(int frames, Room room, RigOptions base = {}, PenTracker* use = nullptr) {
  const StereoCameras cameras = StereoCameras::example();
  PenTracker own(cameras, PenGeometry{});
  PenTracker& tracker = use ? *use : own;
  std::mt19937 rng(7);
  Outcome r;
  double sum = 0;
  for (int f = 0; f < frames; ++f) {
    RigOptions options = base;
    room(f, options);
    const PenPose pose = pose_at(f);
    const auto tip = tracker.track(render_pen_frames(cameras, tracker.pen(), pose, options, rng));
    ++r.frames;
    if (!tip) {
      r.last_failure = tracker.last_failure();
      continue;
    }
    const double e = glm::length(tip->tip - pose.tip);
    sum += e * e, r.worst = std::max(r.worst, e);
    ++r.tracked;
  }
  r.rms = r.tracked ? std::sqrt(sum / r.tracked) : 1e9;
  return r;
}

TEST(PenRoom, TwoLampsSeenByBothCameras) {
  // Before: 0 of 60 frames (at most four points were taken, and one stray dropped).
  const Outcome clean = run(60, [](int, RigOptions&) {});
  const Outcome room = run(60, [](int, RigOptions& o) { o.ambient = room_lamps(2); });
  std::cout << "two lamps: " << room.tracked << " of 60, tip RMS " << room.rms << " mm (clean " << clean.rms << ")\n";
  EXPECT_EQ(clean.tracked, 60);
  EXPECT_EQ(room.tracked, 60) << room.last_failure;
  EXPECT_LT(room.rms, 1.5 * clean.rms + 0.02);
}

TEST(PenRoom, TwelveBrighterBlobsThanTheLeds) {
  // Ten lamps brighter and larger than the dim LEDs, so the LEDs rank among the last blobs of each
  // frame (before: max_blobs = 8 kept the brightest, 0 of 240 tracked); the lamps are learnt.
  RigOptions dim;
  dim.peak = 160;
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  const Outcome room = run(240, [](int, RigOptions& o) { o.ambient = room_lamps(10); }, dim, &tracker);
  std::cout << "ten lamps, dim LEDs: " << room.tracked << " of 240, tip RMS " << room.rms << " mm, worst " << room.worst
            << "; " << tracker.ambient_count() << " lights learnt\n";
  EXPECT_GE(room.tracked, 236) << room.last_failure;
  EXPECT_LT(room.rms, 0.5);
  EXPECT_LT(room.worst, 2.0);
  EXPECT_GE(tracker.ambient_count(), 10u) << "the room's lights are learnt as the room's";
}

TEST(PenRoom, GlintsInOneCameraAndABlinkingSource) {
  std::mt19937 where(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Outcome room = run(120, [&](int f, RigOptions& o) {
    o.ambient = room_lamps(3);
    for (int k = 0; k < 6; ++k)  // reflections that come and go, each seen by one camera
      o.glints.push_back({k % 2, cv::Point2d(40 + 560 * u(where), 40 + 400 * u(where)), 1.5, 230});
    if (f % 2) o.ambient.push_back({glm::dvec3(120, -60, 900), 5.0, 250});  // blinking
  });
  std::cout << "glints and a blinking source: " << room.tracked << " of 120, tip RMS " << room.rms << " mm\n";
  EXPECT_GE(room.tracked, 118) << room.last_failure;
  EXPECT_LT(room.rms, 0.5);
}

TEST(PenRoom, AHalfCoveredLedIsLeftOutAndFlagged) {
  // LED 2 half hidden in both frames: its centre shifts by most of a spot's radius (before: the tip
  // 1.4-1.9 mm off, unflagged); its blob is half the others', so it is left out and said.
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  std::mt19937 rng(9);
  int flagged = 0, tracked = 0;
  double worst = 0;
  for (int f = 0; f < 30; ++f) {
    PenPose pose = pose_at(f);
    pose.half_covered[1] = true;
    const auto tip = tracker.track(render_pen_frames(cameras, tracker.pen(), pose, RigOptions{}, rng));
    if (!tip) continue;
    ++tracked;
    flagged += tip->partial[1];
    worst = std::max(worst, glm::length(tip->tip - pose.tip));
  }
  // The same without the area check, for comparison.
  PenTrackerOptions unchecked;
  unchecked.partial_area_high = 1e9, unchecked.partial_area_low = 0;
  PenTracker plain(cameras, PenGeometry{}, unchecked);
  double plain_worst = 0;
  for (int f = 0; f < 30; ++f) {
    PenPose pose = pose_at(f);
    pose.half_covered[1] = true;
    if (const auto tip = plain.track(render_pen_frames(cameras, plain.pen(), pose, RigOptions{}, rng)))
      plain_worst = std::max(plain_worst, glm::length(tip->tip - pose.tip));
  }
  std::cout << "LED 2 half covered: " << flagged << " of " << tracked << " frames flagged, worst tip error " << worst
            << " mm (" << plain_worst << " with it kept)\n";
  EXPECT_GT(plain_worst, 2 * worst);
  EXPECT_EQ(tracked, 30);
  EXPECT_EQ(flagged, 30);
  EXPECT_LT(worst, 0.5);
}

TEST(PenRoom, APenTurningThroughTheBaselinesDirectionIsNeverMisread) {
  // Parallel to the baseline all four LEDs lie on one epipolar line: every blob pairs with every blob
  // of the other frame, and the ghosts lie on a line too (before: one frame 91 mm off, LEDs misread).
  // The pen turns about its tip from upright through level along x and back; a frame may be lost,
  // none may be wrong.
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  std::mt19937 rng(4);
  int tracked = 0;
  double worst = 0;
  for (int f = 0; f <= 60; ++f) {
    PenPose pose;
    pose.tip = glm::dvec3(-40, 40, 520);
    const double a = M_PI / 2 * (1 - std::abs(f - 30) / 30.0);  // 0 upright, pi/2 along +x at frame 30
    pose.axis = glm::dvec3(std::sin(a), -std::cos(a), 0);
    const auto tip = tracker.track(render_pen_frames(cameras, tracker.pen(), pose, RigOptions{}, rng));
    if (!tip) continue;
    ++tracked;
    worst = std::max(worst, glm::length(tip->tip - pose.tip));
  }
  std::cout << "through the baseline's direction: " << tracked << " of 61 tracked, worst tip error " << worst << " mm\n";
  EXPECT_LT(worst, 3.0);
  EXPECT_GE(tracked, 50);
}

// Four still lights where a second pen's LEDs would be, beside the real one.
std::vector<AmbientSpot> decoy() {
  const PenGeometry pen;
  std::vector<AmbientSpot> out;
  for (int led = 0; led < 4; ++led) out.push_back({pen.led_position(led, glm::dvec3(90, 40, 520), tilted_axis()), 2.5, 250});
  return out;
}

TEST(PenRoom, ADecoyPenIsLostNotGuessedThenLeftOut) {
  // From the first frame the decoy fits as well as the pen: no tip, and the reason, not a guess.
  const Outcome both = run(5, [](int, RigOptions& o) { o.ambient = decoy(); });
  EXPECT_EQ(both.tracked, 0);
  EXPECT_NE(both.last_failure.find("ambiguous"), std::string::npos) << both.last_failure;
  // The pen seen first: its last pose keeps it apart from the decoy when that appears, which is learnt.
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  const Outcome first = run(10, [](int, RigOptions&) {}, {}, &tracker);
  EXPECT_EQ(first.tracked, 10);
  const Outcome then = run(90, [](int, RigOptions& o) { o.ambient = decoy(); }, {}, &tracker);
  EXPECT_EQ(then.tracked, 90) << then.last_failure;
  EXPECT_LT(then.worst, 1.0) << "always the real pen";
  EXPECT_GE(tracker.ambient_count(), 4u);
}

}  // namespace
}  // namespace airclay
