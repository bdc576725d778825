// Ultraleap hands through LeapC: the bone-to-hand conversion, and the whole source (dlopen, connect,
// poll, device lost) against the stand-in library in tests/leapc_fake.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "input/hand_pose.hpp"
#include "input/leapc_abi.hpp"
#include "input/leapc_source.hpp"
#include "input/live_sources.hpp"

namespace airclay {
namespace {

TEST(Leapc, BonesBecomeTipsDirectionsAndOpenXrJoints) {
  leapc::Hand in{};
  in.id = 3;
  in.type = 0;
  in.palm.position = {1, 200, 3};
  in.palm.stabilized_position = {1, 201, 3};
  in.palm.normal = {0, -1, 0};
  in.palm.direction = {0, 0, -1};
  in.arm.next_joint = {1, 200, 43};
  for (int k = 0; k < 5; ++k)
    for (int b = 0; b < 4; ++b) {
      in.digits[k].bones[b].prev_joint = {float(k), 200, -10.f * b};
      in.digits[k].bones[b].next_joint = {float(k), 200, -10.f * (b + 1)};
      in.digits[k].is_extended = k == 2;
    }
  const Hand h = hand_from_leapc(in);
  EXPECT_EQ(h.id, 3);
  EXPECT_EQ(h.side, HandSide::Left);
  EXPECT_EQ(h.palm_position, glm::dvec3(1, 200, 3));
  EXPECT_EQ(h.stabilized_position, glm::dvec3(1, 201, 3));
  ASSERT_EQ(h.fingers.size(), 5u);
  EXPECT_EQ(h.fingers[2].tip, glm::dvec3(2, 200, -40));
  EXPECT_NEAR(glm::length(h.fingers[2].direction - glm::dvec3(0, 0, -1)), 0, 1e-12);
  EXPECT_TRUE(h.fingers[2].extended);
  EXPECT_FALSE(h.fingers[1].extended);
  // OpenXR order: palm, wrist, thumb metacarpal..tip (LeapC's empty thumb metacarpal skipped), ...
  EXPECT_EQ(*h.joints[1], glm::dvec3(1, 200, 43));
  EXPECT_EQ(*h.joints[2], glm::dvec3(0, 200, -10));  // thumb: LeapC's proximal base
  EXPECT_EQ(*h.joints[5], glm::dvec3(0, 200, -40));  // thumb tip
  EXPECT_EQ(*h.joints[6], glm::dvec3(1, 200, 0));    // index metacarpal base
  EXPECT_EQ(*h.joints[25], glm::dvec3(4, 200, -40)); // little tip
}

void use_fake_leapc(const char* lost_s) {
  setenv("AIRCLAY_LEAPC", AIRCLAY_FAKE_LEAPC, 1);
  if (lost_s) setenv("AIRCLAY_FAKE_LEAP_LOST_S", lost_s, 1);
  else unsetenv("AIRCLAY_FAKE_LEAP_LOST_S");
}

TEST(LeapcSource, TheProbeFindsTheLibrary) {
  use_fake_leapc(nullptr);
  const auto probes = probe_hand_sensors();
  ASSERT_FALSE(probes.empty());
  EXPECT_TRUE(probes[0].present) << probes[0].detail;
}

TEST(LeapcSource, TracksTheScriptedHandAndLosesItWithTheDevice) {
  use_fake_leapc("0.3");
  std::string why;
  auto source = LeapcHandSource::open(why);
  ASSERT_TRUE(source) << why;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto frame = source->poll(0.02);
  ASSERT_TRUE(frame);
  ASSERT_EQ(frame->hands.size(), 1u);
  const Hand& h = frame->hands[0];
  EXPECT_EQ(h.id, 7);
  EXPECT_EQ(h.side, HandSide::Right);
  EXPECT_NEAR(h.palm_position.y, 250.0, 1e-6);
  EXPECT_LT(h.palm_position.x, 30.0);
  EXPECT_EQ(classify_pose(h), HandPose::Pointing);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto later = source->poll(0.12);
  ASSERT_TRUE(later && later->hands.size() == 1u);
  EXPECT_GT(later->hands[0].palm_position.x, h.palm_position.x + 5.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto lost = source->poll(0.45);
  ASSERT_TRUE(lost) << "a lost device is not the end of the source: it may come back";
  EXPECT_TRUE(lost->hands.empty());
}

TEST(LeapcSource, AMissingLibraryIsNamed) {
  setenv("AIRCLAY_LEAPC", "/nonexistent/libLeapC.so", 1);
  std::string why;
  // The system has no libLeapC.so either: the build and CI machines have none.
  ASSERT_FALSE(LeapcHandSource::open(why)) << "a real libLeapC.so is installed here";
  EXPECT_NE(why.find("libLeapC.so not installed"), std::string::npos) << why;
}

}  // namespace
}  // namespace airclay
