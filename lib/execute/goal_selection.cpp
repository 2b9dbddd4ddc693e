#include "execute/goal_selection.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "core/stopwatch.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "approach/collision_checker.h"
#include "robot/kinematics.h"

namespace tg {
namespace {

// How far a goal variant got before the simulation.
enum class GoalStage { goal_unreachable = 0, not_planned = 1, path_unreachable = 2, ready = 3 };

// The reason of a plan that is not solved.
ExecutionOutcome plan_outcome(PlanStatus status) {
  switch (status) {
    case PlanStatus::start_invalid: return ExecutionOutcome::start_in_collision;
    case PlanStatus::goal_invalid: return ExecutionOutcome::goal_in_collision;
    default: return ExecutionOutcome::no_path;
  }
}

// The IK target of a TCP pose: its position, palm normal and finger direction.
TcpTarget tcp_target_of(const RobotModel& robot, const Eigen::Isometry3d& X_WH) {
  TcpTarget target;
  target.p_W = X_WH.translation();
  target.palm_normal_W = X_WH.linear() * robot.palm_normal_in_tcp().normalized();
  target.finger_direction_W = X_WH.linear().col(0);
  return target;
}

// The arm along the planned path, warm-started waypoint by waypoint; with
// path_continuous only from there (the controller's arm cannot jump to
// another branch of the IK) and away from the joint limits.
// Returns the number of waypoints; fills path_reach_checked / _failed.
std::size_t check_path_reach(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                             const ExecutionOptions& options, Attempt& attempt) {
  const auto waypoints = interpolate_path(attempt.plan.path, options.path_reachability_step, 1e-9);
  IkOptions ik_options = options.ik;
  if (options.path_continuous) {
    check_limit_margin(robot, options.path_limit_margin, "option --path-limit-margin");
    ik_options.restarts = 0;
    ik_options.limit_margin = options.path_limit_margin;
  }
  Eigen::VectorXd q = q0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const IkResult ik = solve_tcp_ik(robot, X_WB, tcp_target_of(robot, waypoints[i]), q, ik_options);
    ++attempt.path_reach_checked;
    if (!ik.reached) {
      attempt.path_reach_failed = static_cast<int>(i);
      break;
    }
    q = ik.q;
  }
  return waypoints.size();
}

// The goal of one variant: IK at the goal, the approach plan, IK along the
// path. Fills the attempt's goal, reachability, plan, reason and timings.
GoalStage prepare_goal(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                       const CloudCollisionChecker& checker, const Grasp& grasp, const GoalVariant& variant,
                       const ExecutionOptions& options, Attempt& attempt) {
  Stopwatch clock;
  const Eigen::Vector3d direction_H =
      Eigen::AngleAxisd(variant.roll, robot.palm_normal_in_tcp().normalized()) * variant.direction_H;
  const Eigen::Isometry3d X_WH_goal = grasp_tcp_pose(grasp, robot.palm_normal_in_tcp(), variant.offset_H, direction_H);
  attempt.goal_W = X_WH_goal;
  attempt.pinch_offset_H = variant.offset_H;
  attempt.pinch_direction_H = direction_H;
  attempt.thumb_swapped = variant.thumb_swapped;
  attempt.pinch_turned = variant.pinch_turned;
  attempt.goal_roll = variant.roll;
  attempt.finger_targets = finger_targets_of(grasp);
  const IkResult goal_ik = solve_tcp_ik(robot, X_WB, tcp_target_of(robot, X_WH_goal), q0, options.ik);
  attempt.goal_reach = ReachCheck{goal_ik.reached, goal_ik.position_error, goal_ik.angle_error};
  attempt.ik_time += clock.seconds();
  if (!goal_ik.reached) {
    std::ostringstream detail;
    detail << "no IK solution for the TCP goal within the joint limits (best: " << goal_ik.position_error << " m, "
           << goal_ik.angle_error << " rad off)";
    attempt.reason = ExecutionOutcome::unreachable;
    attempt.detail = detail.str();
    return GoalStage::goal_unreachable;
  }

  // The approach against the cloud, hand open; without planning (the
  // paper) the TCP's source runs straight from the start to the goal and
  // the potential field's repulsive sources alone keep the hand off the cloud.
  clock.restart();
  const Eigen::Isometry3d X_WH_start = tcp_pose(robot, link_poses(robot, X_WB, q0));
  if (!options.plan_approach) {
    attempt.plan = PlanResult{};
    attempt.plan.status = PlanStatus::solved;
    attempt.plan.path = {X_WH_start, X_WH_goal};
  } else {
    attempt.plan = plan_approach(checker, X_WH_start, X_WH_goal, options.planner);
    attempt.planned = true;
  }
  attempt.planning_time += clock.seconds();
  if (attempt.plan.status != PlanStatus::solved) {
    attempt.reason = plan_outcome(attempt.plan.status);
    attempt.detail = std::string("planner: ") + plan_status_name(attempt.plan.status) + " (" +
                     attempt.plan.statistics.ompl_status + ")";
    return GoalStage::not_planned;
  }

  if (options.check_path_reachability) {
    clock.restart();
    const std::size_t waypoints = check_path_reach(robot, X_WB, q0, options, attempt);
    attempt.ik_time += clock.seconds();
    if (attempt.path_reach_failed >= 0) {
      attempt.reason = ExecutionOutcome::unreachable;
      attempt.detail = "no IK solution at path waypoint " + std::to_string(attempt.path_reach_failed) + " of " +
                       std::to_string(waypoints);
      return GoalStage::path_unreachable;
    }
  }
  return GoalStage::ready;
}

}  // namespace

GoalVariants goal_variants(const RobotModel& robot, const Eigen::VectorXd& q0, const Grasp& grasp,
                           const ExecutionOptions& options) {
  // With align_pinch the hand's own pinch (offset and direction) on the
  // grasp; when the arm cannot reach that orientation, the paper's (TCP x
  // axis on the thumb-to-fingers line), which is reachable more often (the
  // pinch direction is turned 28 degrees about the palm normal against it),
  // with the pinch offset only. With swap_thumb the same with the thumb on
  // the other face.
  GoalVariants out;
  std::vector<GoalVariant>& variants = out.variants;
  if (options.align_pinch) {
    out.pinch_closure = options.pinch_closure >= 0.0
                            ? options.pinch_closure
                            : closure_for_width(robot, q0, grasp_width(grasp) + options.pinch_width_margin);
    const HandPinch pinch = hand_pinch(robot, q0, out.pinch_closure);
    const GoalVariant turned{false, true, pinch.offset_H, pinch.direction_H};
    const GoalVariant unturned{false, false, pinch.offset_H, Eigen::Vector3d::UnitX()};
    const auto swapped = [](GoalVariant v) {
      v.thumb_swapped = true;
      return v;
    };
    if (!options.swap_thumb) {
      variants = {turned, unturned};
    } else if (options.swap_before_unturned) {
      variants = {turned, swapped(turned), unturned, swapped(unturned)};
    } else {
      variants = {turned, unturned, swapped(turned), swapped(unturned)};
    }
  } else {
    variants.push_back(GoalVariant{});
    if (options.swap_thumb) variants.push_back(GoalVariant{true, false, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()});
  }
  // Then each of them rolled about the palm normal, smallest rolls first:
  // the arm reaches some rolls of the hand about the approach and not
  // others (docs/execution.md §7).
  const std::size_t unrolled = variants.size();
  const int roll_steps = static_cast<int>(std::floor(options.max_roll / options.roll_step + 1e-9));
  for (int k = 1; k <= roll_steps; ++k)
    for (std::size_t v = 0; v < unrolled; ++v)
      for (const double sign : {1.0, -1.0}) {
        GoalVariant rolled = variants[v];
        rolled.roll = sign * k * options.roll_step;
        variants.push_back(rolled);
      }
  return out;
}

bool choose_goal(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                 const OrientedCloud& cloud, const Grasp& grasp, const Grasp& swapped,
                 const ExecutionOptions& options, Attempt& attempt) {
  const GoalVariants goals = goal_variants(robot, q0, grasp, options);
  const Stopwatch clock;
  const CloudCollisionChecker checker(cloud, hand_collision_model(robot, q0), options.collision);
  const double checker_time = clock.seconds();
  std::optional<Attempt> best;
  GoalStage best_stage = GoalStage::goal_unreachable;
  std::vector<Attempt::GoalTrial> trials;
  double ik_time = 0.0, planning_time = checker_time;
  for (const GoalVariant& variant : goals.variants) {
    Attempt candidate;
    candidate.pinch_closure = goals.pinch_closure;
    const Grasp& g = variant.thumb_swapped ? swapped : grasp;
    const GoalStage stage = prepare_goal(robot, X_WB, q0, checker, g, variant, options, candidate);
    trials.push_back(Attempt::GoalTrial{variant.thumb_swapped, variant.pinch_turned, variant.roll,
                                        stage == GoalStage::ready ? ExecutionOutcome::none : candidate.reason,
                                        candidate.goal_reach});
    ik_time += candidate.ik_time;
    planning_time += candidate.planning_time;
    const bool better = !best || stage > best_stage ||
                        (stage == best_stage && stage == GoalStage::goal_unreachable &&
                         candidate.goal_reach.position_error < best->goal_reach.position_error);
    if (better) {
      best = std::move(candidate);
      best_stage = stage;
    }
    if (stage == GoalStage::ready) break;
  }
  attempt = std::move(*best);
  attempt.goal_trials = std::move(trials);
  attempt.ik_time = ik_time;
  attempt.planning_time = planning_time;
  if (best_stage == GoalStage::ready) return true;
  // Known to the robot before it moves.
  attempt.sensed_success = false;
  attempt.sensed_reason = attempt.reason;
  attempt.sensed_detail = attempt.detail;
  return false;
}

}  // namespace tg
