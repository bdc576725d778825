#include "input/pen/stereo_cameras.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace airclay {
namespace {

cv::Vec3d to_cv(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

// The normalised (undistorted, K removed) image coordinates of a pixel in camera `which`.
cv::Point2d normalised(const StereoCameras& c, int which, const cv::Point2d& pixel) {
  std::vector<cv::Point2d> in{pixel}, out;
  cv::undistortPoints(in, out, cv::Mat(c.camera_matrix[which]), c.distortion[which]);
  return out[0];
}

}  // namespace

StereoCameras StereoCameras::example() {
  StereoCameras c;
  const double f = 0.5 * c.size.width / std::tan(0.5 * 60.0 * CV_PI / 180.0);
  for (int k = 0; k < 2; ++k) {
    c.camera_matrix[k] = cv::Matx33d(f, 0, 319.5, 0, f, 239.5, 0, 0, 1);
    c.distortion[k] = (cv::Mat_<double>(1, 5) << -0.05, 0.01, 0.0, 0.0, 0.0);
  }
  c.translation = cv::Vec3d(-120.0, 0, 0);  // camera 2 is 120 mm to the right of camera 1
  return c;
}

StereoCameras StereoCameras::other_example() {
  StereoCameras c;
  c.size = cv::Size(1280, 800);
  const double f = 0.5 * c.size.width / std::tan(0.5 * 70.0 * CV_PI / 180.0);
  for (int k = 0; k < 2; ++k) {
    c.camera_matrix[k] = cv::Matx33d(f, 0, 639.5, 0, f, 399.5, 0, 0, 1);
    c.distortion[k] = (cv::Mat_<double>(1, 5) << -0.25, 0.08, 0.0, 0.0, 0.0);
  }
  c.translation = cv::Vec3d(-80.0, 0, 0);
  return c;
}

cv::Point2d StereoCameras::project(int which, const glm::dvec3& point) const {
  const cv::Matx33d r = which == 0 ? cv::Matx33d::eye() : rotation;
  const cv::Vec3d t = which == 0 ? cv::Vec3d(0, 0, 0) : translation;
  cv::Vec3d rvec;
  cv::Rodrigues(r, rvec);
  std::vector<cv::Point3d> in{cv::Point3d(point.x, point.y, point.z)};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, rvec, t, cv::Mat(camera_matrix[which]), distortion[which], out);
  return out[0];
}

double StereoCameras::depth(int which, const glm::dvec3& point) const {
  if (which == 0) return point.z;
  return (rotation * to_cv(point) + translation)[2];
}

glm::dvec3 StereoCameras::triangulate(const cv::Point2d& left, const cv::Point2d& right) const {
  return triangulate(left, right, glm::dvec3(0.0), glm::dvec3(0.0));
}

glm::dvec3 StereoCameras::triangulate(const cv::Point2d& left, const cv::Point2d& right, const glm::dvec3& left_shift,
                                      const glm::dvec3& right_shift) const {
  // Camera 1 moved by d1: x1' = x1 - d1; camera 2 by d2: x2 = R (x1 - d2) + T.
  const cv::Vec3d d1(left_shift.x, left_shift.y, left_shift.z), d2(right_shift.x, right_shift.y, right_shift.z);
  const cv::Vec3d t2 = translation - rotation * d2;
  const cv::Matx34d p1(1, 0, 0, -d1[0], 0, 1, 0, -d1[1], 0, 0, 1, -d1[2]);
  const cv::Matx34d p2(rotation(0, 0), rotation(0, 1), rotation(0, 2), t2[0], rotation(1, 0), rotation(1, 1),
                       rotation(1, 2), t2[1], rotation(2, 0), rotation(2, 1), rotation(2, 2), t2[2]);
  const cv::Point2d a = normalised(*this, 0, left), b = normalised(*this, 1, right);
  cv::Mat x;
  cv::triangulatePoints(p1, p2, std::vector<cv::Point2d>{a}, std::vector<cv::Point2d>{b}, x);
  const double w = x.at<double>(3, 0);
  return {x.at<double>(0, 0) / w, x.at<double>(1, 0) / w, x.at<double>(2, 0) / w};
}

double StereoCameras::epipolar_distance(const cv::Point2d& left, const cv::Point2d& right) const {
  // In normalised coordinates the essential matrix E = [T]x R relates the rays: b^T E a = 0; the
  // distance is measured in camera 1's pixels (times its focal length).
  const cv::Point2d a = normalised(*this, 0, left), b = normalised(*this, 1, right);
  const cv::Matx33d tx(0, -translation[2], translation[1], translation[2], 0, -translation[0], -translation[1],
                       translation[0], 0);
  const cv::Vec3d line = (tx * rotation) * cv::Vec3d(a.x, a.y, 1.0);
  const double norm = std::hypot(line[0], line[1]);
  if (norm <= 0) return 1e300;
  return std::abs(line.dot(cv::Vec3d(b.x, b.y, 1.0))) / norm * camera_matrix[1](0, 0);
}

}  // namespace airclay
