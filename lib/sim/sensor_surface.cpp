#include "sim/sensor_surface.h"

#include <algorithm>
#include <cmath>

namespace tg {

std::optional<SensorSurfacePoint> sensor_surface_point(const RobotShape& shape, const Eigen::Isometry3d& X_WS,
                                                       const Eigen::Vector3d& p_W, double taxel_pitch) {
  const Eigen::Vector3d p_S = X_WS.inverse() * p_W;
  Eigen::Vector3d point_S = p_S;
  Eigen::Vector3d normal_S = Eigen::Vector3d::Zero();
  if (shape.kind == RobotShape::Kind::box) {
    const Eigen::Vector3d half = 0.5 * shape.box_size;
    // The face whose plane the point is nearest to (or beyond the most).
    int axis = 0;
    for (int k = 1; k < 3; ++k) {
      if (std::abs(p_S[k]) - half[k] > std::abs(p_S[axis]) - half[axis]) axis = k;
    }
    const double side = p_S[axis] >= 0.0 ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) {
      double c = std::clamp(p_S[k], -half[k], half[k]);
      if (taxel_pitch > 0.0) c = std::clamp(taxel_pitch * std::round(c / taxel_pitch), -half[k], half[k]);
      point_S[k] = c;
    }
    point_S[axis] = side * half[axis];
    normal_S[axis] = side;
    return SensorSurfacePoint{X_WS * point_S, X_WS.linear() * normal_S};
  }
  // Capsule (shape z, caps excluded from the axis segment) or sphere.
  const double radius = shape.radius;
  const double half = shape.kind == RobotShape::Kind::capsule ? std::max(0.0, 0.5 * shape.length - radius) : 0.0;
  double axis_z = std::clamp(p_S.z(), -half, half);
  Eigen::Vector3d d = p_S - Eigen::Vector3d(0.0, 0.0, axis_z);
  if (d.norm() < 1e-9) return std::nullopt;
  d.normalize();
  if (taxel_pitch > 0.0) {
    const double side = d.z() >= 0.0 ? 1.0 : -1.0;
    const double s_arc = axis_z + side * radius * std::atan2(std::abs(d.z()), std::hypot(d.x(), d.y()));
    const double s_max = half + radius * 0.5 * M_PI;
    const double s_q = std::clamp(taxel_pitch * std::round(s_arc / taxel_pitch), -s_max, s_max);
    const double sector = 2.0 * M_PI / std::max(1.0, std::round(2.0 * M_PI * radius / taxel_pitch));
    const double theta = sector * std::round(std::atan2(d.y(), d.x()) / sector);
    double latitude = 0.0;
    if (std::abs(s_q) <= half) {
      axis_z = s_q;
    } else {
      const double s_side = s_q > 0.0 ? 1.0 : -1.0;
      axis_z = s_side * half;
      latitude = s_side * (std::abs(s_q) - half) / radius;
    }
    d = Eigen::Vector3d(std::cos(latitude) * std::cos(theta), std::cos(latitude) * std::sin(theta), std::sin(latitude));
  }
  point_S = Eigen::Vector3d(0.0, 0.0, axis_z) + radius * d;
  normal_S = d;
  return SensorSurfacePoint{X_WS * point_S, X_WS.linear() * normal_S};
}

}  // namespace tg
