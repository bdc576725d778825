// The live camera path (input/pen/stereo_capture) through OpenCV's own capture: the synthetic rig's
// frames played as image sequences (CAP_IMAGES) at 30 frames a second, as two cameras and as one
// side-by-side stream; a camera missing; a stream that ends (stopped) and comes back.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <thread>

#include "input/pen/pen_recording.hpp"
#include "input/pen/pen_tracker.hpp"
#include "input/pen/pen_source.hpp"
#include "input/pen/stereo_capture.hpp"
#include "fake_sensor_unit.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

std::filesystem::path rig_frames(const std::string& name) {
  const auto dir = test::output_dir(name);
  RigPath path;
  path.depth = 500, path.seconds = 0.5;
  write_synthetic_recording(dir, path, StereoCameras::example(), {}, false);
  return dir;
}

// Pairs taken for `seconds`, tracked.
struct Played {
  int pairs = 0, tracked = 0;
};
Played play(StereoCapture& capture, double seconds) {
  PenTracker tracker(StereoCameras::example(), PenGeometry{});
  Played p;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (auto pair = capture.take_pair()) {
      ++p.pairs;
      if (tracker.track(pair->frames)) ++p.tracked;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return p;
}

TEST(StereoCapture, TwoCamerasGivePairsTheTrackerFindsThePenIn) {
  const auto dir = rig_frames("stereo_capture_two");
  StereoCaptureOptions o;
  o.left = (dir / "frames" / "%06d_left.png").string();
  o.right = (dir / "frames" / "%06d_right.png").string();
  o.pace_fps = 30, o.pair_tolerance = 1.0 / 30;  // two unsynchronised threads: up to a frame apart
  StereoCapture capture(o);
  const Played p = play(capture, 0.4);
  EXPECT_EQ(capture.status(0), CameraStatus::Running);
  EXPECT_EQ(capture.status(1), CameraStatus::Running);
  EXPECT_GE(p.pairs, 6);
  EXPECT_EQ(p.tracked, p.pairs);
}

TEST(StereoCapture, OneSideBySideStreamIsSplitIntoTheTwoViews) {
  const auto dir = rig_frames("stereo_capture_sbs");
  for (int i = 0; i < 15; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d_", i);
    cv::Mat both;
    cv::hconcat(cv::imread((dir / "frames" / (std::string(name) + "left.png")).string(), cv::IMREAD_GRAYSCALE),
                cv::imread((dir / "frames" / (std::string(name) + "right.png")).string(), cv::IMREAD_GRAYSCALE), both);
    ASSERT_TRUE(cv::imwrite((dir / (std::string(name) + "both.png")).string(), both));
  }
  StereoCaptureOptions o;
  o.side_by_side = (dir / "%06d_both.png").string();
  o.pace_fps = 30;
  StereoCapture capture(o);
  const Played p = play(capture, 0.4);
  EXPECT_GE(p.pairs, 8);
  EXPECT_EQ(p.tracked, p.pairs) << "one stream: the halves are always a pair";
}

TEST(StereoCapture, AMissingCameraGivesNoPairsAndAStreamThatEndsStopsThenComesBack) {
  const auto dir = rig_frames("stereo_capture_faults");
  StereoCaptureOptions o;
  o.left = (dir / "nothing" / "%06d.png").string();
  o.right = (dir / "frames" / "%06d_right.png").string();
  o.pace_fps = 60, o.stall_seconds = 0.2, o.reopen_seconds = 0.2;
  {
    StereoCapture capture(o);
    const Played p = play(capture, 0.3);
    EXPECT_EQ(capture.status(0), CameraStatus::Missing);
    EXPECT_EQ(p.pairs, 0);
  }
  // Both present; the 15 frames last 0.25 s at 60 a second, then nothing: stopped, reopened (the
  // sequence starts again: the signal is back) and pairs flow again.
  o.left = (dir / "frames" / "%06d_left.png").string();
  o.pair_tolerance = 1.0 / 60;
  StereoCapture capture(o);
  bool saw_stopped = false;
  int pairs_after = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < until) {
    if (capture.status(0) == CameraStatus::Stopped) saw_stopped = true;
    if (capture.take_pair() && saw_stopped) ++pairs_after;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_TRUE(saw_stopped);
  EXPECT_GT(pairs_after, 3);
}

TEST(StereoCapture, FramesOfTheWrongSizeAreCountedAndSkipped) {
  const auto dir = test::output_dir("stereo_capture_size");
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 5; ++i)
    cv::imwrite((dir / ("small_" + std::to_string(i) + ".png")).string(), cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)));
  StereoCaptureOptions o;
  o.left = o.right = (dir / "small_%d.png").string();
  o.pace_fps = 100;
  StereoCapture capture(o);
  // Five frames at 100 a second: 50 ms, given up to 5 s (the suite's other tests load both cores,
  // and the capture thread opens the video module first).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (capture.corrupt() < 4u && std::chrono::steady_clock::now() < until) {
    EXPECT_FALSE(capture.take_pair());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(capture.take_pair());
  EXPECT_GE(capture.corrupt(), 4u);
}

TEST(LivePenSource, TracksFromLiveCamerasAndTheUnitEndsTheStrokeWhenTheCamerasStopAndResumes) {
  // The live source end to end: the rig's frames through OpenCV's capture at 30 a second, a sensor
  // unit (fake) over the HID transport; the unit unplugged (tracking goes on with the cameras); the
  // sequence ends (the cameras stop: one "lost" sample ends the stroke), then comes back.
  const auto dir = rig_frames("live_pen_source");
  StereoCaptureOptions capture;
  capture.left = (dir / "frames" / "%06d_left.png").string();
  capture.right = (dir / "frames" / "%06d_right.png").string();
  capture.pace_fps = 30, capture.pair_tolerance = 1.0 / 30, capture.stall_seconds = 0.2, capture.reopen_seconds = 0.3;
  auto unit = std::make_unique<test::FakeUnit>();
  test::FakeUnit* device = unit.get();
  TrackOptions options;
  options.coast_seconds = 0.1;
  LivePenSource pen(StereoCameras::example(), PenGeometry{}, options, capture, std::move(unit));
  std::vector<PenSample> samples;
  auto play_for = [&](double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      for (const PenSample& s : pen.poll(0)) samples.push_back(s);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };
  play_for(0.3);
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.back().quality, PenQuality::Tracked);
  EXPECT_EQ(pen.status().text(), "cameras running/running, sensor unit connected, pen tracked (4 LEDs)");
  EXPECT_TRUE(samples.back().orientation) << "the unit's samples reach the orientation filter";
  device->plugged = false;
  samples.clear();
  play_for(0.1);
  EXPECT_EQ(pen.status().sensor, SensorStatus::Missing);
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.back().quality, PenQuality::Tracked) << "the cameras alone go on";
  // The 15 frames are done by 0.5 s: the cameras stall, a lost sample ends the stroke, the sequence is
  // reopened and the pen is tracked again.
  samples.clear();
  play_for(1.2);
  const auto lost = std::find_if(samples.begin(), samples.end(), [](const PenSample& s) { return s.quality == PenQuality::Lost; });
  ASSERT_NE(lost, samples.end()) << "the stroke ends when the cameras stop";
  EXPECT_TRUE(std::any_of(lost, samples.end(), [](const PenSample& s) { return s.quality == PenQuality::Tracked; }))
      << "tracked again when the frames come back";
  EXPECT_NE(pen.status().text().find("sensor unit missing"), std::string::npos) << pen.status().text();
}

}  // namespace
}  // namespace airclay
