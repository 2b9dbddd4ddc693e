#include "explore/sensor_normal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tg {

std::optional<Eigen::Vector3d> sensor_surface_normal(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL,
                                                     Sensor sensor, const Eigen::Vector3d& p_W) {
  const RobotSensor& area = robot.sensor(sensor);
  if (area.link < 0 || static_cast<std::size_t>(area.link) >= X_WL.size()) return std::nullopt;
  for (const RobotShape& shape : robot.links()[static_cast<std::size_t>(area.link)].shapes) {
    if (!shape.sensor || *shape.sensor != sensor) continue;
    const Eigen::Isometry3d X_WS = X_WL[static_cast<std::size_t>(area.link)] * shape.X_LS;
    const Eigen::Vector3d p_S = X_WS.inverse() * p_W;
    Eigen::Vector3d n_S = Eigen::Vector3d::Zero();
    switch (shape.kind) {
      case RobotShape::Kind::capsule: {
        // Nearest point of the axis segment (shape z, caps excluded).
        const double half = std::max(0.0, 0.5 * shape.length - shape.radius);
        n_S = p_S - Eigen::Vector3d(0.0, 0.0, std::clamp(p_S.z(), -half, half));
        break;
      }
      case RobotShape::Kind::sphere:
        n_S = p_S;
        break;
      case RobotShape::Kind::box: {
        // The face whose plane the point is nearest to (or beyond the most).
        const Eigen::Vector3d half = 0.5 * shape.box_size;
        int axis = 0;
        double best = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
          const double outside = std::abs(p_S[k]) - half[k];
          if (outside > best) {
            best = outside;
            axis = k;
          }
        }
        n_S[axis] = p_S[axis] >= 0.0 ? 1.0 : -1.0;
        break;
      }
    }
    if (n_S.norm() < 1e-9) return std::nullopt;
    return Eigen::Vector3d(X_WS.linear() * n_S.normalized());
  }
  return std::nullopt;
}

}  // namespace tg
