// Cameras that expose apart: each camera's time in the recording (format version 2, version 1 still
// read), the tracker aligning a moving pen's two views to the pair's time, and the Kalman filter taking
// what is left through its velocity. The rig's square (a hand's stroke: up to 450 mm/s, 5 m/s^2) with
// the right camera 0-10 ms after the left.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>  // its flags only

#include "core/error.hpp"
#include "input/pen/opencv_io.hpp"
#include "input/pen/pen_samples.hpp"
#include "input/pen/pen_tracker.hpp"
#include "test_paths.hpp"

namespace airclay {
namespace {

TEST(PenTiming, TriangulationWithMovedCamerasFindsThePointAtTheWantedTime) {
  const StereoCameras cameras = StereoCameras::example();
  const glm::dvec3 p(-20, 40, 500), v(300, -150, 80);  // mm/s
  const double t_left = -0.004, t_right = 0.004;
  const cv::Point2d a = cameras.project(0, p + v * t_left), b = cameras.project(1, p + v * t_right);
  EXPECT_GT(glm::length(cameras.triangulate(a, b) - p), 5.0);  // as if one instant: far off in depth
  EXPECT_LT(glm::length(cameras.triangulate(a, b, -v * t_left, -v * t_right) - p), 1e-6);
}

double rms_camera_tip(const RigPath& path, bool tell_times) {
  const StereoCameras cameras = StereoCameras::example();
  PenTracker tracker(cameras, PenGeometry{});
  std::mt19937 rng(path.seed);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < int(path.seconds * path.fps); ++i) {
    const double t_left = i / path.fps, t_right = t_left + path.camera_offset_s;
    FramePair frames = render_pen_frames(cameras, tracker.pen(), rig_pose(path, t_left), rig_pose(path, t_right), path.room, rng);
    if (tell_times) frames.t_left = t_left, frames.t_right = t_right;
    const auto tip = tracker.track(frames);
    if (!tip) continue;
    sum += std::pow(glm::length(tip->tip - rig_pose(path, 0.5 * (t_left + t_right)).tip), 2);
    ++n;
  }
  // Told the times, every pair is tracked; as one instant the LEDs off their epipolar lines are lost.
  if (tell_times) {
    EXPECT_EQ(n, int(path.seconds * path.fps));
  }
  return std::sqrt(sum / std::max(n, 1));
}

TEST(PenTiming, TheTrackerAlignsTheTwoExposures) {
  RigPath path;
  path.kind = "square", path.seconds = 4, path.camera_offset_s = 0.008;
  const double told = rms_camera_tip(path, true), untold = rms_camera_tip(path, false);
  path.camera_offset_s = 0;
  const double together = rms_camera_tip(path, true);
  std::cout << "camera tip RMS on the square, right camera 8 ms late: " << untold << " mm as one instant, " << told
            << " mm aligned (exposed together: " << together << ")\n";
  EXPECT_GT(untold, 4.0);
  EXPECT_LT(told, 0.2 * untold);
}

double rms_filtered(const RigPath& path, bool sensors) {
  const std::vector<PenSample> samples = replay(track_rig(path, StereoCameras::example(), PenGeometry{}, sensors));
  double sum = 0;
  int n = 0;
  for (const PenSample& s : samples)
    if (s.quality == PenQuality::Tracked) sum += std::pow(glm::length(s.tip - rig_pose(path, s.t).tip), 2), ++n;
  return std::sqrt(sum / std::max(n, 1));
}

TEST(PenTiming, TheFusedTipIsAsGoodApartAsTogether) {
  RigPath path;
  path.kind = "square", path.seconds = 4;
  const double together = rms_filtered(path, true);
  for (double offset : {0.002, 0.005, 0.010}) {
    path.camera_offset_s = offset;
    const double apart = rms_filtered(path, true);
    std::cout << "fused tip RMS, right camera " << offset * 1000 << " ms late: " << apart << " mm (together " << together << ")\n";
    EXPECT_LT(apart, 1.5 * together) << offset;
  }
}

TEST(PenTiming, SamplesAtTheSensorsRateBetweenFrames) {
  // The square at 60 cm, sensors at 120 Hz, cameras at 30: three samples between each two frames,
  // carried by the sensor unit's acceleration, about as close to the truth as the frames' own; a
  // consumer of the frames alone holding the last one is millimetres behind at those times.
  RigPath path;
  path.kind = "square", path.depth = 600, path.seconds = 4;
  TrackOptions options;
  options.sensor_rate_samples = true;
  TrackReport report;
  const std::vector<PenSample> samples = replay(track_rig(path), options, &report);
  EXPECT_EQ(report.frames, 120u);
  EXPECT_GE(report.between_frames, 3u * 119u - 3u);
  EXPECT_EQ(samples.size(), report.frames + report.between_frames);
  double frames = 0, between = 0, held = 0;
  int n_frames = 0, n_between = 0;
  const PenSample* last_frame = nullptr;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(samples[i].t, samples[i - 1].t);
    }
    const PenSample& s = samples[i];
    const glm::dvec3 truth = rig_pose(path, s.t).tip;
    if (s.t < 0.5 || s.quality != PenQuality::Tracked) continue;
    if (!s.between_frames) {
      frames += std::pow(glm::length(s.tip - truth), 2), ++n_frames;
      last_frame = &s;
      continue;
    }
    EXPECT_FALSE(s.camera_tip);
    between += std::pow(glm::length(s.tip - truth), 2), ++n_between;
    if (last_frame) held += std::pow(glm::length(last_frame->tip - truth), 2);
  }
  frames = std::sqrt(frames / n_frames), between = std::sqrt(between / n_between), held = std::sqrt(held / n_between);
  std::cout << "between frames: " << between << " mm RMS (frames " << frames << ", the last frame held " << held << ")\n";
  EXPECT_LT(between, 2 * frames);
  EXPECT_LT(between, 0.2);
  EXPECT_GT(held, 10 * between);
}

TEST(PenTiming, RecordingsKeepEachCamerasTimeAndVersionOneIsRead) {
  const auto dir = test::output_dir("pen_timing_recording");
  RigPath path;
  path.kind = "line", path.seconds = 1, path.camera_offset_s = 0.006;
  write_synthetic_recording(dir, path);
  const PenRecording r = read_pen_recording(dir);
  ASSERT_EQ(r.frames.size(), 30u);
  EXPECT_NEAR(r.frames[3].t_right - r.frames[3].t_left, 0.006, 1e-9);
  EXPECT_NEAR(r.frames[3].t, 0.1 + 0.003, 1e-9);
  TrackReport report;
  const std::vector<PenSample> samples = track_recording(r, {}, &report);
  EXPECT_EQ(report.tracked, 30u);
  EXPECT_NEAR(samples[3].t, 0.103, 1e-9);

  // Version 1: one time a pair.
  {
    std::ofstream frames(dir / "frames.jsonl");
    frames << R"({"t": 0.0, "left": "frames/000000_left.png", "right": "frames/000000_right.png"})" << '\n';
    frames << R"({"t": 0.5, "left": "frames/000001_left.png", "right": "frames/000001_right.png"})" << '\n';
  }
  nlohmann::json cameras = nlohmann::json::parse(std::ifstream(dir / "cameras.json"));
  EXPECT_EQ(cameras["version"], 2);
  cameras["version"] = 1;
  std::ofstream(dir / "cameras.json") << cameras.dump();
  const PenRecording old = read_pen_recording(dir);
  ASSERT_EQ(old.frames.size(), 2u);
  EXPECT_EQ(old.frames[1].t_left, 0.5);
  EXPECT_EQ(old.frames[1].t_right, 0.5);

  // A pair whose cameras are further apart than one frame pair can be.
  std::ofstream(dir / "frames.jsonl") << R"({"t_left": 0.0, "t_right": 0.25, "left": "a.png", "right": "b.png"})" << '\n';
  try {
    read_pen_recording(dir);
    FAIL() << "a pair 250 ms apart was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames.jsonl:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not of one frame pair"), std::string::npos) << e.what();
  }
}

// A PNG whose header declares 30000 x 30000 (its data a few rows): OpenCV's default bound of a
// gigapixel let two of them decode for two minutes to an out-of-memory in `calibrate`; airclay's bound
// of 64 Mpx refuses it at the header.
std::uint32_t crc32(const unsigned char* data, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(PenFrames, AnImageDeclaringAHugeSizeIsRefusedAtItsHeader) {
  const auto dir = test::output_dir("pen_huge_png");
  ASSERT_TRUE(opencv_io::write_image(dir / "small.png", cv::Mat::zeros(10, 10, CV_8U)));
  std::ifstream in(dir / "small.png", std::ios::binary);
  std::vector<unsigned char> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(png.size(), 33u);
  // IHDR's width and height (big-endian) at bytes 16-23, its CRC over type and data at 29-32.
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < 4; ++b) png[std::size_t(16 + 4 * k + b)] = (30000u >> (8 * (3 - b))) & 0xffu;
  const std::uint32_t crc = crc32(png.data() + 12, 17);
  for (int b = 0; b < 4; ++b) png[std::size_t(29 + b)] = (crc >> (8 * (3 - b))) & 0xffu;
  std::ofstream(dir / "huge.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(opencv_io::read_image(dir / "huge.png", cv::IMREAD_GRAYSCALE).empty());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

}  // namespace
}  // namespace airclay
