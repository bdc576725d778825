// The rotation nearest to a 3x3 matrix (its polar part, a proper rotation): what a one-ring's edge
// covariance fits, for the detail-preserving deformation and the ARAP measure alike.
#pragma once

#include <Eigen/Dense>

namespace airclay {

inline Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  if (Eigen::Matrix3d(u * v.transpose()).determinant() < 0) u.col(2) *= -1;
  return u * v.transpose();
}

}  // namespace airclay
