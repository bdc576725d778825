// OpenCV's image files and cameras, loaded on first use. OpenCV's imgcodecs and videoio pull in 139
// and 243 shared libraries (GStreamer, FFmpeg, codecs); linked into the binary they were loaded at
// every start and were 57 % of the CLI's 0.3 s start. They live in a module of their own
// (libairclay_opencv_io.so, beside the binary) that the pen's recordings, tracking and live cameras
// load when they first read or write an image or open a camera.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace airclay::opencv_io {

// The image in a file (cv::IMREAD_* flags), empty where it cannot be read.
cv::Mat read_image(const std::filesystem::path& file, int flags);
// Writes it in the format its extension names; false where it could not.
bool write_image(const std::filesystem::path& file, const cv::Mat& image);

// A camera or video OpenCV can open: a device number ("0"), an image sequence ("frames_%03d.png")
// or a video file or stream.
class Camera {
 public:
  virtual ~Camera() = default;
  virtual bool read(cv::Mat& frame) = 0;  // false at the end or when the device stopped
};
// Nothing where it cannot be opened. Not safe from two threads at once (the callers take turns).
std::unique_ptr<Camera> open_camera(const std::string& name);

// Thrown where the module cannot be loaded: names the places looked in and why.
struct ModuleMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The module's table (internal: the module defines airclay_opencv_io_table returning one).
struct Table {
  cv::Mat (*read_image)(const std::string& file, int flags);
  bool (*write_image)(const std::string& file, const cv::Mat& image);
  Camera* (*open_camera)(const std::string& name);
};

}  // namespace airclay::opencv_io
