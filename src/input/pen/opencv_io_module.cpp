// The module behind input/pen/opencv_io.hpp: the only code linked with OpenCV's imgcodecs and videoio.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "input/pen/opencv_io.hpp"

namespace airclay::opencv_io {
namespace {

class VideoCamera : public Camera {
 public:
  bool open(const std::string& name) {
    if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) return capture_.open(std::stoi(name), cv::CAP_ANY);
    if (name.find('%') != std::string::npos) return capture_.open(name, cv::CAP_IMAGES);
    return capture_.open(name, cv::CAP_ANY);
  }
  bool read(cv::Mat& frame) override { return capture_.read(frame); }
  ~VideoCamera() override { capture_.release(); }

 private:
  cv::VideoCapture capture_;
};

cv::Mat read(const std::string& file, int flags) { return cv::imread(file, flags); }

bool write(const std::string& file, const cv::Mat& image) {
  try {
    return cv::imwrite(file, image);
  } catch (const cv::Exception&) {  // an extension no encoder knows
    return false;
  }
}

Camera* open(const std::string& name) {
  auto camera = std::make_unique<VideoCamera>();
  return camera->open(name) ? camera.release() : nullptr;
}

const Table kTable{read, write, open};

}  // namespace
}  // namespace airclay::opencv_io

extern "C" __attribute__((visibility("default"))) const airclay::opencv_io::Table* airclay_opencv_io_table() {
  return &airclay::opencv_io::kTable;
}
