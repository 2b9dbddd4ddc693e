// The hold part of grasp execution in isolation: the hand is put (IK +
// Simulation::set_configuration, no planning, no approach) at the TCP goal of
// the box's best affordance, the used fingers close and squeeze as
// execute-grasp's `close` phase does (joint closing until the sensor touches,
// then the RCP actuators along the pinch axis), the fixture is released, and
// the object's motion in the first control steps is measured. A grasp that is to lift the box must
// keep it: it neither drops nor turns in the hand right after the release.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "robot/kinematics.h"
#include "sampled_case.h"
#include "sim/simulation.h"

namespace tg {
namespace {

struct ScriptedPinch : SampledCase {
  Grasp grasp;
  Eigen::Isometry3d X_WH_goal = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_goal;
  std::vector<Sensor> used;

  // The box's cloud and affordances as grasp_execution_test's BoxCase has them.
  ScriptedPinch() : SampledCase("box", 1500, 17) {
    const auto best = std::find_if(grasps.affordances.begin(), grasps.affordances.end(),
                                   [](const Affordance& a) { return a.grasp.has_value(); });
    if (best == grasps.affordances.end()) return;
    grasp = *best->grasp;
    const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
    // execute-grasp's goal (align_pinch): the hand's pinch where it spans the grasp's width.
    const HandPinch hand = hand_pinch(robot, q0, closure_for_width(robot, q0, grasp_width(grasp)));
    X_WH_goal = grasp_tcp_pose(grasp, robot.palm_normal_in_tcp(), hand.offset_H, hand.direction_H);
    // execute-grasp's grasp_depth and palm_shift (defaults) after the approach.
    const ExecutionOptions defaults;
    X_WH_goal.translation() += -defaults.grasp_depth * grasp.approach.normalized() +
                               defaults.palm_shift * X_WH_goal.linear().col(1);
    TcpTarget target;
    target.p_W = X_WH_goal.translation();
    target.palm_normal_W = X_WH_goal.linear() * robot.palm_normal_in_tcp().normalized();
    target.finger_direction_W = X_WH_goal.linear().col(0);
    const IkResult ik = solve_tcp_ik(robot, base_pose(scene.robot.base_position, scene.robot.base_yaw), target, q0);
    if (ik.reached) q_goal = ik.q;
    used = {Sensor::thumb, Sensor::index, Sensor::middle};
    if (grasp.ring) used.push_back(Sensor::ring);
    if (grasp.pinkie) used.push_back(Sensor::pinkie);
  }

  // TCP held at the goal, palm at the goal orientation, used fingers at
  // `closure`, the others open.
  ControlCommand command(const Simulation& sim, double closure) const {
    ControlCommand c;
    c.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = 5.0 * (X_WH_goal.translation() - sim.rcp_position_W(Rcp::tcp));
    c.palm_orientation_W = Eigen::Quaterniond(X_WH_goal.linear());
    for (int f = 0; f < kFingerCount; ++f) {
      const Sensor finger = static_cast<Sensor>(f);
      const bool in_use = std::find(used.begin(), used.end(), finger) != used.end();
      c.finger_joint_targets[f] = finger_targets(robot, finger, in_use ? closure : 0.0);
    }
    return c;
  }
};

// execute-grasp's close and hold (docs/execution.md §4): index, middle
// (and ring, pinkie) close with their joints until their sensor has touched,
// then, like the thumb, their RCP actuator drives them past their target
// along the pinch direction (the thumb towards the fingers' face, the
// fingers towards the thumb's), pressing with its force bound.
ControlCommand squeeze_command(const ScriptedPinch& pinch, const Simulation& sim, const ExecutionOptions& execution,
                               const Eigen::Vector3d& tcp_target, double closure, const std::vector<Sensor>& touched) {
  ControlCommand c;
  c.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = 5.0 * (tcp_target - sim.rcp_position_W(Rcp::tcp));
  c.palm_orientation_W = Eigen::Quaterniond(pinch.X_WH_goal.linear());
  const Eigen::Vector3d towards_fingers =
      (0.5 * (pinch.grasp.index + pinch.grasp.middle) - pinch.grasp.thumb).normalized();
  const std::vector<std::pair<Sensor, Eigen::Vector3d>> targets{
      {Sensor::thumb, pinch.grasp.thumb + execution.squeeze_overshoot * towards_fingers},
      {Sensor::index, pinch.grasp.index - execution.squeeze_overshoot * towards_fingers},
      {Sensor::middle, pinch.grasp.middle - execution.squeeze_overshoot * towards_fingers},
      {Sensor::ring, pinch.grasp.ring.value_or(Eigen::Vector3d::Zero()) - execution.squeeze_overshoot * towards_fingers},
      {Sensor::pinkie,
       pinch.grasp.pinkie.value_or(Eigen::Vector3d::Zero()) - execution.squeeze_overshoot * towards_fingers}};
  for (const auto& [finger, aim_at_goal] : targets) {
    const int f = static_cast<int>(finger);
    const bool in_use = std::find(pinch.used.begin(), pinch.used.end(), finger) != pinch.used.end();
    const bool squeezing = finger == Sensor::thumb ||
                           (execution.squeeze_fingers && std::find(touched.begin(), touched.end(), finger) != touched.end());
    if (!in_use || !squeezing) {
      c.finger_joint_targets[f] = finger_targets(pinch.robot, finger, in_use ? closure : 0.0);
      continue;
    }
    const Eigen::Vector3d aim = aim_at_goal + (tcp_target - pinch.X_WH_goal.translation());
    c.rcp_velocity_W[f] = execution.squeeze_speed * (aim - sim.rcp_position_W(fingertip_rcp(finger))).normalized();
    if (execution.balance_squeeze && finger != Sensor::thumb)
      c.rcp_max_force[f] = execution.squeeze_force / static_cast<double>(pinch.used.size() - 1);
  }
  return c;
}

TEST(GraspHold, TheClosedHandKeepsTheReleasedBox) {
  const ScriptedPinch pinch;
  ASSERT_GT(pinch.q_goal.size(), 0) << "no reachable affordance on the box";
  const ExecutionOptions execution;
  SimulationOptions options;
  options.object_mode = ObjectMode::fixture;
  options.fingertip_max_force = execution.squeeze_force;
  Simulation sim(pinch.scene, pinch.robot, options);
  sim.set_configuration(pinch.q_goal);
  const Eigen::Vector3d tcp0 = sim.rcp_position_W(Rcp::tcp);
  // Close at 0.5 closure/s, then hold 0.5 s.
  double closure = 0.0;
  std::vector<Sensor> touched;
  const auto step = [&](double c) {
    sim.step_control(squeeze_command(pinch, sim, execution, tcp0, c, touched));
    for (Sensor finger : pinch.used)
      if (sim.in_contact(finger) && std::find(touched.begin(), touched.end(), finger) == touched.end())
        touched.push_back(finger);
  };
  while (closure < 1.0) {
    closure = std::min(1.0, closure + 0.5 * sim.control_period());
    step(closure);
  }
  for (int i = 0; i < 13; ++i) step(1.0);
  ASSERT_TRUE(sim.in_contact(Sensor::thumb)) << "the thumb does not touch the box before the release";
  const Eigen::Isometry3d X_WO_release = sim.object_pose_W();
  sim.release_fixture();
  // 0.12 s: a free fall drops 7 cm in that time.
  for (int i = 0; i < 3; ++i) step(1.0);
  const Eigen::Isometry3d X_WO = sim.object_pose_W();
  const double drop = X_WO_release.translation().z() - X_WO.translation().z();
  const double turn = Eigen::AngleAxisd(X_WO_release.linear().transpose() * X_WO.linear()).angle();
  EXPECT_LT(drop, 0.005) << "m dropped in 0.12 s after the release";
  EXPECT_LT(turn, 0.1) << "rad turned in the hand in 0.12 s after the release";
}

}  // namespace
}  // namespace tg
