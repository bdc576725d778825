// Gesture and pose recognisers on synthesised 300 Hz sensor streams, clean, noisy and borderline.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>

#include <nlohmann/json.hpp>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "input/simulated_hand.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

constexpr double kRate = 300;  // the sensor's frames a second

HandFrame frame(double t, const glm::dvec3& tip, const glm::dvec3& direction = {0, 0, -1},
                std::array<bool, 5> extended = {false, true, false, false, false}) {
  HandFrame f;
  f.t = t;
  Hand h;
  h.id = 7;
  h.palm_position = tip + glm::dvec3(0, 10, 80);
  for (int i = 0; i < 5; ++i) {
    Finger finger;
    finger.type = FingerType(i);
    finger.tip = i == 1 ? tip : h.palm_position + glm::dvec3(10 * i - 20, -10, -20);
    finger.direction = direction;
    finger.extended = extended[size_t(i)];
    h.fingers.push_back(finger);
  }
  f.hands.push_back(h);
  return f;
}

// Feeds tip(t) for duration seconds (with optional Gaussian noise of sigma mm); returns the gestures.
std::vector<Gesture> run(const std::function<glm::dvec3(double)>& tip, double duration, double sigma = 0,
                         glm::dvec3 direction = {0, 0, -1}) {
  GestureRecognizer recognizer;
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0, sigma > 0 ? sigma : 1);
  std::vector<Gesture> all;
  for (int i = 0; i <= int(duration * kRate); ++i) {
    const double t = i / kRate;
    glm::dvec3 p = tip(t);
    if (sigma > 0) p += glm::dvec3(noise(rng), noise(rng), noise(rng));
    for (const Gesture& g : recognizer.update(frame(t, p, direction))) all.push_back(g);
  }
  return all;
}

size_t count(const std::vector<Gesture>& gs, GestureType type) {
  return size_t(std::count_if(gs.begin(), gs.end(), [&](const Gesture& g) { return g.type == type; }));
}

const glm::dvec3 kRest{0, 250, 0};

// A downward tap of the given depth lasting `length` seconds (down and back up), starting at 0.2 s.
std::function<glm::dvec3(double)> key_tap(double depth, double length) {
  return [=](double t) {
    const double u = (t - 0.2) / length;
    const double dip = (u > 0 && u < 1) ? depth * std::sin(M_PI * u) : 0;
    return kRest - glm::dvec3(0, dip, 0);
  };
}

TEST(KeyTap, OneQuickDipIsOneTapAtTheLowestPoint) {
  const auto gs = run(key_tap(15, 0.16), 0.8);
  ASSERT_EQ(count(gs, GestureType::KeyTap), 1u);
  EXPECT_EQ(count(gs, GestureType::ScreenTap), 0u);
  EXPECT_EQ(count(gs, GestureType::Swipe), 0u);
  EXPECT_EQ(count(gs, GestureType::Circle), 0u);
  EXPECT_NEAR(gs[0].position.y, kRest.y - 15, 2.5);
}

TEST(KeyTap, SurvivesMillimetreNoise) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const auto gs = run(key_tap(15, 0.16), 0.8, 1.0);
    EXPECT_EQ(count(gs, GestureType::KeyTap), 1u) << seed;
  }
}

TEST(KeyTap, BorderlineDipsAreNotTaps) {
  EXPECT_EQ(count(run(key_tap(4, 0.16), 0.8), GestureType::KeyTap), 0u) << "too shallow";
  EXPECT_EQ(count(run(key_tap(15, 1.5), 2.0), GestureType::KeyTap), 0u) << "too slow: a move, not a tap";
  EXPECT_EQ(count(run(key_tap(8, 0.16), 0.8), GestureType::KeyTap), 1u) << "just deep enough";
  EXPECT_EQ(count(run([](double) { return kRest; }, 1.0, 1.0), GestureType::KeyTap), 0u) << "a still, noisy finger";
}

TEST(ScreenTap, AForwardDipIsAScreenTap) {
  const auto gs = run([](double t) {
    const double u = (t - 0.2) / 0.16;
    return kRest - glm::dvec3(0, 0, (u > 0 && u < 1) ? 14 * std::sin(M_PI * u) : 0);
  }, 0.8, 0.7);
  EXPECT_EQ(count(gs, GestureType::ScreenTap), 1u);
  EXPECT_EQ(count(gs, GestureType::KeyTap), 0u);
}

std::function<glm::dvec3(double)> stroke(glm::dvec3 delta, double length_s) {
  return [=](double t) {
    const double u = std::clamp((t - 0.2) / length_s, 0.0, 1.0);
    return kRest + delta * (0.5 - 0.5 * std::cos(M_PI * u));
  };
}

TEST(Swipe, ALongFastStrokeIsASwipeInItsDirection) {
  const auto gs = run(stroke({220, 0, 0}, 0.2), 0.8, 1.0);
  ASSERT_EQ(count(gs, GestureType::Swipe), 1u);
  const Gesture& g = *std::find_if(gs.begin(), gs.end(), [](const Gesture& g) { return g.type == GestureType::Swipe; });
  EXPECT_GT(g.direction.x, 0.98);
}

TEST(Swipe, ShortOrSlowStrokesAreNot) {
  EXPECT_EQ(count(run(stroke({100, 0, 0}, 0.1), 0.8), GestureType::Swipe), 0u) << "too short";
  EXPECT_EQ(count(run(stroke({220, 0, 0}, 1.5), 2.0), GestureType::Swipe), 0u) << "too slow";
}

std::function<glm::dvec3(double)> circle(double radius, double turns, double seconds, bool ccw_seen_from_user) {
  return [=](double t) {
    const double a = 2 * M_PI * turns * std::clamp(t / seconds, 0.0, 1.0) * (ccw_seen_from_user ? 1 : -1);
    return kRest + glm::dvec3(radius * std::cos(a), radius * std::sin(a), 0);  // in the screen's plane
  };
}

TEST(Circle, RadiusAndTurnDirectionRelativeToTheFinger) {
  // The finger points at the screen (-z). Clockwise as the user sees it means the circle's normal,
  // by the right-hand rule, points along the finger: clockwise.
  auto gs = run(circle(30, 1.2, 1.0, false), 1.2);
  ASSERT_EQ(count(gs, GestureType::Circle), 1u);
  Gesture g = *std::find_if(gs.begin(), gs.end(), [](const Gesture& g) { return g.type == GestureType::Circle; });
  EXPECT_NEAR(g.radius, 30, 2.5);
  EXPECT_TRUE(g.clockwise);
  EXPECT_GE(g.turns, 1.0);
  gs = run(circle(30, 1.2, 1.0, true), 1.2, 1.5);
  ASSERT_EQ(count(gs, GestureType::Circle), 1u) << "counter-clockwise, noisy";
  g = *std::find_if(gs.begin(), gs.end(), [](const Gesture& g) { return g.type == GestureType::Circle; });
  EXPECT_FALSE(g.clockwise);
  EXPECT_NEAR(g.radius, 30, 3);
}

TEST(Circle, LinesTinyCirclesAndHalfTurnsAreNot) {
  EXPECT_EQ(count(run(stroke({80, 40, 0}, 0.6), 1.2, 1.0), GestureType::Circle), 0u) << "a line";
  EXPECT_EQ(count(run(circle(3, 1.5, 1.0, true), 1.2), GestureType::Circle), 0u) << "below the minimum radius";
  EXPECT_EQ(count(run(circle(30, 0.6, 1.0, true), 1.2), GestureType::Circle), 0u) << "not a full turn";
  EXPECT_EQ(count(run(circle(30, 2.2, 1.4, true), 1.5), GestureType::Circle), 2u) << "two turns, two circles";
}

// A gesture recorded at the sensor's 300 Hz, then resampled at a window's frame rate (the newest
// recorded frame at each frame's time, from an offset into the first frame): what a window drawing
// at that rate hands the recogniser.
std::vector<Gesture> resampled(const std::function<glm::dvec3(double)>& tip, double duration, double rate, double offset) {
  std::vector<HandFrame> recorded;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.5);
  for (int i = 0; i <= int(duration * kRate); ++i)
    recorded.push_back(frame(i / kRate, tip(i / kRate) + glm::dvec3(noise(rng), noise(rng), noise(rng))));
  GestureRecognizer recognizer;
  std::vector<Gesture> all;
  for (double t = offset / rate; t <= duration; t += 1 / rate) {
    const HandFrame& f = recorded[std::size_t(t * kRate)];
    for (const Gesture& g : recognizer.update(f)) all.push_back(g);
  }
  return all;
}

TEST(GestureRates, TheSameRecordedGestureIsRecognisedAtFiveToAHundredAndTwentyFramesASecond) {
  // A circle of one and a third turns in 1.2 s and a swipe of 300 mm in 0.35 s, as a person makes
  // them in front of a window: the same at 5, 10, 30 and 120 frames a second, from any phase.
  const auto round = circle(40, 1.35, 1.2, false);
  const auto sweep = stroke({300, 0, 0}, 0.35);
  for (double rate : {5.0, 10.0, 30.0, 120.0})
    for (double offset : {0.0, 0.35, 0.7}) {
      SCOPED_TRACE(std::to_string(rate) + " Hz, offset " + std::to_string(offset));
      const auto c = resampled(round, 1.6, rate, offset);
      ASSERT_EQ(count(c, GestureType::Circle), 1u);
      const Gesture& g = *std::find_if(c.begin(), c.end(), [](const Gesture& g) { return g.type == GestureType::Circle; });
      EXPECT_TRUE(g.clockwise);
      EXPECT_NEAR(g.radius, 40, 4);
      const auto s = resampled(sweep, 1.0, rate, offset);
      EXPECT_EQ(count(s, GestureType::Swipe), 1u);
      EXPECT_EQ(count(s, GestureType::Circle), 0u);
    }
  // A key tap lasts a fifth of a second: frames 0.2 s apart cannot show it (the window feeds the
  // recognisers at the sensor's rate instead, below); from 30 frames a second it is seen.
  for (double rate : {30.0, 120.0})
    for (double offset : {0.0, 0.35, 0.7}) {
      SCOPED_TRACE(std::to_string(rate) + " Hz, offset " + std::to_string(offset));
      const auto k = resampled(key_tap(15, 0.2), 0.8, rate, offset);
      EXPECT_EQ(count(k, GestureType::KeyTap), 1u);
      EXPECT_EQ(count(k, GestureType::Swipe) + count(k, GestureType::Circle), 0u);
    }
}

TEST(GestureRates, TheSimulatedHandDrawnAtFiveFramesASecondStillTapsAndCircles) {
  // The window hands the recognisers the frames a 120 Hz sensor would have given between two of its
  // own frames: drawn at 5 frames a second, a tap and a circle are still one tap and one circle.
  for (double window_rate : {5.0, 10.0, 60.0}) {
    SCOPED_TRACE(std::to_string(window_rate) + " frames a second");
    SimulatedHandState s;
    s.tap_started = 0.5;
    s.circle_started = 1.5;
    GestureRecognizer recognizer;
    std::vector<Gesture> all;
    double last = -1;
    for (double t = 0; t < 3.5; t += 1 / window_rate) {
      for (const HandFrame& f : simulated_hand_frames(s, last, t))
        for (const Gesture& g : recognizer.update(f)) all.push_back(g);
      last = t;
    }
    EXPECT_EQ(count(all, GestureType::KeyTap), 1u);
    EXPECT_EQ(count(all, GestureType::Circle), 1u);
  }
  SimulatedHandState pressed;
  pressed.keys = {"space"};
  const std::vector<HandFrame> frames = simulated_hand_frames(pressed, 1.0, 1.2);
  ASSERT_EQ(frames.size(), 24u);
  EXPECT_DOUBLE_EQ(frames.back().t, 1.2);
  EXPECT_EQ(frames.front().keys, std::vector<std::string>{"space"}) << "a key press goes with one frame";
  EXPECT_TRUE(frames.back().keys.empty());
}

TEST(Poses, FromExtendedFingers) {
  auto pose = [](std::array<bool, 5> e) { return classify_pose(frame(0, kRest, {0, 0, -1}, e).hands[0]); };
  EXPECT_EQ(pose({false, false, false, false, false}), HandPose::Fist);
  EXPECT_EQ(pose({false, true, false, false, false}), HandPose::Pointing);
  EXPECT_EQ(pose({true, true, false, false, false}), HandPose::Pointing) << "the thumb may stick out";
  EXPECT_EQ(pose({false, true, true, false, false}), HandPose::TwoFingers);
  EXPECT_EQ(pose({false, true, true, true, true}), HandPose::FourFingers);
  EXPECT_EQ(pose({true, true, true, true, true}), HandPose::OpenHand);
  EXPECT_EQ(pose({true, false, false, false, false}), HandPose::Unknown);
}

TEST(Poses, AOneFrameFlickerDoesNotSwitchThePose) {
  PoseTracker tracker;
  const std::array<bool, 5> fist{false, false, false, false, false}, open{true, true, true, true, true};
  for (int i = 0; i < 5; ++i) tracker.update(frame(i / kRate, kRest, {0, 0, -1}, fist));
  EXPECT_EQ(tracker.pose(7), HandPose::Fist);
  tracker.update(frame(5 / kRate, kRest, {0, 0, -1}, open));  // one glitched frame
  tracker.update(frame(6 / kRate, kRest, {0, 0, -1}, fist));
  EXPECT_EQ(tracker.pose(7), HandPose::Fist);
  for (int i = 7; i < 10; ++i) tracker.update(frame(i / kRate, kRest, {0, 0, -1}, open));
  EXPECT_EQ(tracker.pose(7), HandPose::OpenHand) << "three frames make it real";
  tracker.update(HandFrame{});
  EXPECT_EQ(tracker.pose(7), HandPose::Unknown) << "a hand that left has no pose";
}

TEST(GestureThresholdsConfig, TheShippedConfigHoldsTheDefaults) {
  std::ifstream in(std::filesystem::path(AIRCLAY_ASSET_DIR) / ".." / "config" / "airclay.json");
  const auto j = nlohmann::json::parse(in);
  const GestureThresholds t = gesture_thresholds_from_json(j.at("gestures"), "config");
  const GestureThresholds d;
  EXPECT_EQ(t.tap_min_depth_mm, d.tap_min_depth_mm);
  EXPECT_EQ(t.swipe_min_length_mm, d.swipe_min_length_mm);
  EXPECT_EQ(t.circle_min_radius_mm, d.circle_min_radius_mm);
  EXPECT_EQ(t.pose_stable_frames, d.pose_stable_frames);
}

}  // namespace
}  // namespace airclay

#include "input/simulated_hand.hpp"

namespace airclay {
namespace {

TEST(SimulatedHand, ShowsThePoseItIsGivenAndPointsWhereItIsTurned) {
  for (HandPose pose : {HandPose::Pointing, HandPose::Fist, HandPose::FourFingers, HandPose::OpenHand, HandPose::TwoFingers}) {
    SimulatedHandState s;
    s.pose = pose;
    EXPECT_EQ(classify_pose(simulated_hand_frame(s, 0).hands[0]), pose) << to_string(pose);
  }
  SimulatedHandState s;
  s.tip = {10, 200, -30};
  s.yaw = 0.4;
  s.keys = {"space"};
  const HandFrame f = simulated_hand_frame(s, 1.5);
  EXPECT_EQ(f.t, 1.5);
  EXPECT_EQ(f.keys, std::vector<std::string>{"space"});
  EXPECT_EQ(f.hands[0].finger(FingerType::Index)->tip, s.tip);
  EXPECT_NEAR(std::atan2(-f.hands[0].direction.x, -f.hands[0].direction.z), 0.4, 1e-12);
}

}  // namespace
}  // namespace airclay

namespace airclay {
namespace {

// The simulated hand's T and O keys play gestures the ordinary recognisers see.
std::vector<Gesture> play_simulated(SimulatedHandState s, double seconds) {
  GestureRecognizer recognizer;
  std::vector<Gesture> out;
  for (int i = 0; i <= int(seconds * 60); ++i) {
    const auto g = recognizer.update(simulated_hand_frame(s, i / 60.0));
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

TEST(SimulatedHand, TheTapKeyMakesOneKeyTap) {
  SimulatedHandState s;
  s.tap_started = 0.5;
  const auto g = play_simulated(s, 1.5);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].type, GestureType::KeyTap);
}

TEST(SimulatedHand, TheCircleKeysMakeOneCircleEachWay) {
  for (bool clockwise : {true, false}) {
    SimulatedHandState s;
    s.circle_started = 0.5;
    s.circle_clockwise = clockwise;
    const auto g = play_simulated(s, 2.0);
    ASSERT_EQ(g.size(), 1u) << clockwise;
    EXPECT_EQ(g[0].type, GestureType::Circle);
    EXPECT_EQ(g[0].clockwise, clockwise);
    EXPECT_NEAR(g[0].radius, kSimulatedCircleRadius, 3.0);
  }
}

}  // namespace
}  // namespace airclay
