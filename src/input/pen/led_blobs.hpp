// The first two steps of the pen's video chain (thesis section 2.3.2): the infrared frame thresholded
// to a binary image, and the bright blobs in it found with their intensity-weighted centroids (sub-pixel:
// a blob a few pixels wide gives its centre to a tenth of a pixel).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace airclay {

struct LedBlob {
  cv::Point2d centre;  // px, intensity-weighted over the blob's pixels
  int area = 0;        // pixels above the threshold
};

struct BlobOptions {
  int threshold = 100;  // 8-bit grey level
  int min_area = 2;     // smaller specks are noise
  int max_area = 4000;  // larger ones are not an LED (a reflection, the sun)
};

// The blobs of an 8-bit single-channel frame, brightest-first. Throws std::invalid_argument for another
// image type.
std::vector<LedBlob> find_led_blobs(const cv::Mat& frame, const BlobOptions& options = {});

}  // namespace airclay
