#include "input/pen/pen_setup.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <functional>

namespace airclay {
namespace {

// The series' frames the cameras saw, once the orientation filter runs, with its orientation and the
// still decision there: the same fusion as the pen's samples (replay), so a setup recording is read
// as tracking reads it (a slow stroke is not "still" because the sensor unit alone feels none). The
// orientation is the sensor unit's alone: the fused one is corrected by the cameras' axis through the
// alignment in use, and an alignment fitted to it would find that alignment again.
// The straight tip (series.seen) is what the calibrations fit; the bent tip is what they find.
void walk(const CameraSeries& series, const StillOptions& still_options,
          const std::function<void(std::size_t, const glm::dquat&, bool)>& each) {
  TrackOptions options;
  options.still = still_options;
  const std::vector<PenSample> samples = replay(series, options);
  for (std::size_t i = 0; i < series.t.size(); ++i)
    if (series.seen[i] && samples[i].sensor_orientation) each(i, *samples[i].sensor_orientation, samples[i].still);
}

}  // namespace

std::vector<AxisPair> still_axis_pairs(const CameraSeries& series, const StillOptions& still) {
  std::vector<AxisPair> out;
  walk(series, still, [&](std::size_t i, const glm::dquat& orientation, bool is_still) {
    if (is_still) out.push_back({glm::normalize(series.seen[i]->axis), glm::normalize(orientation * glm::dvec3(0, 0, 1))});
  });
  return out;
}

std::optional<CameraAlignment> align_cameras_to_world(const std::vector<AxisPair>& pairs) {
  if (pairs.size() < 3) return std::nullopt;
  double spread = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    for (std::size_t j = i + 1; j < pairs.size(); ++j)
      spread = std::max(spread, std::acos(std::clamp(glm::dot(pairs[i].camera, pairs[j].camera), -1.0, 1.0)));
  if (spread < glm::radians(10.0)) return std::nullopt;
  // Kabsch: H = sum w c^T = U S V^T, R = V diag(1, 1, det(V U^T)) U^T minimises sum |c - R w|^2.
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (const AxisPair& p : pairs)
    h += Eigen::Vector3d(p.world.x, p.world.y, p.world.z) * Eigen::Vector3d(p.camera.x, p.camera.y, p.camera.z).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  CameraAlignment a;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) a.world_to_camera[col][row] = r(row, col);  // glm: column-major
  double sum = 0;
  for (const AxisPair& p : pairs)
    sum += std::pow(std::acos(std::clamp(glm::dot(glm::normalize(a.world_to_camera * p.world), p.camera), -1.0, 1.0)), 2);
  a.rms_degrees = glm::degrees(std::sqrt(sum / double(pairs.size())));
  a.spread_degrees = glm::degrees(spread);
  a.pairs = pairs.size();
  return a;
}

std::vector<PivotSample> pivot_samples(const CameraSeries& series) {
  std::vector<PivotSample> out;
  walk(series, {}, [&](std::size_t i, const glm::dquat& orientation, bool) { out.push_back({series.seen[i]->tip, orientation}); });
  return out;
}

}  // namespace airclay
