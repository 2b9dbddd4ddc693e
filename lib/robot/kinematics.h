#pragma once
// Forward kinematics and a numerical inverse kinematics of the TCP, for
// reachability checks and for setting up configurations. The controller
// itself needs no IK (Virtual Model Control, Sec. III): the simulation finds
// the joint angles through the constrained rigid-body solve.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace tg {

// Pose of the robot's root link in the world: the scene's base position and
// yaw (a rotation about world Z).
Eigen::Isometry3d base_pose(const Eigen::Vector3d& base_position, double base_yaw);

// World pose of every link (index as RobotModel::links()) for joint vector q.
//   X_WB  pose of the root link in the world
//   q     dof_count() joint angles (rad)
std::vector<Eigen::Isometry3d> link_poses(const RobotModel& robot, const Eigen::Isometry3d& X_WB,
                                          const Eigen::VectorXd& q);

// World position of a control point; world pad centre and outward normal of a sensor.
Eigen::Vector3d rcp_position(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Rcp rcp);
Eigen::Vector3d sensor_center(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Sensor sensor);
Eigen::Vector3d sensor_normal(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Sensor sensor);
// World pose of the TCP frame.
Eigen::Isometry3d tcp_pose(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL);

// What the IK must reach: a TCP position and, optionally, the outward palm
// normal (the grasp's approach, Sec. IV-B.3) and the finger direction (TCP
// frame x axis, which fixes the rotation about the palm normal).
struct TcpTarget {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> palm_normal_W;     // unit
  std::optional<Eigen::Vector3d> finger_direction_W;  // unit; only used with palm_normal_W
};

struct IkOptions {
  double position_tolerance = 0.002;   // m: reached when the TCP is this close
  double angle_tolerance = 0.05;       // rad: and the directions this close
  int max_iterations = 200;            // damped least-squares iterations per start
  int restarts = 12;                   // extra starts from seeded random arm configurations
  double damping = 0.05;               // Levenberg-Marquardt damping (m)
  double orientation_weight = 0.1;     // m per rad: weighs direction errors against position errors
  std::uint64_t seed = 1;              // for the restarts
  // rad: solve inside the limits narrowed by this on both sides (a joint
  // the arm's controller drives onto its limit stalls it, docs/execution.md §25)
  double limit_margin = 0.0;
  void check() const;
};

class OptionList;
// The one declaration of the options above (kinematics.cpp).
void declare_options(OptionList& list, IkOptions& options);

// InputError (from `source`) when narrowing the arm joints' limits by
// `margin` on both sides closes one's range.
void check_limit_margin(const RobotModel& robot, double margin, const std::string& source);

struct IkResult {
  bool reached = false;
  Eigen::VectorXd q;                   // best configuration found (arm DoFs solved, finger DoFs kept)
  double position_error = 0.0;         // m
  double angle_error = 0.0;            // rad, the larger of the two direction errors
  int iterations = 0;                  // over all starts
};

// Solves for the arm DoFs only (fingers stay as in q_start), inside the joint
// limits (less limit_margin), from q_start first and then from seeded random
// starts.
IkResult solve_tcp_ik(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const TcpTarget& target,
                      const Eigen::VectorXd& q_start, const IkOptions& options = {});

}  // namespace tg
