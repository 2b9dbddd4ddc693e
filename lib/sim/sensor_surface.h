#pragma once
// Where a tactile sensor is pressed, from its own geometry alone (what a
// tactile array knows of itself, never the object): the point of the sensor's
// collision shape (capsule, sphere or box of the `<sensor>_sensor` element)
// nearest to a point, and the shape's outward normal there, optionally at the
// centre of its taxel. Used by the simulation's tactile sensor model
// (docs/robot.md, "Tactile sensing") and by explore/sensor_normal.h.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "robot/robot_model.h"

namespace tg {

// A point of a sensor's surface and the surface's outward normal there (world).
struct SensorSurfacePoint {
  Eigen::Vector3d p_W;
  Eigen::Vector3d normal_W;
};

// The point of `shape` (posed at X_WS) nearest to p_W and its outward unit
// normal; nullopt when p_W lies on a capsule's axis or a sphere's centre (no
// direction). With taxel_pitch > 0 the point is the centre of its taxel: a
// capsule (or sphere, a capsule of no length) is unrolled into the arc length
// s along a meridian (the axis, then over the caps) and the azimuth, both cut
// into cells of the pitch (the azimuth into round(2 pi r / pitch) equal
// sectors); a box's face into a square grid of the pitch about its centre.
std::optional<SensorSurfacePoint> sensor_surface_point(const RobotShape& shape, const Eigen::Isometry3d& X_WS,
                                                       const Eigen::Vector3d& p_W, double taxel_pitch = 0.0);

}  // namespace tg
