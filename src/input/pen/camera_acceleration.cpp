#include "input/pen/camera_acceleration.hpp"

#include <Eigen/Dense>

namespace airclay {

void CameraAcceleration::add(double t, const glm::dvec3& tip) {
  if (!tips_.empty() && t <= tips_.back().first) tips_.clear();
  tips_.emplace_back(t, tip);
  while (tips_.front().first < t - window_seconds) tips_.pop_front();
  fit();
}

void CameraAcceleration::fit() {
  fitted_ = false;
  if (tips_.size() < std::max<std::size_t>(min_frames, 5)) return;  // a cubic needs more than its 4 unknowns
  t0_ = tips_.front().first, span_ = tips_.back().first - t0_;
  if (span_ < 0.5 * window_seconds) return;
  // p(s) = c0 + c1 s + c2 s^2 + c3 s^3 with s = (time - t0) / span (well conditioned over [0, 1]).
  const Eigen::Index n = Eigen::Index(tips_.size());
  Eigen::MatrixX4d basis(n, 4);
  Eigen::MatrixX3d tips(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& [time, tip] = tips_[std::size_t(i)];
    const double s = (time - t0_) / span_;
    basis.row(i) << 1.0, s, s * s, s * s * s;
    tips.row(i) << tip.x, tip.y, tip.z;
  }
  const Eigen::Matrix<double, 4, 3> c = basis.colPivHouseholderQr().solve(tips);
  for (int k = 0; k < 3; ++k) c2_[k] = c(2, k), c3_[k] = c(3, k);
  fitted_ = true;
}

std::optional<glm::dvec3> CameraAcceleration::at(double t) const {
  if (!fitted_ || t - tips_.back().first > max_age || t < t0_) return std::nullopt;
  // p''(s) / span^2 = (2 c2 + 6 c3 s) / span^2.
  return (2.0 * c2_ + 6.0 * ((t - t0_) / span_) * c3_) / (span_ * span_);
}

}  // namespace airclay
