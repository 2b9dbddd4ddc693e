#pragma once
// What the simulation reports of a touch (sim/simulation.h): the tactile
// reading a controller may use, and the physics' own contact, ground truth
// for evaluation only.

#include <Eigen/Core>
#include <optional>

#include "core/cloud.h"

namespace tg {

// A sensed contact (what the tactile sensor reports).
struct TactileContact {
  Sensor sensor;
  // Contact position, world (m): the sensor model's reading, a point of the
  // sensor's surface (ideal sensing: of the object's).
  Eigen::Vector3d p_W;
  // The sensor's outward pad normal at that moment (world, unit). It points
  // out of the pad, i.e. into the object: the object's outward surface
  // normal estimate is -pad_normal_W.
  Eigen::Vector3d pad_normal_W;
  long physics_step = 0;            // index of the physics step (since the start) that produced it
  // Outward normal of the sensor's shape at the reported point (the taxel's
  // normal, with the model's orientation noise), world, unit; it points into
  // the object like pad_normal_W.
  Eigen::Vector3d surface_normal_W = Eigen::Vector3d::UnitZ();
};

// Any contact between a robot link and the object during the last control step
// (sensed or not), e.g. to detect a collision of the arm on approach. Ground
// truth of the physics, for evaluation and debugging only: no controller
// decision may use it (what the robot feels is Simulation::contacts()).
struct RobotObjectContact {
  int link = -1;                    // RobotModel link index
  std::optional<Sensor> sensor;     // set when the geometry was a sensor
  Eigen::Vector3d p_W;              // ODE's contact point (inside the overlap, not moved onto either surface)
  long physics_step = 0;
  // Force the link exerted on the object through this contact in that
  // physics step (world, N): what a force sensor in the link would feel,
  // reversed. Not part of the tactile reading (the paper's sensors report
  // no force); for judging and debugging grasps.
  Eigen::Vector3d force_on_object_W = Eigen::Vector3d::Zero();
};

}  // namespace tg
