#pragma once
// What a controller (exploration, grasp execution) asks of the simulation in
// one control step (sim/simulation.h, Simulation::step_control).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "robot/robot_model.h"

namespace tg {

// What the controller asks for during one control step. Every part is
// optional; an absent part applies no virtual actuator.
struct ControlCommand {
  // Desired linear velocity (world, m/s) of each RCP (index with tg::Rcp).
  std::array<std::optional<Eigen::Vector3d>, kRcpCount> rcp_velocity_W;
  // Force bound (N) of an RCP's virtual actuator for this command; unset:
  // SimulationOptions::fingertip_max_force / tcp_max_force.
  std::array<std::optional<double>, kRcpCount> rcp_max_force;
  // Unit direction (world) of an RCP's push: with it, the actuator's force
  // bound rcp_max_force acts along this direction only, and across it the
  // actuator follows the command's cross components with the bound
  // rcp_cross_max_force (unset: rcp_max_force). Unset: the bound acts on
  // each world axis alone, so a blocked RCP pushes up to sqrt(3) times the
  // bound, along the diagonal of the axes its command has a share in.
  std::array<std::optional<Eigen::Vector3d>, kRcpCount> rcp_push_axis_W;
  std::array<std::optional<double>, kRcpCount> rcp_cross_max_force;
  // Palm (TCP frame) orientation target, or a desired angular velocity (world,
  // rad/s); not both.
  std::optional<Eigen::Quaterniond> palm_orientation_W;
  std::optional<Eigen::Vector3d> palm_angular_velocity_W;
  // Direct joint control of a finger (index f: the finger finger_sensor(f)):
  // target angles in the order of the profile's finger joints. Overrides that
  // finger's RCP velocity. Use finger_targets() for open/closed.
  std::array<std::optional<std::vector<double>>, kFingerCount> finger_joint_targets;
  // Controller-free motion: every DoF driven to these angles by joint motors
  // (e.g. the initial configuration for a large reconfiguration); when set,
  // all other parts of the command are ignored.
  std::optional<Eigen::VectorXd> joint_targets;
};

// Target angles for a finger at `closure` between open (0) and closed (1).
std::vector<double> finger_targets(const RobotModel& robot, Sensor finger, double closure);

}  // namespace tg
