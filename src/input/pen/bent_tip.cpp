#include "input/pen/bent_tip.hpp"

#include <Eigen/Dense>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace airclay {

glm::dvec3 BentTip::apply(const glm::dvec3& tip, const glm::dquat& body_to_world, const glm::dmat3& world_to_camera) const {
  const glm::dvec3 body(offset_mm * std::cos(angle), offset_mm * std::sin(angle), 0.0);
  return tip + world_to_camera * (body_to_world * body);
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

}  // namespace airclay
