// Hand frames from recordings, the device-to-scene mapping, and the cue geometry built on them.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "input/hand_recording.hpp"
#include "input/working_volume.hpp"
#include "render/cues.hpp"
#include "scene/scene_file.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

TEST(HandRecording, ReadsTheShippedTrack) {
  const HandRecording rec = read_hand_recording(test::asset("hands/reach_cube.jsonl"));
  ASSERT_EQ(rec.frames.size(), 91u);
  EXPECT_NEAR(rec.duration(), 3.0, 1e-9);
  const Hand& h = rec.frames[0].hands.at(0);
  EXPECT_EQ(h.side, HandSide::Right);
  ASSERT_NE(h.finger(FingerType::Index), nullptr);
  EXPECT_TRUE(h.finger(FingerType::Index)->extended);
  EXPECT_FALSE(h.finger(FingerType::Middle)->extended);
  EXPECT_EQ(rec.at(1.51)->t, rec.frames[45].t);
  EXPECT_EQ(rec.at(-1)->t, 0.0);
  EXPECT_EQ(rec.at(99)->t, rec.frames.back().t);
}

TEST(HandRecording, WriteReadRoundTrip) {
  const HandRecording rec = read_hand_recording(test::asset("hands/reach_cube.jsonl"));
  const auto path = test::output_dir("hands_roundtrip") / "copy.jsonl";
  write_hand_recording(rec, path);
  const HandRecording again = read_hand_recording(path);
  ASSERT_EQ(again.frames.size(), rec.frames.size());
  EXPECT_EQ(again.frames[60].hands[0].finger(FingerType::Index)->tip, rec.frames[60].hands[0].finger(FingerType::Index)->tip);
}

void expect_recording_error(const std::string& text, const char* fragment) {
  const auto path = test::output_dir("hands_bad") / "bad.jsonl";
  std::ofstream(path) << text;
  try {
    read_hand_recording(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(HandRecording, BadLinesNameTheLine) {
  expect_recording_error("{\"t\": 0}\n{oops\n", "bad.jsonl:2: not valid JSON");
  expect_recording_error("{\"hands\": []}\n", ":1: missing time");
  expect_recording_error("{\"t\": 1}\n{\"t\": 0.5}\n", ":2: time goes backwards");
  expect_recording_error("{\"t\": 0, \"hands\": [{\"palm\": {\"position\": [1, 2]}}]}\n", "\"position\" must be [x, y, z]");
  expect_recording_error("{\"t\": 0, \"hands\": [{\"palm\": {\"position\": [0,0,0]}, \"fingers\": [{\"type\": \"toe\", \"tip\": [0,0,0]}]}]}\n",
                         "finger \"type\"");
  expect_recording_error("", "no frames");
}

TEST(WorkingVolume, DefaultCameraShiftsDown200AndYawTurnsWithTheCamera) {
  EXPECT_EQ(device_to_scene({10, 300, 20}, 0), glm::dvec3(10, 100, 20));
  // A camera looking along -x (yaw 90 degrees): the hand's right (+x) is the screen's right, -z.
  const double yaw = camera_yaw({500, 0, 0}, {0, 0, 0});
  EXPECT_NEAR(yaw, M_PI / 2, 1e-12);
  const glm::dvec3 right = device_direction_to_scene({1, 0, 0}, yaw);
  EXPECT_NEAR(right.z, -1, 1e-12);
  const glm::dvec3 towards_user = device_direction_to_scene({0, 0, 1}, yaw);
  EXPECT_NEAR(towards_user.x, 1, 1e-12);
}

TEST(Cues, DisksSitUnderTheirObjectsAndLightUpWhenATipIsInside) {
  const Scene scene = load_scene(test::asset("default_scene.json"));
  const HandRecording rec = read_hand_recording(test::asset("hands/reach_cube.jsonl"));
  const GridLines grid = build_grid(scene_bounds(scene));
  const Cues before = build_cues(scene, rec.at(0), 0, grid, true);
  const Cues after = build_cues(scene, rec.at(3), 0, grid, true);
  ASSERT_EQ(before.spheres.size(), scene.objects().size());
  for (const CaptureSphere& s : before.spheres) EXPECT_FALSE(s.touched);
  size_t touched = 0;
  for (const CaptureSphere& s : after.spheres) {
    touched += s.touched;
    if (s.touched) {
      EXPECT_EQ(scene.registry.get<Name>(s.entity)->value, "cube");
    }
  }
  EXPECT_EQ(touched, 1u);
  // Each object's disk batch: three disks (floor, front, side) centred on the sphere's projections.
  const CueBatch& disks = before.batches[0];
  const CaptureSphere& s = before.spheres[0];
  ASSERT_EQ(disks.vertices.size() % 9, 0u);
  const size_t per_disk = disks.vertices.size() / 3;
  const glm::dvec3 floor_centre(disks.vertices[0], disks.vertices[1], disks.vertices[2]);
  EXPECT_NEAR(floor_centre.x, s.center.x, 1e-4);
  EXPECT_NEAR(floor_centre.z, s.center.z, 1e-4);
  EXPECT_NEAR(floor_centre.y, grid.floor_y + 0.5, 1e-4);
  const glm::dvec3 front_centre(disks.vertices[per_disk], disks.vertices[per_disk + 1], disks.vertices[per_disk + 2]);
  EXPECT_NEAR(front_centre.x, s.center.x, 1e-4);
  EXPECT_NEAR(front_centre.y, s.center.y, 1e-4);
  EXPECT_NEAR(front_centre.z, grid.back_z + 0.5, 1e-4);
  // The index tip in the scene is the device tip shifted 200 mm down.
  const glm::dvec3 tip = device_to_scene(rec.at(3)->hands[0].finger(FingerType::Index)->tip, 0);
  EXPECT_NE(std::find(after.tips.begin(), after.tips.end(), tip), after.tips.end());
}

}  // namespace
}  // namespace airclay

#include "input/hand_source.hpp"

namespace airclay {
namespace {

TEST(RecordingSource, PlaysInRealTimeStopsOrLoopsWithTimeGoingOn) {
  const HandRecording rec = read_hand_recording(test::asset("hands/reach_cube.jsonl"));
  RecordingSource once(rec, false);
  ASSERT_TRUE(once.poll(0.0).has_value());
  EXPECT_NEAR(once.poll(1.5)->t, 1.5, 1.0 / 30 + 1e-9);
  EXPECT_FALSE(once.poll(3.5).has_value()) << "a finished recording has stopped";
  RecordingSource looping(rec, true);
  const auto a = looping.poll(2.9), b = looping.poll(3.2);
  ASSERT_TRUE(a && b);
  EXPECT_GT(b->t, a->t) << "time goes on across the loop";
  EXPECT_EQ(b->hands[0].finger(FingerType::Index)->tip, rec.at(0.2)->hands[0].finger(FingerType::Index)->tip);
}

TEST(RecordingSource, ASlowCallerGetsTheKeysOfTheFramesItSkipped) {
  // The deformation session presses eight keys in its first 0.8 s; polled at 10 Hz, every one arrives,
  // once, in order, and again on the next loop.
  const HandRecording rec = read_hand_recording(test::asset("sessions/deform_ball.jsonl"));
  std::vector<std::string> expected;
  for (const HandFrame& f : rec.frames) expected.insert(expected.end(), f.keys.begin(), f.keys.end());
  ASSERT_EQ(expected.size(), 8u);
  RecordingSource looping(rec, true);
  std::vector<std::string> got;
  for (double now = 0; now <= 2 * rec.duration() + 1e-9; now += 0.1) {
    const std::optional<HandFrame> f = looping.poll(now);
    got.insert(got.end(), f->keys.begin(), f->keys.end());
  }
  std::vector<std::string> twice = expected;
  twice.insert(twice.end(), expected.begin(), expected.end());
  EXPECT_EQ(got, twice);
}

}  // namespace
}  // namespace airclay
