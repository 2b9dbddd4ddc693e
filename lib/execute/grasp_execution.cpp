#include "execute/grasp_execution.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/stopwatch.h"
#include "execute/attempt_controller.h"
#include "execute/goal_selection.h"
#include "execute/hand_model.h"

namespace tg {

Attempt execute_affordance(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                           const Grasp& planned, const ExecutionOptions& options) {
  options.check();
  const Grasp grasp = options.opposed_targets ? opposed_targets(planned) : planned;
  const Grasp swapped_grasp = thumb_swapped(grasp);
  const Eigen::Isometry3d X_WB = base_pose(scene.robot.base_position, scene.robot.base_yaw);
  const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
  Attempt attempt;
  if (!choose_goal(robot, X_WB, q0, cloud, grasp, swapped_grasp, options, attempt)) return attempt;

  const Stopwatch clock;
  const Grasp& executed = attempt.thumb_swapped ? swapped_grasp : grasp;
  const Eigen::Isometry3d X_WH_goal = attempt.goal_W;
  const std::vector<Eigen::Isometry3d> path = attempt.plan.path;
  AttemptController controller(scene, robot, cloud, executed, options, attempt);
  controller.run(path, X_WH_goal);
  controller.finish();
  attempt.simulated = true;
  attempt.simulation_time = clock.seconds();
  return attempt;
}

ExecutionResult execute_grasp(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                              const GraspSet& grasps, const ExecutionOptions& options) {
  options.check();
  const Stopwatch clock;
  ExecutionResult result;
  result.cloud_points = cloud.size();
  result.valid_affordances = grasps.valid_count();
  std::vector<int> ranks;
  if (options.affordance >= 0) {
    require_input(options.affordance < static_cast<int>(grasps.affordances.size()), grasps.source_faces,
                  "affordance " + std::to_string(options.affordance) + " does not exist (the grasps file has " +
                      std::to_string(grasps.affordances.size()) + ")");
    require_input(grasps.affordances[options.affordance].grasp.has_value(), "grasps",
                  "affordance " + std::to_string(options.affordance) + " is not valid (score " +
                      std::to_string(grasps.affordances[options.affordance].filters.score) + ")");
    ranks.push_back(options.affordance);
  }
  for (std::size_t i = 0; i < grasps.affordances.size(); ++i)
    if (grasps.affordances[i].grasp && static_cast<int>(i) != options.affordance) ranks.push_back(static_cast<int>(i));
  if (options.affordance >= 0) std::stable_sort(ranks.begin() + 1, ranks.end());
  if (ranks.empty()) {
    result.reason = ExecutionOutcome::no_valid_grasp;
    result.detail = "the grasps file has no valid affordance";
    result.sensed_reason = result.reason;
    result.total_time = clock.seconds();
    return result;
  }
  const std::size_t most_attempts = options.fallback ? options.max_attempts : 1;
  for (std::size_t a = 0; a < ranks.size() && result.attempts.size() < most_attempts; ++a) {
    const Affordance& affordance = grasps.affordances[ranks[a]];
    Attempt attempt = execute_affordance(scene, robot, cloud, *affordance.grasp, options);
    if (!attempt.simulated && options.skip_infeasible && options.affordance < 0 && a + 1 < ranks.size()) {
      result.skipped.push_back({ranks[a], attempt.reason, attempt.detail});
      continue;
    }
    attempt.rank = ranks[a];
    attempt.face_1 = affordance.face_1;
    attempt.face_2 = affordance.face_2;
    attempt.score = affordance.filters.score;
    result.attempts.push_back(std::move(attempt));
    // The robot retries on what it senses, never on the ground truth.
    if (result.attempts.back().sensed_success) break;
  }
  // The reported attempt: the one the robot senses as held, or else the
  // first (best-ranked).
  result.chosen = result.attempts.back().sensed_success ? static_cast<int>(result.attempts.size()) - 1 : 0;
  const Attempt& chosen = result.attempts[result.chosen];
  result.success = chosen.success;
  result.reason = chosen.reason;
  result.detail = chosen.detail;
  result.sensed_success = chosen.sensed_success;
  result.sensed_reason = chosen.sensed_reason;
  result.total_time = clock.seconds();
  return result;
}

}  // namespace tg
