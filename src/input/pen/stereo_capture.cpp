#include "input/pen/stereo_capture.hpp"
#include "input/pen/opencv_io.hpp"
#include "input/pen/steady_clock.hpp"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <mutex>

namespace airclay {
namespace {

// OpenCV's capture backends (GStreamer, V4L2, FFmpeg) are not safe to open or close from two threads
// at once: `airclay run --pen live` with both cameras missing, the two threads probing at the same
// moment, crashed once in CI (OpenCV issue 7275 and others report the same). Opening and closing
// take turns; reading stays parallel.
std::mutex& backend_mutex() {
  static std::mutex m;
  return m;
}

std::unique_ptr<opencv_io::Camera> open_camera(const std::string& name) {
  const std::lock_guard lock(backend_mutex());
  return opencv_io::open_camera(name);
}

void close_camera(std::unique_ptr<opencv_io::Camera>& capture) {
  const std::lock_guard lock(backend_mutex());
  capture.reset();
}

}  // namespace

const char* to_string(CameraStatus s) {
  switch (s) {
    case CameraStatus::Missing: return "missing";
    case CameraStatus::Running: return "running";
    case CameraStatus::Stopped: return "stopped";
  }
  return "?";
}

StereoCapture::StereoCapture(StereoCaptureOptions options, std::function<double()> clock)
    : options_(std::move(options)), clock_(clock ? std::move(clock) : steady_seconds) {
  if (!options_.side_by_side.empty()) {
    threads_.emplace_back([this] { run(2); });
  } else {
    threads_.emplace_back([this] { run(0); });
    threads_.emplace_back([this] { run(1); });
  }
}

StereoCapture::~StereoCapture() {
  stop_ = true;
  for (std::thread& t : threads_) t.join();
}

void StereoCapture::store(int camera, const cv::Mat& grey, double t) {
  std::lock_guard lock(mutex_);
  Latest& l = latest_[std::size_t(camera)];
  if (l.serial > taken_[std::size_t(camera)]) ++unpaired_;  // overwritten before it found its partner
  grey.copyTo(l.frame);
  l.t = t;
  ++l.serial;
}

void StereoCapture::run(int stream) {
  const std::string name = stream == 2 ? options_.side_by_side : stream == 0 ? options_.left : options_.right;
  const std::vector<int> cameras = stream == 2 ? std::vector<int>{0, 1} : std::vector<int>{stream};
  auto set_status = [&](CameraStatus s) {
    for (int c : cameras) status_[std::size_t(c)] = s;
  };
  auto wait = [&](double seconds) { wait_unless_stopped(stop_, clock_, seconds); };
  const cv::Size expected = stream == 2 ? cv::Size(2 * options_.size.width, options_.size.height) : options_.size;
  std::unique_ptr<opencv_io::Camera> capture;
  cv::Mat frame, grey;
  double last_frame = 0, last_read = 0;
  while (!stop_) {
    if (!capture) {
      if (!(capture = open_camera(name))) {
        set_status(CameraStatus::Missing);
        wait(options_.reopen_seconds);
        continue;
      }
      set_status(CameraStatus::Running);
      last_frame = clock_();
    }
    if (options_.pace_fps > 0) wait(last_read + 1.0 / options_.pace_fps - clock_());
    last_read = clock_();
    if (!capture->read(frame) || frame.empty()) {
      // A device that stopped, or a sequence at its end: stalled after stall_seconds, then reopened.
      if (clock_() - last_frame > options_.stall_seconds) {
        set_status(CameraStatus::Stopped);
        close_camera(capture);
        wait(options_.reopen_seconds);
      } else {
        wait(0.005);
      }
      continue;
    }
    const double t = clock_();
    last_frame = t;
    set_status(CameraStatus::Running);
    if (frame.size() != expected) {
      ++corrupt_;
      continue;
    }
    if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    else if (frame.channels() == 4) cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
    else grey = frame;
    if (stream == 2) {
      store(0, grey(cv::Rect(0, 0, options_.size.width, options_.size.height)), t);
      store(1, grey(cv::Rect(options_.size.width, 0, options_.size.width, options_.size.height)), t);
    } else {
      store(stream, grey, t);
    }
  }
  close_camera(capture);
}

std::optional<TimedPair> StereoCapture::take_pair() {
  std::lock_guard lock(mutex_);
  const Latest &l = latest_[0], &r = latest_[1];
  if (l.serial == taken_[0] || r.serial == taken_[1] || l.frame.empty() || r.frame.empty()) return std::nullopt;
  if (std::abs(l.t - r.t) > options_.pair_tolerance) {
    // Too far apart: the older one will not find its partner; wait for a newer one.
    ++unpaired_;
    taken_[l.t < r.t ? 0 : 1] = (l.t < r.t ? l : r).serial;
    return std::nullopt;
  }
  taken_ = {l.serial, r.serial};
  // Each camera's own time: the tracker aligns a moving pen's two views to the pair's time between them.
  return TimedPair{std::max(l.t, r.t), FramePair{l.frame.clone(), r.frame.clone(), l.t, r.t}};
}

}  // namespace airclay
