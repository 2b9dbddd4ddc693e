#pragma once
// The orientation of the touched part of a sensor: the outward normal of the
// sensor's collision shape (capsule, sphere or box of the `<sensor>_sensor`
// element) at the point nearest to the contact location. For a flat pad
// sensor, as in the paper, this is the pad normal; the simulated fingertip
// sensors cover the whole rounded distal phalanx, which touches the object
// with its sides as often as with its pad, so the pad normal of the hand
// profile is off by tens of degrees there, while the touched part's normal
// is not. It needs only the contact location and the sensor's own geometry
// (what a tactile array knows of itself), never the object.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/cloud.h"
#include "robot/robot_model.h"

namespace tg {

// Outward unit normal of `sensor`'s shape at the point nearest to p_W, with
// the links at X_WL (RobotModel::links() order); nullopt when the sensor's
// link has no sensor shape or p_W lies on its axis (no direction).
std::optional<Eigen::Vector3d> sensor_surface_normal(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL,
                                                     Sensor sensor, const Eigen::Vector3d& p_W);

}  // namespace tg
