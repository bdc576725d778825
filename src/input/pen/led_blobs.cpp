#include "input/pen/led_blobs.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace airclay {

namespace {

// Pixels of the frame above the threshold are marked in tiles this wide; each group of touching tiles
// is labelled on its own.
constexpr int kTile = 16;

// The blobs of `binary` within `rect` (pixels of other groups blanked), with their weighted centres.
void blobs_in(const cv::Mat& frame, const cv::Mat& binary, const cv::Rect& rect, const BlobOptions& options,
              std::vector<LedBlob>& out, std::vector<double>& brightness) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S, cv::CCL_GRANA);
  for (int label = 1; label < n; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < options.min_area || area > options.max_area) continue;
    const int x0 = stats.at<int>(label, cv::CC_STAT_LEFT), y0 = stats.at<int>(label, cv::CC_STAT_TOP);
    const int w = stats.at<int>(label, cv::CC_STAT_WIDTH), h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    // Weighted by the grey level above the threshold, so the blob's soft edge counts for what it is.
    double sx = 0, sy = 0, sw = 0;
    for (int y = y0; y < y0 + h; ++y) {
      const int* row = labels.ptr<int>(y);
      const unsigned char* grey = frame.ptr<unsigned char>(rect.y + y) + rect.x;
      for (int x = x0; x < x0 + w; ++x) {
        if (row[x] != label) continue;
        const double weight = double(grey[x]) - options.threshold + 1;
        sx += weight * x, sy += weight * y, sw += weight;
      }
    }
    out.push_back({cv::Point2d(rect.x + sx / sw, rect.y + sy / sw), area});
    brightness.push_back(sw);
  }
}

}  // namespace

std::vector<LedBlob> find_led_blobs(const cv::Mat& frame, const BlobOptions& options) {
  if (frame.empty() || frame.type() != CV_8UC1) throw std::invalid_argument("LED blobs: the frame is not 8-bit grey");
  cv::Mat binary;
  cv::threshold(frame, binary, options.threshold, 255, cv::THRESH_BINARY);
  // An infrared frame is dark but for a few lights: labelling all of it took 2-7 ms at 1280 x 800 on
  // one core, most of the chain. The bright pixels (one pass) mark tiles; each group of touching tiles
  // holds whole blobs and is labelled alone.
  std::vector<cv::Point> bright;
  cv::findNonZero(binary, bright);
  std::vector<LedBlob> out;
  std::vector<double> brightness;
  if (bright.empty()) return out;
  cv::Mat tiles = cv::Mat::zeros((frame.rows + kTile - 1) / kTile, (frame.cols + kTile - 1) / kTile, CV_8U);
  for (const cv::Point& p : bright) tiles.at<unsigned char>(p.y / kTile, p.x / kTile) = 255;
  cv::Mat groups, group_stats, group_centres;
  const int n = cv::connectedComponentsWithStats(tiles, groups, group_stats, group_centres, 8, CV_32S, cv::CCL_GRANA);
  const cv::Rect whole(0, 0, frame.cols, frame.rows);
  for (int g = 1; g < n; ++g) {
    const cv::Rect in_tiles(group_stats.at<int>(g, cv::CC_STAT_LEFT), group_stats.at<int>(g, cv::CC_STAT_TOP),
                            group_stats.at<int>(g, cv::CC_STAT_WIDTH), group_stats.at<int>(g, cv::CC_STAT_HEIGHT));
    const cv::Rect rect =
        cv::Rect(in_tiles.x * kTile, in_tiles.y * kTile, in_tiles.width * kTile, in_tiles.height * kTile) & whole;
    cv::Mat mine = binary(rect).clone();
    // Another group's tiles inside this one's bounding box are not this group's.
    for (int ty = in_tiles.y; ty < in_tiles.br().y; ++ty)
      for (int tx = in_tiles.x; tx < in_tiles.br().x; ++tx)
        if (groups.at<int>(ty, tx) != g)
          mine((cv::Rect(tx * kTile, ty * kTile, kTile, kTile) & whole) - rect.tl()).setTo(0);
    blobs_in(frame, mine, rect, options, out, brightness);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return brightness[a] > brightness[b]; });
  std::vector<LedBlob> sorted;
  for (std::size_t i : order) sorted.push_back(out[i]);
  return sorted;
}

}  // namespace airclay
