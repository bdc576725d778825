// Calibration of the two cameras from chessboard image pairs (`airclay calibrate`): the inner corners
// found in each image (cv::findChessboardCorners, refined to sub-pixel), each camera's intrinsics and
// distortion (cv::calibrateCamera), then the second camera's pose relative to the first
// (cv::stereoCalibrate with the intrinsics fixed). The reprojection errors say how well it fits.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "input/pen/stereo_cameras.hpp"
#include "input/pen/synthetic_rig.hpp"

namespace airclay {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};
  double square_mm = 25;
};

struct StereoCalibration {
  StereoCameras cameras;
  double rms_left = 0, rms_right = 0, rms_stereo = 0;  // px
  // After cv::stereoRectify, how far each corner's row in the left view is from its row in the right
  // (RMS, px): what rectified matching would rely on, a check of the whole calibration.
  double rectified_row_rms = 0;
  int pairs_used = 0;                                   // pairs whose board took part
  // Pairs left out: a view's corners reprojected worse than kRejectViewPx and 3x the median view (in
  // either camera); their index among the pairs given and that error (px).
  struct RejectedView {
    int pair = 0;
    double rms_px = 0;
  };
  std::vector<RejectedView> rejected_views;
};
inline constexpr double kRejectViewPx = 0.5;

// Nothing (and `why` says why) when fewer than 3 pairs show the whole board in both images.
std::optional<StereoCalibration> calibrate_stereo(const std::vector<FramePair>& pairs, const ChessboardSpec& board,
                                                  std::string* why = nullptr);

// A chessboard seen by the cameras (for tests and `airclay pen-rig --chessboards`): the board's corner
// (0, 0) at `origin`, its rows along `rotation`'s x and columns along its y (mm, camera 1's frame),
// white squares and a grey margin on a dark background, projected exactly with each camera's distortion.
FramePair render_chessboard(const StereoCameras& cameras, const ChessboardSpec& board, const cv::Matx33d& rotation,
                            const glm::dvec3& origin);

// A varied set of board poses about `distance` mm in front of the cameras.
std::vector<FramePair> chessboard_views(const StereoCameras& cameras, const ChessboardSpec& board, int count,
                                        double distance = 600);

}  // namespace airclay
