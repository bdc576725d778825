#include "input/pen/led_blobs.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace airclay {

std::vector<LedBlob> find_led_blobs(const cv::Mat& frame, const BlobOptions& options) {
  if (frame.empty() || frame.type() != CV_8UC1) throw std::invalid_argument("LED blobs: the frame is not 8-bit grey");
  cv::Mat binary, labels, stats, centroids;
  cv::threshold(frame, binary, options.threshold, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  std::vector<LedBlob> out;
  std::vector<double> brightness;
  for (int label = 1; label < n; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < options.min_area || area > options.max_area) continue;
    const int x0 = stats.at<int>(label, cv::CC_STAT_LEFT), y0 = stats.at<int>(label, cv::CC_STAT_TOP);
    const int w = stats.at<int>(label, cv::CC_STAT_WIDTH), h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    // Weighted by the grey level above the threshold, so the blob's soft edge counts for what it is.
    double sx = 0, sy = 0, sw = 0;
    for (int y = y0; y < y0 + h; ++y) {
      const int* row = labels.ptr<int>(y);
      const unsigned char* grey = frame.ptr<unsigned char>(y);
      for (int x = x0; x < x0 + w; ++x) {
        if (row[x] != label) continue;
        const double weight = double(grey[x]) - options.threshold + 1;
        sx += weight * x, sy += weight * y, sw += weight;
      }
    }
    out.push_back({cv::Point2d(sx / sw, sy / sw), area});
    brightness.push_back(sw);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return brightness[a] > brightness[b]; });
  std::vector<LedBlob> sorted;
  for (std::size_t i : order) sorted.push_back(out[i]);
  return sorted;
}

}  // namespace airclay
