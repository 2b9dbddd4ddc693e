// A ControlCommand onto the actuators (Virtual Model Control, docs/robot.md):
// the RCPs' linear motors, the palm's angular motor, and per joint its motor
// for friction, damping or direct position control.

#include <ode/ode.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/sim_world.h"

namespace tg {

namespace {

// Orientation error as a rotation vector (world): the rotation that takes
// `current` to `target`.
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& current, const Eigen::Quaterniond& target) {
  Eigen::Quaterniond delta = target * current.conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  const Eigen::AngleAxisd angle_axis(delta.normalized());
  return angle_axis.angle() * angle_axis.axis();
}

// Direct joint control: the joint's motor turns it toward `target` (held
// inside the limits) at joint_position_gain times the error, bounded by the
// URDF's <limit velocity>, with its <limit effort> as torque bound.
void drive_joint(const SimModel& model, int dof, double target) {
  const RobotJoint& joint = model.robot.dof_joint(dof);
  const double inside = std::clamp(target, joint.lower, joint.upper);
  const double speed = std::clamp(model.options.joint_position_gain * (inside - model.joint_angle(dof)),
                                  -joint.velocity, joint.velocity);
  dJointSetAMotorParam(model.joint_motors[dof], dParamVel, speed);
  dJointSetAMotorParam(model.joint_motors[dof], dParamFMax, joint.effort);
}

// Joint friction and damping everywhere. Damping goes into the
// zero-velocity motor's force bound (Coulomb + viscous, b |w|): implicit, so
// stable for any damping, where an explicit torque -b w on a light finger
// link is not.
void apply_joint_friction(const SimModel& model) {
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    const RobotJoint& joint = model.robot.dof_joint(dof);
    dJointSetAMotorParam(model.joint_motors[dof], dParamVel, 0.0);
    dJointSetAMotorParam(model.joint_motors[dof], dParamFMax,
                         joint.friction + joint.damping * std::abs(dJointGetHingeAngleRate(model.hinges[dof])));
  }
}

// Position control of the commanded fingers (replacing their friction);
// returns which fingertip RCPs they take from the velocity command.
std::array<bool, kRcpCount> apply_finger_targets(const SimModel& model, const ControlCommand& command) {
  std::array<bool, kRcpCount> direct{};
  for (int f = 0; f < kFingerCount; ++f) {
    const auto& targets = command.finger_joint_targets[f];
    if (!targets) continue;
    const Sensor finger = finger_sensor(f);
    const RobotFinger& joints = model.robot.finger(finger);
    TG_DEMAND(targets->size() == joints.dofs.size());
    direct[static_cast<int>(fingertip_rcp(finger))] = true;
    for (std::size_t k = 0; k < joints.dofs.size(); ++k) drive_joint(model, joints.dofs[k], (*targets)[k]);
  }
  return direct;
}

// The axes of an RCP's linear motor: the push axis first and two directions
// across it, or the world axes (whose dot products with a velocity are its
// components exactly, so that an RCP without a push axis is driven bit for
// bit as before the axes were set per command).
using MotorAxes = std::array<Eigen::Vector3d, 3>;
MotorAxes motor_axes(const std::optional<Eigen::Vector3d>& push_axis_W) {
  if (!push_axis_W) return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const Eigen::Vector3d u = push_axis_W->normalized();
  const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d a = u.cross(helper).normalized();
  return {u, a, u.cross(a)};
}

void apply_rcp_velocities(const SimModel& model, const ControlCommand& command,
                          const std::array<bool, kRcpCount>& direct) {
  for (int r = 0; r < kRcpCount; ++r) {
    const auto& velocity = command.rcp_velocity_W[r];
    dJointID motor = model.rcp_motors[r];
    if (!velocity || direct[r]) {
      dJointDisable(motor);
      continue;
    }
    // ODE's linear motor drives the body's centre of mass; the robot
    // description puts the centre of mass of each RCP's body at the RCP
    // (docs/robot.md), so the RCP moves at the command. (Feeding the motor
    // v - w x r for an offset RCP makes a positive feedback through w that
    // spins the light fingers.)
    const Eigen::Vector3d& v_com = *velocity;
    dJointEnable(motor);
    const double force = command.rcp_max_force[r].value_or(default_rcp_max_force(model.options, static_cast<Rcp>(r)));
    TG_DEMAND(force > 0.0);
    const MotorAxes axes = motor_axes(command.rcp_push_axis_W[r]);
    const double cross_force = command.rcp_push_axis_W[r] ? command.rcp_cross_max_force[r].value_or(force) : force;
    TG_DEMAND(cross_force > 0.0);
    const std::array<double, 3> bound = {force, cross_force, cross_force};
    static constexpr std::array<int, 3> kFMax = {dParamFMax, dParamFMax2, dParamFMax3};
    static constexpr std::array<int, 3> kVel = {dParamVel, dParamVel2, dParamVel3};
    for (int k = 0; k < 3; ++k) {
      dJointSetLMotorAxis(motor, k, 0, axes[k].x(), axes[k].y(), axes[k].z());
      dJointSetLMotorParam(motor, kFMax[k], bound[k]);
      dJointSetLMotorParam(motor, kVel[k], v_com.dot(axes[k]));
    }
  }
}

// The palm's angular motor: the commanded angular velocity, or the one that
// turns the TCP frame toward the commanded orientation; off otherwise.
void apply_palm_rotation(const SimModel& model, const ControlCommand& command) {
  std::optional<Eigen::Vector3d> omega_W = command.palm_angular_velocity_W;
  if (command.palm_orientation_W) {
    const Eigen::Quaterniond current(model.link_pose(model.robot.tcp_link()).linear());
    Eigen::Vector3d omega =
        model.options.palm_orientation_gain * rotation_error(current, command.palm_orientation_W->normalized());
    const double max_speed = model.options.max_palm_angular_speed;
    if (omega.norm() > max_speed) omega *= max_speed / omega.norm();
    omega_W = omega;
  }
  if (omega_W) {
    dJointEnable(model.palm_motor);
    dJointSetAMotorParam(model.palm_motor, dParamVel, omega_W->x());
    dJointSetAMotorParam(model.palm_motor, dParamVel2, omega_W->y());
    dJointSetAMotorParam(model.palm_motor, dParamVel3, omega_W->z());
  } else {
    dJointDisable(model.palm_motor);
  }
}

}  // namespace

void apply_command(const SimModel& model, const ControlCommand& command) {
  TG_DEMAND(!(command.palm_orientation_W && command.palm_angular_velocity_W));
  if (command.joint_targets) {
    // Controller-free motion: joint motors only.
    TG_DEMAND(command.joint_targets->size() == model.robot.dof_count());
    for (dJointID motor : model.rcp_motors) dJointDisable(motor);
    dJointDisable(model.palm_motor);
    for (int dof = 0; dof < model.robot.dof_count(); ++dof) drive_joint(model, dof, (*command.joint_targets)[dof]);
    return;
  }
  apply_joint_friction(model);
  const std::array<bool, kRcpCount> direct = apply_finger_targets(model, command);
  apply_rcp_velocities(model, command, direct);
  apply_palm_rotation(model, command);
}

}  // namespace tg
