// The pen's two cameras live: any stereo pair OpenCV can open (cv::VideoCapture), as two devices or
// one stream with both views side by side. Each camera is read on its own thread and each frame is
// stamped with the host's time as it arrives; `take_pair` hands out the newest left and right frames
// when they are close enough in time to be one pair (late or dropped frames: the pair is skipped, the
// next one comes). A camera that cannot be opened is Missing and tried again every second; one that
// delivers nothing for `stall_seconds` is Stopped and reopened; both come back when the signal does.
//
// A camera is named by a device index ("0"), a device path or URL, or an image sequence pattern
// ("frames/%06d_left.png", OpenCV's CAP_IMAGES: what the tests and recordings play through it).
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "input/pen/synthetic_rig.hpp"

namespace airclay {

enum class CameraStatus { Missing, Running, Stopped };
const char* to_string(CameraStatus s);

struct StereoCaptureOptions {
  std::string left = "0", right = "1";
  std::string side_by_side;      // not empty: one stream, left half and right half (left, right unused)
  double pair_tolerance = 0.02;  // s: two frames further apart in time are not a pair
  double stall_seconds = 1.0;
  double reopen_seconds = 1.0;
  double pace_fps = 0;  // > 0: read no faster than this (image sequences and files arrive at once)
  cv::Size size{640, 480};  // frames of another size are corrupt
};

struct TimedPair {
  double t = 0;  // the later of the two frames' arrival times
  FramePair frames;  // with each frame's arrival time (t_left, t_right)
};

class StereoCapture {
 public:
  explicit StereoCapture(StereoCaptureOptions options, std::function<double()> clock = {});
  ~StereoCapture();
  StereoCapture(const StereoCapture&) = delete;
  StereoCapture& operator=(const StereoCapture&) = delete;

  // The newest pair not handed out yet, when the two views are within pair_tolerance of each other.
  std::optional<TimedPair> take_pair();
  CameraStatus status(int camera) const { return status_[std::size_t(camera)].load(); }  // 0 left, 1 right
  std::size_t corrupt() const { return corrupt_.load(); }  // empty or wrongly sized frames skipped
  std::size_t unpaired() const { return unpaired_.load(); }  // frames that found no partner in time

 private:
  struct Latest {
    cv::Mat frame;
    double t = 0;
    std::uint64_t serial = 0;
  };
  void run(int stream);  // stream 0/1: left/right; 2: side by side into both
  void store(int camera, const cv::Mat& grey, double t);

  StereoCaptureOptions options_;
  std::function<double()> clock_;
  std::atomic<bool> stop_{false};
  std::array<std::atomic<CameraStatus>, 2> status_{CameraStatus::Missing, CameraStatus::Missing};
  std::atomic<std::size_t> corrupt_{0}, unpaired_{0};
  std::mutex mutex_;
  std::array<Latest, 2> latest_;
  std::array<std::uint64_t, 2> taken_{0, 0};
  std::vector<std::thread> threads_;
};

}  // namespace airclay
