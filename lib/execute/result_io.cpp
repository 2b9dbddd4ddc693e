#include <Eigen/Geometry>

#include "execute/grasp_execution.h"

namespace tg {
namespace {

Json quaternion_json(const Eigen::Quaterniond& q) { return Json::array({q.x(), q.y(), q.z(), q.w()}); }

Json pose_json(const Eigen::Isometry3d& X) {
  return Json{{"position", to_json(Eigen::Vector3d(X.translation()))},
              {"quaternion", quaternion_json(Eigen::Quaterniond(X.linear()).normalized())}};
}

Json sensors_json(const std::vector<Sensor>& sensors) {
  Json list = Json::array();
  for (Sensor s : sensors) list.push_back(sensor_name(s));
  return list;
}

Json goal_trials_json(const std::vector<Attempt::GoalTrial>& goal_trials) {
  Json trials = Json::array();
  for (const Attempt::GoalTrial& t : goal_trials)
    trials.push_back({{"thumb_swapped", t.thumb_swapped},
                      {"pinch_turned", t.pinch_turned},
                      {"roll", t.roll},
                      {"reason", execution_outcome_name(t.reason)},
                      {"goal_reached", t.goal_reach.reached},
                      {"goal_position_error", t.goal_reach.position_error},
                      {"goal_angle_error", t.goal_reach.angle_error}});
  return trials;
}

// The goal the attempt chose, how it was chosen and whether the arm reaches it.
void add_goal(Json& json, const Attempt& a) {
  json["goal"] = pose_json(a.goal_W);
  json["pinch_offset"] = to_json(a.pinch_offset_H);
  json["pinch_direction"] = to_json(a.pinch_direction_H);
  json["pinch_closure"] = a.pinch_closure;
  json["goal_variant"] = {{"thumb_swapped", a.thumb_swapped}, {"pinch_turned", a.pinch_turned}, {"roll", a.goal_roll}};
  json["goal_variants_tried"] = goal_trials_json(a.goal_trials);
  Json targets = Json::object();
  for (const auto& [finger, p_W] : a.finger_targets) targets[std::string(sensor_name(finger))] = to_json(p_W);
  json["finger_targets"] = targets;
  json["reachability"] = {{"goal_reached", a.goal_reach.reached},
                          {"goal_position_error", a.goal_reach.position_error},
                          {"goal_angle_error", a.goal_reach.angle_error},
                          {"path_waypoints_checked", a.path_reach_checked},
                          {"path_first_unreached", a.path_reach_failed}};
}

Json plan_json(const Attempt& a, bool with_timings) {
  if (!a.planned) return nullptr;
  Json path = Json::array();
  for (const auto& X : a.plan.path) path.push_back(pose_json(X));
  return {{"status", plan_status_name(a.plan.status)},
          {"statistics", a.plan.statistics.to_json(with_timings)},
          {"path", path}};
}

Json phases_json(const std::vector<PhaseSpan>& spans) {
  Json phases = Json::array();
  for (const PhaseSpan& p : spans)
    phases.push_back({{"name", p.name}, {"first_step", p.first_step}, {"last_step", p.last_step}});
  return phases;
}

Json trajectory_json(const std::vector<TrajectorySample>& trajectory) {
  Json rows = Json::array();
  for (const TrajectorySample& s : trajectory) {
    const Eigen::Quaterniond q = s.object_q_W.normalized();
    rows.push_back({s.step, s.time, s.object_p_W.x(), s.object_p_W.y(), s.object_p_W.z(), q.x(), q.y(), q.z(), q.w(),
                    s.tcp_p_W.x(), s.tcp_p_W.y(), s.tcp_p_W.z(), s.hand_force_W.x(), s.hand_force_W.y(),
                    s.hand_force_W.z(), s.contacts, s.touching});
  }
  return {{"columns", {"step", "time", "object_x", "object_y", "object_z", "object_qx", "object_qy", "object_qz",
                       "object_qw", "tcp_x", "tcp_y", "tcp_z", "hand_force_x", "hand_force_y", "hand_force_z",
                       "contacts", "touching"}},
          {"rows", rows}};
}

Json attempt_json(const Attempt& a, bool with_timings) {
  Json json;
  json["affordance"] = {{"rank", a.rank}, {"face_1", a.face_1}, {"face_2", a.face_2}, {"score", a.score}};
  json["success"] = a.success;
  json["reason"] = execution_outcome_name(a.reason);
  json["detail"] = a.detail;
  json["sensed_success"] = a.sensed_success;
  json["sensed_reason"] = execution_outcome_name(a.sensed_reason);
  json["sensed_detail"] = a.sensed_detail;
  json["wrist_load_before_release"] = to_json(a.wrist_load_before_release_W);
  json["wrist_load_lifted"] = to_json(a.wrist_load_lifted_W);
  json["hand_force_at_release"] = to_json(a.hand_force_at_release_W);
  json["squeeze_axis"] = to_json(a.squeeze_axis_W);
  Json link_forces = Json::array();
  for (const LinkContactForce& f : a.contact_forces_at_release)
    link_forces.push_back({{"link", f.link}, {"force", to_json(f.force_W)}, {"point", to_json(f.point_W)}});
  json["contact_forces_at_release"] = link_forces;
  add_goal(json, a);
  json["plan"] = plan_json(a, with_timings);
  json["fingers_used"] = sensors_json(a.fingers_used);
  json["fingers_in_contact_after_closing"] = sensors_json(a.fingers_in_contact_closed);
  json["fingers_off_face"] = sensors_json(a.fingers_off_face);
  json["fingers_in_contact"] = sensors_json(a.fingers_in_contact);
  json["closure_at_release"] = a.closure_at_release;
  json["contacts_at_release"] = a.contacts_at_release;
  json["lift_height"] = a.lift_commanded;
  json["object_rise"] = a.object_rise;
  json["tcp_rise"] = a.tcp_rise;
  json["hold_time"] = a.hold_time;
  json["control_steps"] = a.control_steps;
  json["simulated_time"] = a.simulated_time;
  json["phases"] = phases_json(a.phases);
  json["trajectory"] = trajectory_json(a.trajectory);
  if (with_timings)
    json["timings"] = {{"ik", a.ik_time}, {"planning", a.planning_time}, {"simulation", a.simulation_time}};
  return json;
}

}  // namespace

Json result_to_json(const ExecutionResult& result, const ExecutionOptions& options, const Json& inputs,
                    const Json& tool_options, bool with_timings) {
  Json json = make_document("result", 1);
  json["success"] = result.success;
  json["reason"] = execution_outcome_name(result.reason);
  json["detail"] = result.detail;
  json["sensed_success"] = result.sensed_success;
  json["sensed_reason"] = execution_outcome_name(result.sensed_reason);
  // Attempts whose sensed verdict differs from the ground truth's.
  int disagreements = 0;
  for (const Attempt& a : result.attempts) disagreements += a.success != a.sensed_success ? 1 : 0;
  json["verdict_disagreements"] = disagreements;
  json["preset"] = options.preset;
  json["inputs"] = inputs;
  json["cloud_points"] = result.cloud_points;
  json["valid_affordances"] = result.valid_affordances;
  Json attempts = Json::array();
  for (const Attempt& a : result.attempts) attempts.push_back(attempt_json(a, with_timings));
  json["attempts"] = attempts;
  Json skipped = Json::array();
  for (const ExecutionResult::Skipped& k : result.skipped)
    skipped.push_back({{"rank", k.rank}, {"reason", execution_outcome_name(k.reason)}, {"detail", k.detail}});
  json["skipped"] = skipped;
  Json previews = Json::array();
  for (const ExecutionResult::Preview& v : result.previews)
    previews.push_back(
        {{"rank", v.rank}, {"lifted", v.lifted}, {"trials", v.trials}, {"lifts", v.lifts}, {"reason", v.reason}});
  json["previews"] = previews;
  json["chosen_attempt"] = result.chosen;
  if (result.chosen >= 0) {
    const Attempt& a = result.attempts[result.chosen];
    json["affordance"] = attempts[result.chosen]["affordance"];
    json["fingers_in_contact"] = sensors_json(a.fingers_in_contact);
    json["lift_height"] = a.lift_commanded;
    json["object_rise"] = a.object_rise;
    json["hold_time"] = a.hold_time;
  } else {
    json["affordance"] = nullptr;
    json["fingers_in_contact"] = Json::array();
    json["lift_height"] = 0.0;
    json["object_rise"] = 0.0;
    json["hold_time"] = 0.0;
  }
  json["options"] = options.to_json();
  json["tool_options"] = tool_options;
  if (with_timings) json["timings"] = {{"total", result.total_time}};
  return json;
}

}  // namespace tg
