#include "input/pen/camera_acceleration.hpp"

#include <Eigen/Dense>

namespace airclay {

void CameraAcceleration::add(double t, const glm::dvec3& tip) {
  if (!tips_.empty() && t <= tips_.back().first) tips_.clear();
  tips_.emplace_back(t, tip);
  while (tips_.front().first < t - window_seconds) tips_.pop_front();
}

std::optional<glm::dvec3> CameraAcceleration::at(double t) const {
  if (tips_.size() < std::max<std::size_t>(min_frames, 5) || t - tips_.back().first > max_age) return std::nullopt;
  const double t0 = tips_.front().first, span = tips_.back().first - t0;
  if (span < 0.5 * window_seconds || t < t0) return std::nullopt;
  // p(s) = c0 + c1 s + c2 s^2 + c3 s^3 with s = (time - t0) / span (well conditioned over [0, 1]);
  // the acceleration is p''(s) / span^2 = (2 c2 + 6 c3 s) / span^2.
  const Eigen::Index n = Eigen::Index(tips_.size());
  Eigen::MatrixX4d basis(n, 4);
  Eigen::MatrixX3d tips(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& [time, tip] = tips_[std::size_t(i)];
    const double s = (time - t0) / span;
    basis.row(i) << 1.0, s, s * s, s * s * s;
    tips.row(i) << tip.x, tip.y, tip.z;
  }
  const Eigen::Matrix<double, 4, 3> c = basis.colPivHouseholderQr().solve(tips);
  const Eigen::RowVector3d a = (2.0 * c.row(2) + 6.0 * ((t - t0) / span) * c.row(3)) / (span * span);
  return glm::dvec3(a(0), a(1), a(2));
}

}  // namespace airclay
