#include "execute/grasp_execution.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/stopwatch.h"
#include "execute/attempt_controller.h"
#include "execute/goal_selection.h"
#include "execute/hand_model.h"

namespace tg {

void ExecutionOptions::check() const {
  const std::string where = "execution options";
  require_input(preset == "default" || preset == "paper", where, "preset must be \"default\" or \"paper\"");
  require_input(affordance >= -1, where, "affordance must be a rank >= 0 (or -1 for the best valid one)");
  require_input(max_attempts >= 1, where, "max_attempts must be >= 1");
  ik.check();
  require_input(pinch_closure == -1.0 || (pinch_closure >= 0.0 && pinch_closure <= 1.0), where,
                "pinch_closure must be in [0, 1] (or -1: from the grasp's width)");
  require_input(std::isfinite(pinch_width_margin) && pinch_width_margin >= 0.0, where,
                "pinch_width_margin must be >= 0 m");
  require_input(std::isfinite(roll_step) && roll_step > 0.0, where, "roll_step must be > 0 rad");
  require_input(std::isfinite(max_roll) && max_roll >= 0.0 && max_roll <= EIGEN_PI, where, "max_roll must be in [0, pi] rad");
  require_input(path_reachability_step > 0.0, where, "path_reachability_step must be > 0 m");
  collision.check();
  planner.check();
  const auto positive = [&](double v, const char* name) {
    require_input(std::isfinite(v) && v > 0.0, where, std::string(name) + " must be > 0");
  };
  const auto non_negative = [&](double v, const char* name) {
    require_input(std::isfinite(v) && v >= 0.0, where, std::string(name) + " must be >= 0");
  };
  positive(control_gain, "control_gain");
  positive(control_softening, "control_softening");
  positive(saturation_force, "saturation_force");
  positive(path_speed, "path_speed");
  positive(path_lead, "path_lead");
  positive(tcp_max_speed, "tcp_max_speed");
  positive(fingertip_max_speed, "fingertip_max_speed");
  non_negative(repulsive_gain, "repulsive_gain");
  non_negative(tcp_repulsive_range, "tcp_repulsive_range");
  non_negative(fingertip_repulsive_range, "fingertip_repulsive_range");
  require_input(tcp_repulsive_range > 0.0 || fingertip_repulsive_range > 0.0, where,
                "tcp_repulsive_range and fingertip_repulsive_range cannot both be 0 (use repulsive_gain 0)");
  non_negative(target_plane_tolerance, "target_plane_tolerance");
  positive(near_distance, "near_distance");
  positive(finger_reach_distance, "finger_reach_distance");
  non_negative(preshape_time, "preshape_time");
  positive(close_speed, "close_speed");
  positive(squeeze_force, "squeeze_force");
  positive(squeeze_speed, "squeeze_speed");
  non_negative(squeeze_overshoot, "squeeze_overshoot");
  non_negative(fingertip_stiffness, "fingertip_stiffness");
  non_negative(fingertip_damping, "fingertip_damping");
  non_negative(grasp_depth, "grasp_depth");
  require_input(std::isfinite(palm_shift), where, "palm_shift must be finite");
  non_negative(hold_before_release, "hold_before_release");
  require_input(std::isfinite(off_face_angle) && off_face_angle > 0.0 && off_face_angle <= EIGEN_PI, where,
                "off_face_angle must be in (0, pi] rad");
  non_negative(unload_gain, "unload_gain");
  non_negative(unload_max_speed, "unload_max_speed");
  positive(approach_timeout, "approach_timeout");
  non_negative(approach_stall_time, "approach_stall_time");
  require_input(std::isfinite(approach_stall_ratio) && approach_stall_ratio > 0.0 && approach_stall_ratio < 1.0, where,
                "approach_stall_ratio must be in (0, 1)");
  positive(approach_stall_min_speed, "approach_stall_min_speed");
  non_negative(wrist_force_noise, "wrist_force_noise");
  non_negative(sensed_min_load, "sensed_min_load");
  positive(sensed_load_window, "sensed_load_window");
  non_negative(lift_height, "lift_height");
  positive(lift_speed, "lift_speed");
  non_negative(hold_time, "hold_time");
  require_input(std::isfinite(lift_ratio) && lift_ratio > 0.0 && lift_ratio <= 1.0, where,
                "lift_ratio must be in (0, 1]");
}

Json ExecutionOptions::to_json() const {
  Json json;
  json["preset"] = preset;
  json["affordance"] = affordance;
  json["fallback"] = fallback;
  json["max_attempts"] = max_attempts;
  json["ik"] = {{"position_tolerance", ik.position_tolerance}, {"angle_tolerance", ik.angle_tolerance},
                {"max_iterations", ik.max_iterations},         {"restarts", ik.restarts},
                {"damping", ik.damping},                       {"orientation_weight", ik.orientation_weight},
                {"seed", ik.seed}};
  json["align_pinch"] = align_pinch;
  json["pinch_closure"] = pinch_closure;
  json["pinch_width_margin"] = pinch_width_margin;
  json["swap_thumb"] = swap_thumb;
  json["swap_before_unturned"] = swap_before_unturned;
  json["max_roll"] = max_roll;
  json["roll_step"] = roll_step;
  json["check_path_reachability"] = check_path_reachability;
  json["path_reachability_step"] = path_reachability_step;
  json["plan_approach"] = plan_approach;
  json["collision"] = collision.to_json();
  json["planner"] = planner.to_json();
  json["control_gain"] = control_gain;
  json["control_softening"] = control_softening;
  json["saturation_force"] = saturation_force;
  json["path_speed"] = path_speed;
  json["path_lead"] = path_lead;
  json["tcp_max_speed"] = tcp_max_speed;
  json["fingertip_max_speed"] = fingertip_max_speed;
  json["repulsive_gain"] = repulsive_gain;
  json["tcp_repulsive_range"] = tcp_repulsive_range;
  json["fingertip_repulsive_range"] = fingertip_repulsive_range;
  json["target_plane_tolerance"] = target_plane_tolerance;
  json["near_distance"] = near_distance;
  json["finger_reach_distance"] = finger_reach_distance;
  json["preshape_time"] = preshape_time;
  json["close_speed"] = close_speed;
  json["squeeze_thumb"] = squeeze_thumb;
  json["squeeze_force"] = squeeze_force;
  json["squeeze_speed"] = squeeze_speed;
  json["squeeze_overshoot"] = squeeze_overshoot;
  json["squeeze_fingers"] = squeeze_fingers;
  json["balance_squeeze"] = balance_squeeze;
  json["fingertip_stiffness"] = fingertip_stiffness;
  json["fingertip_damping"] = fingertip_damping;
  json["squeeze_from_touch"] = squeeze_from_touch;
  json["opposed_targets"] = opposed_targets;
  json["off_face_angle"] = off_face_angle;
  json["grasp_depth"] = grasp_depth;
  json["palm_shift"] = palm_shift;
  json["hold_before_release"] = hold_before_release;
  json["unload_before_release"] = unload_before_release;
  json["unload_gain"] = unload_gain;
  json["unload_max_speed"] = unload_max_speed;
  json["approach_timeout"] = approach_timeout;
  json["abort_on_approach_collision"] = abort_on_approach_collision;
  json["approach_stall_time"] = approach_stall_time;
  json["approach_stall_ratio"] = approach_stall_ratio;
  json["approach_stall_min_speed"] = approach_stall_min_speed;
  json["wrist_force_noise"] = wrist_force_noise;
  json["sensed_min_load"] = sensed_min_load;
  json["sensed_load_window"] = sensed_load_window;
  json["lift_height"] = lift_height;
  json["lift_speed"] = lift_speed;
  json["hold_time"] = hold_time;
  json["lift_ratio"] = lift_ratio;
  json["record_trajectory"] = record_trajectory;
  return json;
}

std::vector<std::string> apply_preset(ExecutionOptions& options, const std::string& preset,
                                      const std::function<bool(const std::string&)>& given) {
  require_input(preset == "default" || preset == "paper", "execution options",
                "unknown preset \"" + preset + "\" (default, paper)");
  options.preset = preset;
  std::vector<std::string> set;
  if (preset == "default") return set;
  // Every option in which the default executor departs from Sec. IV-B.3
  // (docs/execution.md, "The two presets").
  const auto paper = [&](const char* key, auto& field, auto value) {
    if (given(key)) return;
    field = value;
    set.emplace_back(key);
  };
  paper("plan_approach", options.plan_approach, false);      // potential field control from the start pose
  paper("check_path_reachability", options.check_path_reachability, false);
  paper("align_pinch", options.align_pinch, false);          // the TCP, not the hand's pinch, at the TCP target
  paper("opposed_targets", options.opposed_targets, false);  // thumb and fingers at the face centres
  paper("swap_thumb", options.swap_thumb, false);            // the thumb on the smaller face only
  paper("max_roll", options.max_roll, 0.0);                  // no roll about the palm normal
  paper("off_face_angle", options.off_face_angle, EIGEN_PI); // no off-face check
  paper("grasp_depth", options.grasp_depth, 0.0);            // the TCP at its target
  paper("palm_shift", options.palm_shift, 0.0);
  paper("squeeze_thumb", options.squeeze_thumb, false);      // close the joints, no squeeze
  paper("squeeze_fingers", options.squeeze_fingers, false);
  paper("balance_squeeze", options.balance_squeeze, false);
  paper("squeeze_from_touch", options.squeeze_from_touch, false);
  paper("unload_before_release", options.unload_before_release, false);
  // The paper ends no approach on a contact (its open thumb, 2.5 cm behind
  // the TCP, brushes the thumb face on the way in); a saturated TCP
  // actuator still ends it.
  paper("abort_on_approach_collision", options.abort_on_approach_collision, false);
  return set;
}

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
  const std::size_t attempts = options.fallback ? std::min<std::size_t>(ranks.size(), options.max_attempts) : 1;
  for (std::size_t a = 0; a < attempts; ++a) {
    const Affordance& affordance = grasps.affordances[ranks[a]];
    Attempt attempt = execute_affordance(scene, robot, cloud, *affordance.grasp, options);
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
