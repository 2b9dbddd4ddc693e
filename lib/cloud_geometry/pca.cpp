#include "cloud_geometry/pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace tg {
namespace {

// Covariance accumulated around a first estimate of the centroid, so that
// clouds far from the origin keep their precision.
template <typename PointAt>
PrincipalAxes axes_of(std::size_t count, const PointAt& point_at) {
  PrincipalAxes result;
  if (count == 0) return result;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) sum += point_at(i);
  result.centroid = sum / static_cast<double>(count);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d d = point_at(i) - result.centroid;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(count);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts eigenvalues increasingly; we want them decreasing.
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d axis = solver.eigenvectors().col(2 - k);
    int largest = 0;
    for (int c = 1; c < 3; ++c) {
      if (std::abs(axis[c]) > std::abs(axis[largest]) + 1e-12) largest = c;
    }
    if (axis[largest] < 0.0) axis = -axis;
    result.axes.col(k) = axis;
    result.variances[k] = std::max(0.0, solver.eigenvalues()[2 - k]);
  }
  return result;
}

}  // namespace

PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points) {
  return axes_of(points.size(), [&](std::size_t i) -> const Eigen::Vector3d& { return points[i]; });
}

PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices) {
  return axes_of(indices.size(),
                 [&](std::size_t i) -> const Eigen::Vector3d& { return points[static_cast<std::size_t>(indices[i])]; });
}

PlaneFit fit_plane(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                   const Eigen::Vector3d& reference, double line_tolerance) {
  const PrincipalAxes axes = principal_axes(points, indices);
  PlaneFit fit;
  fit.centroid = axes.centroid;
  fit.normal = axes.smallest();
  if (reference.squaredNorm() > 0.0 && fit.normal.dot(reference) < 0.0) fit.normal = -fit.normal;
  fit.rms_residual = std::sqrt(axes.variances[2]);
  fit.degenerate = indices.size() < 3 || axes.variances[1] < line_tolerance * line_tolerance;
  return fit;
}

}  // namespace tg
