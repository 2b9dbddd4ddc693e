#pragma once
// Principal component analysis of point sets and least-squares plane fits:
// the cloud's first principal component (Sec. IV-B.3) and the plane of a
// face (Sec. IV-B.1).

#include <Eigen/Core>
#include <vector>

namespace tg {

// Centroid and principal axes of a point set.
//   centroid     mean of the points
//   axes         columns are unit principal directions, by decreasing variance
//   variances    eigenvalues of the covariance (m^2), decreasing
// Each axis is given a deterministic sign: its largest-magnitude component
// (the first of equals) is positive. An empty set gives zeros and identity axes.
struct PrincipalAxes {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();

  Eigen::Vector3d first() const { return axes.col(0); }
  Eigen::Vector3d smallest() const { return axes.col(2); }
};

PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points);
// Of points[indices[0]], points[indices[1]], ...
PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices);

// Least-squares plane through a point subset: the plane through the
// centroid whose normal is the direction of least variance.
//   normal        unit; oriented so that it agrees (positive dot product)
//                 with `reference` when that is not zero
//   rms_residual  root mean square distance of the points to the plane (m)
//   degenerate    true when the points are (nearly) collinear: the second
//                 variance is below `line_tolerance`^2, so no plane is
//                 determined by the positions alone
struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double rms_residual = 0.0;
  bool degenerate = true;
};

PlaneFit fit_plane(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                   const Eigen::Vector3d& reference, double line_tolerance);

}  // namespace tg
