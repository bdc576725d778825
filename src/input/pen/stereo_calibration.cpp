#include "input/pen/stereo_calibration.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace airclay {
namespace {

std::vector<cv::Point3f> board_points(const ChessboardSpec& board) {
  std::vector<cv::Point3f> out;
  for (int r = 0; r < board.inner_corners.height; ++r)
    for (int c = 0; c < board.inner_corners.width; ++c)
      out.emplace_back(float((c + 1) * board.square_mm), float((r + 1) * board.square_mm), 0.f);
  return out;
}

// The refinement's half window: under half the shortest side of a square as the board is seen, so the
// window never reaches the next corner (a fixed 7 px put corners up to 7 px off on a foreshortened
// view), and 2-10 px.
int corner_window(const std::vector<cv::Point2f>& found, const cv::Size& inner) {
  double shortest = 1e300;
  for (int r = 0; r < inner.height; ++r)
    for (int c = 0; c < inner.width; ++c) {
      const cv::Point2f p = found[std::size_t(r * inner.width + c)];
      if (c + 1 < inner.width) shortest = std::min(shortest, double(cv::norm(found[std::size_t(r * inner.width + c + 1)] - p)));
      if (r + 1 < inner.height) shortest = std::min(shortest, double(cv::norm(found[std::size_t((r + 1) * inner.width + c)] - p)));
    }
  return std::clamp(int(0.4 * shortest), 2, 10);
}

std::optional<std::vector<cv::Point2f>> corners(const cv::Mat& image, const ChessboardSpec& board) {
  std::vector<cv::Point2f> found;
  // The fast check first: an image without a board is given up in milliseconds (four pairs without
  // one took over ten minutes).
  if (!cv::findChessboardCorners(image, board.inner_corners, found,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK))
    return std::nullopt;
  const int half = corner_window(found, board.inner_corners);
  cv::cornerSubPix(image, found, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01));
  return found;
}

}  // namespace

std::optional<StereoCalibration> calibrate_stereo(const std::vector<FramePair>& pairs, const ChessboardSpec& board,
                                                  std::string* why) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> left, right;
  std::vector<int> pair_of;  // each view's index among the pairs
  cv::Size size;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const FramePair& p = pairs[i];
    if (p.left.empty() || p.right.empty()) continue;
    size = p.left.size();
    const auto l = corners(p.left, board), r = corners(p.right, board);
    if (!l || !r) continue;
    pair_of.push_back(int(i));
    object.push_back(board_points(board));
    left.push_back(*l);
    right.push_back(*r);
  }
  // Views whose corners reproject badly in either camera (a board found wrongly, blurred, partly
  // corners of another pattern) are dropped and listed, and the rest calibrated again.
  auto calibrate_pair = [&](StereoCalibration& c, std::vector<double>& per_view) {
    cv::Mat k[2], d[2], errors[2];
    std::vector<cv::Mat> rv, tv;
    // k3 fixed at 0: with a dozen views it trades against the focal length (measured: the baseline's
    // depth component came out 5 mm off with it free).
    const int flags = cv::CALIB_FIX_K3;
    cv::Mat no_std_int, no_std_ext;
    c.rms_left = cv::calibrateCamera(object, left, size, k[0], d[0], rv, tv, no_std_int, no_std_ext, errors[0], flags);
    c.rms_right = cv::calibrateCamera(object, right, size, k[1], d[1], rv, tv, no_std_int, no_std_ext, errors[1], flags);
    per_view.assign(object.size(), 0.0);
    for (std::size_t v = 0; v < object.size(); ++v)
      per_view[v] = std::max(errors[0].at<double>(int(v)), errors[1].at<double>(int(v)));
    cv::Mat r, t, e, f;
    c.rms_stereo = cv::stereoCalibrate(object, left, right, k[0], d[0], k[1], d[1], size, r, t, e, f, cv::CALIB_FIX_INTRINSIC);
    for (int i = 0; i < 2; ++i) {
      c.cameras.camera_matrix[i] = cv::Matx33d(k[i]);
      c.cameras.distortion[i] = d[i].reshape(1, 1).clone();
    }
    c.cameras.rotation = cv::Matx33d(r);
    c.cameras.translation = cv::Vec3d(t);
  };
  if (object.size() < 3) {
    if (why)
      *why = "the whole " + std::to_string(board.inner_corners.width) + "x" + std::to_string(board.inner_corners.height) +
             " board was found in both images of " + std::to_string(object.size()) + " pairs (at least 3 needed)";
    return std::nullopt;
  }
  StereoCalibration c;
  c.cameras.size = size;
  std::vector<double> per_view;
  calibrate_pair(c, per_view);
  std::vector<double> sorted = per_view;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double limit = std::max(kRejectViewPx, 3 * sorted[sorted.size() / 2]);
  std::vector<std::size_t> keep;
  for (std::size_t v = 0; v < per_view.size(); ++v)
    if (per_view[v] <= limit) keep.push_back(v);
    else c.rejected_views.push_back({pair_of[v], per_view[v]});
  if (!c.rejected_views.empty() && keep.size() >= 3) {
    auto take = [&](auto& list) {
      std::remove_reference_t<decltype(list)> kept;
      for (std::size_t v : keep) kept.push_back(list[v]);
      list = std::move(kept);
    };
    take(object), take(left), take(right);
    calibrate_pair(c, per_view);
  } else if (keep.size() < 3) {
    c.rejected_views.clear();  // too few good views to choose among: all kept
  }
  c.pairs_used = int(object.size());
  cv::Mat k[2] = {cv::Mat(c.cameras.camera_matrix[0]), cv::Mat(c.cameras.camera_matrix[1])};
  const cv::Mat d[2] = {c.cameras.distortion[0], c.cameras.distortion[1]};
  const cv::Mat r(c.cameras.rotation), t(c.cameras.translation);
  cv::Mat r1, r2, p1, p2, q;
  cv::stereoRectify(k[0], d[0], k[1], d[1], size, r, t, r1, r2, p1, p2, q);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < left.size(); ++v) {
    std::vector<cv::Point2f> a, b;
    cv::undistortPoints(left[v], a, k[0], d[0], r1, p1);
    cv::undistortPoints(right[v], b, k[1], d[1], r2, p2);
    for (std::size_t i = 0; i < a.size(); ++i) sum += std::pow(double(a[i].y - b[i].y), 2), ++n;
  }
  c.rectified_row_rms = n ? std::sqrt(sum / double(n)) : 0.0;
  return c;
}

FramePair render_chessboard(const StereoCameras& cameras, const ChessboardSpec& board, const cv::Matx33d& rotation,
                            const glm::dvec3& origin) {
  FramePair out;
  const int cols = board.inner_corners.width + 1, rows = board.inner_corners.height + 1;
  auto world = [&](double u, double v) {
    const cv::Vec3d p = rotation * cv::Vec3d(u, v, 0.0);
    return glm::dvec3(origin.x + p[0], origin.y + p[1], origin.z + p[2]);
  };
  for (int which = 0; which < 2; ++which) {
    cv::Mat image(cameras.size, CV_8UC1, cv::Scalar(20));
    // The board with a margin of one square, light grey; then the dark squares.
    auto fill = [&](double u0, double v0, double u1, double v1, int grey) {
      std::vector<cv::Point> poly;
      const int steps = 8;  // edges as short segments, so distortion bends them as it does real edges
      auto add = [&](double u, double v) {
        const cv::Point2d p = cameras.project(which, world(u, v));
        poly.emplace_back(int(std::lround(p.x * 16)), int(std::lround(p.y * 16)));
      };
      for (int i = 0; i < steps; ++i) add(u0 + (u1 - u0) * i / steps, v0);
      for (int i = 0; i < steps; ++i) add(u1, v0 + (v1 - v0) * i / steps);
      for (int i = 0; i < steps; ++i) add(u1 - (u1 - u0) * i / steps, v1);
      for (int i = 0; i < steps; ++i) add(u0, v1 - (v1 - v0) * i / steps);
      cv::fillPoly(image, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(grey), cv::LINE_AA, 4);
    };
    const double s = board.square_mm;
    fill(-s, -s, (cols + 1) * s, (rows + 1) * s, 235);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        if ((r + c) % 2 == 0) fill(c * s, r * s, (c + 1) * s, (r + 1) * s, 25);
    (which == 0 ? out.left : out.right) = image;
  }
  return out;
}

std::vector<FramePair> chessboard_views(const StereoCameras& cameras, const ChessboardSpec& board, int count,
                                        double distance) {
  std::vector<FramePair> out;
  const double w = (board.inner_corners.width + 1) * board.square_mm, h = (board.inner_corners.height + 1) * board.square_mm;
  for (int i = 0; i < count; ++i) {
    // Tilted up to about 30 degrees about both in-plane axes, a little turned, at varied places.
    const double a = 0.5 * std::sin(1.7 * i + 0.3), b = 0.45 * std::cos(1.1 * i), c = 0.2 * std::sin(2.3 * i);
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(a, b, c), r);
    const cv::Vec3d centre = r * cv::Vec3d(w / 2, h / 2, 0);
    const glm::dvec3 at(-60 + 30 * std::sin(0.9 * i), 20 * std::cos(1.3 * i), distance + 80 * std::sin(0.7 * i));
    out.push_back(render_chessboard(cameras, board, r, at - glm::dvec3(centre[0], centre[1], centre[2])));
  }
  return out;
}

}  // namespace airclay
