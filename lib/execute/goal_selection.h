#pragma once
// Choosing the TCP goal of an attempt before anything is simulated (internal
// to lib/execute): the goal variants of an affordance (which face gets the
// thumb, which hand direction lies on the grasp, rolls about the palm
// normal), and for each in turn IK at the goal, the approach plan against
// the contact cloud and IK along the path, until one is ready.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/cloud.h"
#include "execute/execution_result.h"
#include "grasp/grasp.h"
#include "robot/robot_model.h"

namespace tg {

struct ExecutionOptions;

// One goal of an affordance: which face gets the thumb, and which hand
// direction is turned onto the grasp's thumb-to-fingers line.
struct GoalVariant {
  bool thumb_swapped = false;
  bool pinch_turned = false;
  Eigen::Vector3d offset_H = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_H = Eigen::Vector3d::UnitX();
  double roll = 0.0;  // rad, direction_H turned by this about the palm normal
};

// The goal variants of `grasp`, in the order tried, and the closure at
// which the hand's pinch was taken (0 without align_pinch).
struct GoalVariants {
  std::vector<GoalVariant> variants;
  double pinch_closure = 0.0;
};
GoalVariants goal_variants(const RobotModel& robot, const Eigen::VectorXd& q0, const Grasp& grasp,
                           const ExecutionOptions& options);

// Tries the goal variants of `grasp` (its thumb-swapped twin `swapped` for
// the swapped ones) until one is ready to simulate, with the arm at base
// pose X_WB and joints q0. Fills `attempt` with that variant's goal, plan
// and reachability, or, when none is ready, with the one that got furthest
// (IK < planning < path IK, then the smallest IK position error) and its
// reason, which the robot knows before it moves (both verdicts); with every
// variant tried and the summed IK and planning times. True when ready.
bool choose_goal(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                 const OrientedCloud& cloud, const Grasp& grasp, const Grasp& swapped,
                 const ExecutionOptions& options, Attempt& attempt);

}  // namespace tg
