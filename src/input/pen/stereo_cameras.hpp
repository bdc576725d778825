// The two infrared cameras that watch the pen (thesis section 2.3): intrinsics and distortion of each,
// and where the second sits relative to the first (x2 = R x1 + T, OpenCV's convention; millimetres,
// camera 1's frame is the tracking space). Projection and triangulation go through OpenCV's calib3d
// (projectPoints, undistortPoints, triangulatePoints), so a calibration from `cv::stereoCalibrate`
// drops in unchanged.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "core/math.hpp"

namespace airclay {

struct StereoCameras {
  cv::Size size{640, 480};
  cv::Matx33d camera_matrix[2];
  cv::Mat distortion[2];  // 1x5 (k1, k2, p1, p2, k3), or empty
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0, 0, 0};
  // Camera 1's frame from the world frame of the sensor unit's filter (z up, x magnetic north): what
  // turns the unit's accelerations into the cameras' frame. The default: cameras looking north,
  // level (camera x east, y down, z north).
  glm::dmat3 world_to_camera{glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0)};

  // A pair 120 mm apart, parallel, 60 degrees across (f = 554 px at 640 x 480), mild distortion:
  // what the synthetic rig and the tests use.
  static StereoCameras example();
  // Other cameras, as another maker's: 1280 x 800, 70 degrees across, 80 mm apart, strong barrel
  // distortion (k1 = -0.25, k2 = 0.08).
  static StereoCameras other_example();

  // Pixel position of a point (mm, camera 1's frame) in camera `which` (0 or 1).
  cv::Point2d project(int which, const glm::dvec3& point) const;
  // Depth of a point along camera `which`'s optical axis (mm).
  double depth(int which, const glm::dvec3& point) const;
  // The point two pixel positions (left in camera 0, right in camera 1) see, by linear triangulation
  // of the undistorted rays.
  glm::dvec3 triangulate(const cv::Point2d& left, const cv::Point2d& right) const;
  // The same for a point that moved between the two exposures: the left view saw it `left_shift` (mm,
  // camera 1's frame) before the instant wanted, the right view `right_shift` before. Moving a camera
  // with the point sees what the still camera saw, so each camera is moved by its shift.
  glm::dvec3 triangulate(const cv::Point2d& left, const cv::Point2d& right, const glm::dvec3& left_shift,
                         const glm::dvec3& right_shift) const;
  // How far (px) `right` lies from the epipolar line of `left` in camera 1 (distorted pixels:
  // undistorted first).
  double epipolar_distance(const cv::Point2d& left, const cv::Point2d& right) const;
};

}  // namespace airclay
