#include "input/pen/synthetic_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace airclay {
namespace {

// Adds a Gaussian spot (standard deviation sigma px) of the given peak at a sub-pixel centre; none of
// it right of `clip_x` (a covered part).
void splat(cv::Mat& image, const cv::Point2d& centre, double sigma, double peak,
           double clip_x = std::numeric_limits<double>::infinity()) {
  const int reach = int(std::ceil(3.5 * sigma));
  const int x0 = std::max(0, int(std::floor(centre.x)) - reach), x1 = std::min(image.cols - 1, int(std::ceil(centre.x)) + reach);
  const int y0 = std::max(0, int(std::floor(centre.y)) - reach), y1 = std::min(image.rows - 1, int(std::ceil(centre.y)) + reach);
  for (int y = y0; y <= y1; ++y) {
    float* row = image.ptr<float>(y);
    for (int x = x0; x <= x1 && x <= clip_x; ++x) {
      const double dx = x - centre.x, dy = y - centre.y;
      row[x] += float(peak * std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)));
    }
  }
}

}  // namespace

std::vector<AmbientSpot> room_lamps(int n) {
  std::vector<AmbientSpot> out;
  for (int k = 0; k < n; ++k)
    out.push_back({glm::dvec3(-350 + 700.0 * (k + 0.5) / n, (k % 3 - 1) * 180.0, 1200 + 300 * (k % 4)), 8.0, 250});
  return out;
}

std::vector<Glint> room_glints(int n) {
  std::vector<Glint> out;
  for (int k = 0; k < n; ++k) out.push_back({k % 2, cv::Point2d(60 + 90 * k, 420 - 50 * k), 1.5, 230});
  return out;
}

FramePair render_pen_frames(const StereoCameras& cameras, const PenGeometry& pen, const PenPose& pose,
                            const RigOptions& options, std::mt19937& rng) {
  return render_pen_frames(cameras, pen, pose, pose, options, rng);
}

FramePair render_pen_frames(const StereoCameras& cameras, const PenGeometry& pen, const PenPose& left_pose,
                            const PenPose& right_pose, const RigOptions& options, std::mt19937& rng) {
  FramePair out;
  cv::RNG noise(std::uniform_int_distribution<std::uint64_t>()(rng));  // OpenCV's fills a frame at once
  for (int which = 0; which < 2; ++which) {
    const PenPose& pose = which == 0 ? left_pose : right_pose;
    cv::Mat light = cv::Mat::zeros(cameras.size, CV_32F);
    auto spot = [&](const glm::dvec3& p, double radius_mm, double peak, bool half = false) {
      const double z = cameras.depth(which, p);
      if (z <= 1) return;  // behind the camera
      const double sigma = std::max(0.5, radius_mm * cameras.camera_matrix[which](0, 0) / z);
      const cv::Point2d c = cameras.project(which, p);
      splat(light, c, sigma, peak, half ? c.x : std::numeric_limits<double>::infinity());
    };
    for (int led = 0; led < 4; ++led)
      if (pose.lit[std::size_t(led)])
        spot(pen.led_position(led, pose.tip, glm::normalize(pose.axis)), options.led_radius_mm, options.peak,
             pose.half_covered[std::size_t(led)]);
    for (const AmbientSpot& a : options.ambient) spot(a.position, a.radius_mm, a.peak);
    for (const Glint& g : options.glints)
      if (g.camera == which) splat(light, g.centre, g.sigma_px, g.peak);
    cv::Mat grain(cameras.size, CV_32F);
    noise.fill(grain, cv::RNG::NORMAL, 8.0, options.noise_sigma);  // a dark background of 8, noisy
    cv::Mat& frame = which == 0 ? out.left : out.right;
    cv::Mat(light + grain).convertTo(frame, CV_8UC1);  // rounds and saturates
  }
  return out;
}

}  // namespace airclay
