// OpenXR hands: the joint-to-hand conversion on made-up joints, and the whole source (loader,
// instance, headless session, hand trackers, polling) against the scripted test runtime in
// tests/xr_runtime, found by the real Khronos loader through XR_RUNTIME_JSON.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "input/hand_pose.hpp"
#include "input/live_sources.hpp"
#include "input/openxr_source.hpp"
#include "input/xr_hand_joints.hpp"

namespace airclay {
namespace {

// A right hand at the reference space's (0, -0.35, -0.35) m, fingers along -z, each straight or curled.
XrJoints hand_joints(const bool extended[5], bool thumb_out) {
  XrJoints j;
  const glm::dvec3 palm(0, -0.35, -0.35);
  auto at = [&](int i, glm::dvec3 offset) { j[i] = JointPose{palm + offset, glm::dquat(1, 0, 0, 0)}; };
  at(0, {0, 0, 0});
  at(1, {0, 0, 0.04});
  if (extended[0] && thumb_out) {  // out to the side, straight
    at(2, {-0.03, 0, 0.01});
    at(3, {-0.05, 0, -0.01});
    at(4, {-0.07, 0, -0.03});
    at(5, {-0.085, 0, -0.045});
  } else {  // tucked under the palm
    at(2, {-0.03, 0, 0.01});
    at(3, {-0.04, -0.01, -0.01});
    at(4, {-0.025, -0.02, -0.03});
    at(5, {-0.01, -0.025, -0.04});
  }
  for (int k = 1; k <= 4; ++k) {
    const double x = 0.02 * (k - 2.5);
    const int base = 1 + 5 * k;
    at(base, {x, 0, 0.02});
    at(base + 1, {x, 0, -0.045});
    if (extended[k]) {
      at(base + 2, {x, 0, -0.085});
      at(base + 3, {x, 0, -0.11});
      at(base + 4, {x, 0, -0.13});
    } else {
      at(base + 2, {x, -0.03, -0.06});
      at(base + 3, {x, -0.035, -0.035});
      at(base + 4, {x, -0.02, -0.02});
    }
  }
  return j;
}

TEST(XrJoints, PalmTipsAndDirectionsInDeviceMillimetres) {
  const bool pointing[5] = {false, true, false, false, false};
  const auto h = hand_from_xr_joints(hand_joints(pointing, false), 2, HandSide::Right);
  ASSERT_TRUE(h);
  EXPECT_NEAR(glm::length(h->palm_position - glm::dvec3(0, 250, 0)), 0, 1e-9);
  EXPECT_NEAR(glm::length(h->palm_normal - glm::dvec3(0, -1, 0)), 0, 1e-12);
  EXPECT_NEAR(glm::length(h->direction - glm::dvec3(0, 0, -1)), 0, 1e-12);
  const Finger* index = h->finger(FingerType::Index);
  ASSERT_NE(index, nullptr);
  EXPECT_NEAR(glm::length(index->tip - glm::dvec3(-30, 250, -130)), 0, 1e-9);
  EXPECT_NEAR(glm::length(index->direction - glm::dvec3(0, 0, -1)), 0, 1e-12);
  ASSERT_TRUE(h->joints[10]);
  EXPECT_EQ(*h->joints[10], index->tip);
}

TEST(XrJoints, ExtendedFingersGiveTheThesisPoses) {
  struct Case {
    bool extended[5];
    bool thumb_out;
    HandPose pose;
  } cases[] = {
      {{false, true, false, false, false}, false, HandPose::Pointing},
      {{false, false, false, false, false}, false, HandPose::Fist},
      {{false, true, true, true, true}, false, HandPose::FourFingers},  // the thumb straight but tucked
      {{true, true, true, true, true}, false, HandPose::FourFingers},
      {{true, true, true, true, true}, true, HandPose::OpenHand},
      {{false, true, true, false, false}, false, HandPose::TwoFingers},
  };
  for (const Case& c : cases) {
    const auto h = hand_from_xr_joints(hand_joints(c.extended, c.thumb_out), 1, HandSide::Right);
    ASSERT_TRUE(h);
    EXPECT_EQ(classify_pose(*h), c.pose) << to_string(c.pose);
  }
}

TEST(XrJoints, AnUnknownFingertipMeansNoHand) {
  const bool open[5] = {true, true, true, true, true};
  XrJoints j = hand_joints(open, true);
  j[15].reset();
  EXPECT_FALSE(hand_from_xr_joints(j, 1, HandSide::Left));
}

void use_test_runtime(const char* active_s, const char* end_s) {
  setenv("XR_RUNTIME_JSON", AIRCLAY_FAKE_XR_RUNTIME, 1);
  setenv("AIRCLAY_FAKE_XR_ACTIVE_S", active_s, 1);
  setenv("AIRCLAY_FAKE_XR_END_S", end_s, 1);
}

TEST(OpenXrSource, TheProbeFindsTheTestRuntime) {
  use_test_runtime("1000", "-1");
  const auto probes = probe_hand_sensors();
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_TRUE(probes[1].present) << probes[1].detail;
}

TEST(OpenXrSource, TracksTheScriptedRightHand) {
  use_test_runtime("1000", "-1");
  std::string why;
  auto source = OpenXrHandSource::open(why);
  ASSERT_TRUE(source) << why;
  std::optional<HandFrame> frame;
  for (int i = 0; i < 20 && !(frame && !frame->hands.empty()); ++i) frame = source->poll(0.01 * i);
  ASSERT_TRUE(frame);
  ASSERT_EQ(frame->hands.size(), 1u);
  const Hand& h = frame->hands[0];
  EXPECT_EQ(h.side, HandSide::Right);
  // The palm moves +x at 100 mm/s from device (0, 250, 0): after well under a second it is near there.
  EXPECT_NEAR(h.palm_position.y, 250.0, 1e-3);
  EXPECT_NEAR(h.palm_position.z, 0.0, 1e-3);
  EXPECT_GE(h.palm_position.x, 0.0);
  EXPECT_LT(h.palm_position.x, 100.0);
  EXPECT_EQ(classify_pose(h), HandPose::Pointing);
  const double x0 = h.palm_position.x;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto later = source->poll(0.2);
  ASSERT_TRUE(later && later->hands.size() == 1u);
  EXPECT_GT(later->hands[0].palm_position.x, x0 + 5.0) << "the hand moves with the runtime's clock";
}

TEST(OpenXrSource, AHandTheRuntimeLosesLeavesTheFrameAndAStoppedSessionEndsTheSource) {
  use_test_runtime("0.05", "0.3");
  std::string why;
  auto source = OpenXrHandSource::open(why);
  ASSERT_TRUE(source) << why;
  source->poll(0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto lost = source->poll(0.1);
  ASSERT_TRUE(lost);
  EXPECT_TRUE(lost->hands.empty()) << "inactive tracker: no hand";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(source->poll(0.4)) << "the runtime stopped the session: the source has stopped";
}

}  // namespace
}  // namespace airclay
