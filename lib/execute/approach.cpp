// The approach and preshape phases of an attempt (AttemptController).
#include <sstream>

#include "execute/attempt_controller.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"

namespace tg {

// The TCP follows an attractive source that moves along the path, fingers
// held open, the palm turned as the path says.
bool AttemptController::approach(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal) {
  begin_phase("approach");
  const double w = options_.planner.rotation_weight;
  const std::vector<Eigen::Isometry3d> poses = interpolate_path(path, 0.002, w);
  std::size_t k = 0;
  const long limit = steps_for(options_.approach_timeout);
  const long stall_limit = options_.approach_stall_time > 0.0 ? steps_for(options_.approach_stall_time) : 0;
  long stalled = 0;
  for (long i = 0; i < limit; ++i) {
    const Eigen::Vector3d p = sim_.rcp_position_W(Rcp::tcp);
    double budget = options_.path_speed * dt();
    while (k + 1 < poses.size() && (poses[k + 1].translation() - p).norm() < options_.path_lead) {
      const double d = pose_distance(poses[k], poses[k + 1], w);
      if (d > budget) break;
      budget -= d;
      ++k;
    }
    ControlCommand command;
    command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] =
        velocity(Rcp::tcp, poses[k].translation(), options_.tcp_repulsive_range, options_.tcp_max_speed);
    command.palm_orientation_W = Eigen::Quaterniond(poses[k].linear());
    open_unused(command, true);
    step(command);
    if (options_.abort_on_approach_collision && !sim_.contacts().empty()) {
      std::ostringstream detail;
      detail << "sensor " << sensor_name(sim_.contacts().front().sensor) << " felt the object at control step "
             << sim_.control_step_index() << ", " << k << " of " << poses.size() << " path states followed";
      fail(ExecutionOutcome::collision_on_approach, detail.str());
      return false;
    }
    // The TCP's actuator saturating: commanded, but not moving along the command.
    const Eigen::Vector3d& commanded = *command.rcp_velocity_W[static_cast<int>(Rcp::tcp)];
    const double speed = commanded.norm();
    const bool blocked = speed >= options_.approach_stall_min_speed &&
                         sim_.rcp_velocity_W(Rcp::tcp).dot(commanded) < options_.approach_stall_ratio * speed * speed;
    stalled = blocked ? stalled + 1 : 0;
    if (stall_limit > 0 && stalled >= stall_limit) {
      std::ostringstream detail;
      detail << "the TCP moved at less than " << options_.approach_stall_ratio << " of its commanded speed for "
             << options_.approach_stall_time << " s at control step " << sim_.control_step_index() << ", " << k
             << " of " << poses.size() << " path states followed";
      fail(ExecutionOutcome::approach_blocked, detail.str());
      return false;
    }
    if (k + 1 == poses.size() &&
        (sim_.rcp_position_W(Rcp::tcp) - X_WH_goal.translation()).norm() < options_.near_distance) {
      end_phase();
      return true;
    }
  }
  std::ostringstream detail;
  detail << "TCP " << (sim_.rcp_position_W(Rcp::tcp) - X_WH_goal.translation()).norm()
         << " m from its goal after " << options_.approach_timeout << " s";
  fail(ExecutionOutcome::approach_timeout, detail.str());
  return false;
}

// The palm normal towards the grasp centre, seen from the hand's pinch point.
Eigen::Quaterniond AttemptController::palm_towards_centre() const {
  const Eigen::Vector3d p = sim_.rcp_position_W(Rcp::tcp) + attempt_.goal_W.linear() * attempt_.pinch_offset_H;
  const Eigen::Vector3d fingers = fingers_centre(grasp_) - grasp_.thumb;
  return Eigen::Quaterniond(
      tcp_rotation(robot_.palm_normal_in_tcp(), (grasp_.centre - p).normalized(), fingers, attempt_.pinch_direction_H));
}

// Near the goal: the fingertip RCPs in use move to their targets, the
// unused fingers stay open, the palm normal points at the grasp centre.
void AttemptController::preshape(const Eigen::Isometry3d& X_WH_goal) {
  begin_phase("preshape");
  tcp_hold_ = X_WH_goal.translation() - options_.grasp_depth * grasp_.approach.normalized() +
              options_.palm_shift * X_WH_goal.linear().col(1);
  const long limit = steps_for(options_.preshape_time);
  for (long i = 0; i < limit; ++i) {
    ControlCommand command;
    command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] =
        velocity(Rcp::tcp, tcp_hold_, options_.tcp_repulsive_range, options_.tcp_max_speed);
    command.palm_orientation_W = palm_towards_centre();
    bool all_there = true;
    for (const auto& [finger, target] : targets_) {
      const Rcp rcp = fingertip_rcp(finger);
      command.rcp_velocity_W[static_cast<int>(rcp)] =
          velocity(rcp, target, options_.fingertip_repulsive_range, options_.fingertip_max_speed);
      const bool there = (sim_.rcp_position_W(rcp) - target).norm() < options_.finger_reach_distance;
      all_there = all_there && (there || sensor_touching(sim_, finger));
    }
    open_unused(command, false);
    step(command);
    if (all_there) break;
  }
  palm_hold_ = palm_towards_centre();
  end_phase();
}

}  // namespace tg
