#include "explore/sensor_normal.h"

#include "sim/sensor_surface.h"

namespace tg {

std::optional<Eigen::Vector3d> sensor_surface_normal(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL,
                                                     Sensor sensor, const Eigen::Vector3d& p_W) {
  const RobotSensor& area = robot.sensor(sensor);
  if (area.link < 0 || static_cast<std::size_t>(area.link) >= X_WL.size()) return std::nullopt;
  for (const RobotShape& shape : robot.links()[static_cast<std::size_t>(area.link)].shapes) {
    if (!shape.sensor || *shape.sensor != sensor) continue;
    const std::optional<SensorSurfacePoint> touched =
        sensor_surface_point(shape, X_WL[static_cast<std::size_t>(area.link)] * shape.X_LS, p_W);
    if (!touched) return std::nullopt;
    return touched->normal_W;
  }
  return std::nullopt;
}

}  // namespace tg
