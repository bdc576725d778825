#include "input/pen/bent_tip.hpp"

#include <Eigen/Dense>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace airclay {

glm::dvec3 BentTip::in_body() const { return {offset_mm * std::cos(angle), offset_mm * std::sin(angle), 0.0}; }

glm::dvec3 BentTip::apply(const glm::dvec3& tip, const glm::dquat& body_to_world, const glm::dmat3& world_to_camera) const {
  return tip + world_to_camera * (body_to_world * in_body());
}

std::optional<BentTipCalibration> calibrate_bent_tip(const std::vector<PivotSample>& samples,
                                                     const glm::dmat3& world_to_camera) {
  if (samples.size() < 4) return std::nullopt;
  // Unknowns (pivot x, y, z, a, b): for each sample, pivot - a e1_i - b e2_i = tip_i, where e1, e2 are
  // the body's x and y axes in the cameras' frame.
  const Eigen::Index n = Eigen::Index(samples.size());
  Eigen::MatrixXd a(3 * n, 5);
  Eigen::VectorXd rhs(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PivotSample& s = samples[std::size_t(i)];
    const glm::dvec3 e1 = world_to_camera * (s.body_to_world * glm::dvec3(1, 0, 0));
    const glm::dvec3 e2 = world_to_camera * (s.body_to_world * glm::dvec3(0, 1, 0));
    for (int k = 0; k < 3; ++k) {
      a.row(3 * i + k) << (k == 0), (k == 1), (k == 2), -e1[k], -e2[k];
      rhs[3 * i + k] = s.tip[k];
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  if (sv[sv.size() - 1] < 1e-3 * sv[0]) return std::nullopt;  // the pen was not turned enough
  const Eigen::VectorXd x = svd.solve(rhs);
  BentTipCalibration c;
  c.pivot = glm::dvec3(x[0], x[1], x[2]);
  c.tip.offset_mm = std::hypot(x[3], x[4]);
  c.tip.angle = std::atan2(x[4], x[3]);
  c.rms_residual = std::sqrt((a * x - rhs).squaredNorm() / double(n));
  return c;
}

std::optional<LineCalibration> calibrate_bent_tip_along_line(const std::vector<PivotSample>& samples,
                                                             const glm::dmat3& world_to_camera, double offset_mm) {
  if (samples.size() < 10) return std::nullopt;
  // The line: the straight tips' principal direction (the bent tip's path, shifted), in the world.
  const glm::dmat3 camera_to_world = glm::transpose(world_to_camera);
  glm::dvec3 mean(0.0);
  for (const PivotSample& s : samples) mean += camera_to_world * s.tip;
  mean /= double(samples.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const PivotSample& s : samples) {
    const glm::dvec3 d = camera_to_world * s.tip - mean;
    const Eigen::Vector3d v(d.x, d.y, d.z);
    scatter += v * v.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d principal = eigen.eigenvectors().col(2);
  glm::dvec3 along(principal.x(), principal.y(), principal.z());
  const glm::dvec3 went = camera_to_world * (samples.back().tip - samples.front().tip);
  if (glm::dot(along, went) < 0) along = -along;
  LineCalibration c;
  c.line_mm = glm::dot(along, went);
  if (c.line_mm < 30) return std::nullopt;
  c.tilt_degrees = glm::degrees(std::asin(std::clamp(along.z, -1.0, 1.0)));
  const glm::dvec3 level = glm::normalize(glm::dvec3(along.x, along.y, 0.0));  // the thesis: a horizontal line
  // Its direction in the body frame at each frame, across the pen: a circular mean of the angles.
  double sx = 0, sy = 0;
  std::size_t used = 0;
  for (const PivotSample& s : samples) {
    const glm::dvec3 body = glm::inverse(s.body_to_world) * level;
    const double across = std::hypot(body.x, body.y);
    if (across < 0.3) continue;  // the pen lies almost along the line here
    sx += body.x / across, sy += body.y / across, ++used;
  }
  if (used < 10) return std::nullopt;
  const double r = std::hypot(sx, sy) / double(used);
  c.tip = {offset_mm, std::atan2(sy, sx)};
  c.spread_degrees = glm::degrees(std::sqrt(std::max(0.0, -2.0 * std::log(std::max(r, 1e-12)))));
  return c;
}

}  // namespace airclay
