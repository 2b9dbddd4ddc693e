#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/mesh_io.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "sampled_case.h"
#include "sim/object_mass.h"

namespace tg {
namespace {

// The box scene (5 x 7 x 15 cm, standing at (0.4, 0, 0.2)).
struct BoxCase : SampledCase {
  BoxCase() : SampledCase("box", 1500, 17) {}
};

TEST(ExecuteGrasp, ScriptedGraspOnABoxLiftsIt) {
  seed_planner(1);
  const BoxCase box;
  ASSERT_GT(box.grasps.valid_count(), 0u);
  ExecutionOptions options;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options);
  ASSERT_EQ(result.attempts.size(), 1u);
  const Attempt& a = result.attempts.front();
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  EXPECT_EQ(result.reason, ExecutionOutcome::none);
  // The robot senses the same: fingers on both faces, the wrist carrying a load.
  EXPECT_TRUE(result.sensed_success) << result.sensed_reason << ": " << a.sensed_detail;
  EXPECT_EQ(result.sensed_reason, ExecutionOutcome::none);
  EXPECT_GE(a.object_rise, 0.8 * options.lift_height);
  EXPECT_NEAR(a.hold_time, options.hold_time, 0.05);
  EXPECT_NE(std::find(a.fingers_in_contact.begin(), a.fingers_in_contact.end(), Sensor::thumb),
            a.fingers_in_contact.end());
  // The verdict can be checked from the recorded trajectory alone: the object
  // rests until the fixture goes, then rises with the TCP.
  ASSERT_FALSE(a.trajectory.empty());
  EXPECT_EQ(a.trajectory.size(), static_cast<std::size_t>(a.control_steps));
  const double rise = a.trajectory.back().object_p_W.z() - a.trajectory.front().object_p_W.z();
  EXPECT_GE(rise, 0.8 * options.lift_height);
  EXPECT_EQ(a.plan.status, PlanStatus::solved);
  EXPECT_GE(a.plan.path.size(), 2u);
  // Held lifted and at rest, the box takes its weight from the hand alone:
  // the hand's mean force on it over the last second is m g upwards, within
  // 5 % (execute-grasp.box-lifts: 2.57 N of 2.575 N), with no more than 0.3 N
  // sideways.
  const double weight = mass_properties(read_mesh(box.scene.object.mesh), box.scene.object.density).mass *
                        box.scene.physics.gravity;
  Eigen::Vector3d mean_force = Eigen::Vector3d::Zero();
  const std::size_t last_second = static_cast<std::size_t>(std::lround(1.0 / 0.04));
  ASSERT_GT(a.trajectory.size(), last_second);
  for (std::size_t i = a.trajectory.size() - last_second; i < a.trajectory.size(); ++i)
    mean_force += a.trajectory[i].hand_force_W / static_cast<double>(last_second);
  EXPECT_NEAR(mean_force.z(), weight, 0.05 * weight) << mean_force.transpose();
  EXPECT_LT(mean_force.head<2>().norm(), 0.3) << mean_force.transpose();
  EXPECT_GT(a.trajectory.back().contacts, 0);
  // The push at the release per link adds up to the hand's push, and the
  // thumb is among the links it came through.
  Eigen::Vector3d per_link_sum = Eigen::Vector3d::Zero();
  bool thumb_pushed = false;
  for (const LinkContactForce& f : a.contact_forces_at_release) {
    per_link_sum += f.force_W;
    thumb_pushed = thumb_pushed || f.link == "thumb_distal";
  }
  EXPECT_NEAR((per_link_sum - a.hand_force_at_release_W).norm(), 0.0, 1e-9);
  EXPECT_TRUE(thumb_pushed);
}

// The sphere (r 4 cm) held by a three-finger pinch: it needs the hand's own
// pinch direction on the grasp and the balanced squeeze (docs/execution.md
// §6). Of 8 sampled clouds (seeds 1-8, 3000 points) 8 lift with --fallback
// (docs/execution.md §7); this is seed 4, whose best-ranked affordance the
// arm could not reach before the thumb swap (§7).
TEST(ExecuteGrasp, ScriptedGraspOnTheSphereLiftsIt) {
  seed_planner(1);
  const SampledCase sphere("sphere", 3000, 4);
  ASSERT_GT(sphere.grasps.valid_count(), 1u);
  ExecutionOptions options;
  options.fallback = true;
  const ExecutionResult result = execute_grasp(sphere.scene, sphere.robot, sphere.cloud, sphere.grasps, options);
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  const Attempt& a = result.attempts[result.chosen];
  EXPECT_GE(a.object_rise, 0.8 * options.lift_height);
  EXPECT_NE(std::find(a.fingers_in_contact.begin(), a.fingers_in_contact.end(), Sensor::thumb),
            a.fingers_in_contact.end());
  EXPECT_TRUE(a.pinch_direction_H.isApprox(hand_pinch(sphere.robot, sphere.robot.initial_configuration(), a.pinch_closure).direction_H) ||
              a.pinch_direction_H.isApprox(Eigen::Vector3d::UnitX()));
}

// The box sampled with seed 1 (3000 points, as docs/execution.md §7): the
// arm reaches the best affordance's goal with the thumb on its smaller face
// but not the path to it (either orientation); with the thumb on the other
// face it reaches both.
TEST(ExecuteGrasp, TurnsTheThumbToTheOtherFaceWhenTheArmCannotReach) {
  seed_planner(1);
  const SampledCase box("box", 3000, 1);
  ASSERT_GT(box.grasps.valid_count(), 0u);
  const Grasp& grasp = *box.grasps.affordances.front().grasp;
  ExecutionOptions options;
  options.max_roll = 0.0;  // the swap alone (rolled by 5 degrees the unswapped goal is in reach too)
  options.opposed_targets = false;  // the grasp's own targets, swapped below
  options.swap_thumb = false;
  const Attempt unswapped = execute_affordance(box.scene, box.robot, box.cloud, grasp, options);
  EXPECT_EQ(unswapped.reason, ExecutionOutcome::unreachable) << unswapped.detail;
  ASSERT_EQ(unswapped.goal_trials.size(), 2u);
  EXPECT_FALSE(unswapped.thumb_swapped);

  seed_planner(1);
  options.swap_thumb = true;
  const Attempt a = execute_affordance(box.scene, box.robot, box.cloud, grasp, options);
  ASSERT_EQ(a.goal_trials.size(), 3u);
  EXPECT_FALSE(a.goal_trials[0].thumb_swapped);
  EXPECT_EQ(a.goal_trials[0].reason, ExecutionOutcome::unreachable);
  EXPECT_FALSE(a.goal_trials[1].thumb_swapped);
  EXPECT_EQ(a.goal_trials[1].reason, ExecutionOutcome::unreachable);
  EXPECT_TRUE(a.goal_trials[2].thumb_swapped);
  EXPECT_TRUE(a.goal_trials[2].pinch_turned);
  EXPECT_EQ(a.goal_trials[2].reason, ExecutionOutcome::none);
  EXPECT_TRUE(a.thumb_swapped);
  // The executed targets: the thumb on the grasp's finger face, index and
  // middle on its thumb face.
  ASSERT_GE(a.finger_targets.size(), 3u);
  EXPECT_EQ(a.finger_targets[0].first, Sensor::thumb);
  EXPECT_TRUE(a.finger_targets[0].second.isApprox(0.5 * (grasp.index + grasp.middle)));
  EXPECT_TRUE((0.5 * (a.finger_targets[1].second + a.finger_targets[2].second)).isApprox(grasp.thumb));
  // It was planned and executed. Whether the box is then lifted is the
  // hold's business, not the goal's: this cloud in double precision slips,
  // the same one through the tool (`sample-surface ... --seed 1`, PLY floats)
  // lifts it 11 cm.
  EXPECT_EQ(a.plan.status, PlanStatus::solved);
  EXPECT_EQ(a.path_reach_failed, -1);
  ASSERT_FALSE(a.phases.empty());
  EXPECT_EQ(a.phases.front().name, "approach");
}

// A 6 cm pinch from above of an object at the scenes' default position,
// the thumb-to-fingers line 75 degrees from the x axis: the arm misses all
// four goals (turned and unturned, either face; 9-41 mm, measured) but
// reaches the swapped turned one rolled by 5 degrees about the palm normal.
// The cloud (the sampled box moved 1 m aside) keeps out of the way, so that
// only the arm decides.
TEST(ExecuteGrasp, RollsTheHandWhenNoGoalIsInReach) {
  seed_planner(1);
  BoxCase box;
  for (Eigen::Vector3d& p : box.cloud.positions) p += Eigen::Vector3d(0.0, 1.0, 0.0);
  const double angle = 75.0 * EIGEN_PI / 180.0;
  const Eigen::Vector3d d(std::cos(angle), std::sin(angle), 0.0);
  Grasp grasp;
  grasp.centre = Eigen::Vector3d(0.4, 0.0, 0.2);
  grasp.approach = Eigen::Vector3d::UnitZ();
  grasp.plane_normal = d;
  grasp.tcp_target = grasp.centre + 0.09 * grasp.approach;
  grasp.finger_line = d.cross(grasp.approach);
  grasp.thumb = grasp.centre - 0.03 * d;
  grasp.index = grasp.centre + 0.03 * d - 0.011 * grasp.finger_line;
  grasp.middle = grasp.centre + 0.03 * d + 0.011 * grasp.finger_line;
  ExecutionOptions options;
  options.lift_height = 0.0;
  options.hold_time = 0.0;
  options.max_roll = 0.0;
  const Attempt unrolled = execute_affordance(box.scene, box.robot, box.cloud, grasp, options);
  EXPECT_EQ(unrolled.reason, ExecutionOutcome::unreachable);
  ASSERT_EQ(unrolled.goal_trials.size(), 4u);
  for (const Attempt::GoalTrial& t : unrolled.goal_trials) EXPECT_FALSE(t.goal_reach.reached);

  options.max_roll = 0.175;
  const Attempt a = execute_affordance(box.scene, box.robot, box.cloud, grasp, options);
  // Tried: the four, then T +-5 degrees, u +-5 degrees, swapped T +5 degrees.
  ASSERT_GE(a.goal_trials.size(), 9u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_FALSE(a.goal_trials[i].goal_reach.reached) << i;
  const Attempt::GoalTrial& reached = a.goal_trials[8];
  EXPECT_TRUE(reached.goal_reach.reached);
  EXPECT_TRUE(reached.thumb_swapped);
  EXPECT_TRUE(reached.pinch_turned);
  EXPECT_NEAR(reached.roll, options.roll_step, 1e-12);
  EXPECT_NE(a.reason, ExecutionOutcome::unreachable) << a.detail;
}

TEST(ExecuteGrasp, TheSameGraspWithoutFrictionSlips) {
  seed_planner(1);
  BoxCase box;
  box.scene.physics.friction = 0.0;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, ExecutionOptions{});
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, ExecutionOutcome::slipped) << result.detail;
  EXPECT_LT(result.attempts.front().object_rise, 0.8 * 0.10);
  // The dropped box is felt as dropped: no finger feels it, the wrist carries nothing.
  EXPECT_FALSE(result.sensed_success);
  EXPECT_EQ(result.sensed_reason, ExecutionOutcome::contact_lost) << result.attempts.front().sensed_detail;
  EXPECT_LT(std::abs(result.attempts.front().wrist_load_lifted_W.z()), 0.1);
}

// --fallback retries on the robot's own verdict: with friction 0 the box
// drops, which the sensors feel, and the next affordance is tried.
TEST(ExecuteGrasp, FallbackRetriesOnASensedFailure) {
  seed_planner(1);
  BoxCase box;
  box.scene.physics.friction = 0.0;
  ASSERT_GT(box.grasps.valid_count(), 1u);
  ExecutionOptions options;
  options.fallback = true;
  options.max_attempts = 2;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options);
  ASSERT_EQ(result.attempts.size(), 2u);
  EXPECT_FALSE(result.attempts.front().sensed_success);
  EXPECT_EQ(result.chosen, 0);
}

// ...and never on the ground truth: with --lift-ratio 1 the ground truth
// calls the lifted box slipped (it sits 1 mm lower in the hand than the
// TCP rose), while the robot feels it held; no second affordance is tried.
TEST(ExecuteGrasp, FallbackIsNotTriggeredByTheGroundTruth) {
  seed_planner(1);
  const BoxCase box;
  ASSERT_GT(box.grasps.valid_count(), 1u);
  ExecutionOptions options;
  options.fallback = true;
  options.lift_ratio = 1.0;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options);
  ASSERT_EQ(result.attempts.size(), 1u);
  const Attempt& a = result.attempts.front();
  EXPECT_LT(a.object_rise, options.lift_height);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, ExecutionOutcome::slipped);
  EXPECT_TRUE(result.sensed_success) << result.sensed_reason << ": " << a.sensed_detail;
  const Json json = result_to_json(result, options, Json::object(), Json::object(), false);
  EXPECT_EQ(json["verdict_disagreements"], 1);
  EXPECT_EQ(json["attempts"][0]["sensed_success"], true);
  EXPECT_EQ(json["attempts"][0]["success"], false);
}

// The true box 6 cm nearer the hand than its cloud says: the hand runs into
// it on the approach. The first contacts are of links without a sensor;
// they do not end the approach, which goes on until the
// TCP's actuator saturates against the box (approach_blocked).
TEST(ExecuteGrasp, AnUnfeltContactOnTheApproachDoesNotEndIt) {
  seed_planner(1);
  BoxCase box;
  box.scene.object.position.y() += 0.06;
  const Affordance& best = *std::find_if(box.grasps.affordances.begin(), box.grasps.affordances.end(),
                                         [](const Affordance& a) { return a.grasp.has_value(); });
  const Attempt a = execute_affordance(box.scene, box.robot, box.cloud, *best.grasp, ExecutionOptions{});
  ASSERT_FALSE(a.phases.empty());
  const PhaseSpan& approach = a.phases.front();
  ASSERT_EQ(approach.name, "approach");
  const auto unfelt = std::find_if(a.trajectory.begin(), a.trajectory.end(), [&](const TrajectorySample& s) {
    return s.step >= approach.first_step && s.contacts > 0 && s.touching == 0;
  });
  ASSERT_NE(unfelt, a.trajectory.end()) << "the approach never touched the box unfelt";
  EXPECT_GT(approach.last_step, unfelt->step);
  EXPECT_EQ(a.reason, ExecutionOutcome::approach_blocked) << a.detail;
  EXPECT_EQ(a.sensed_reason, a.reason);
  EXPECT_FALSE(a.success);
}

SensedHold held_box() {
  SensedHold hold;
  hold.fingers_in_contact = {Sensor::thumb, Sensor::index, Sensor::middle};
  hold.tcp_rise = 0.1;
  hold.lift_commanded = 0.1;
  hold.load_before_release_z = 0.2;
  hold.load_lifted_z = 2.5;
  return hold;
}

TEST(JudgeSensedHold, FingersOnBothSidesAndAWristLoadAreAHold) {
  const SensedVerdict verdict = judge_sensed_hold(held_box(), ExecutionOptions{});
  EXPECT_TRUE(verdict.success);
  EXPECT_EQ(verdict.reason, ExecutionOutcome::none);
}

TEST(JudgeSensedHold, AThumbAloneIsLostContact) {
  SensedHold hold = held_box();
  hold.fingers_in_contact = {Sensor::thumb, Sensor::palm};
  EXPECT_EQ(judge_sensed_hold(hold, ExecutionOptions{}).reason, ExecutionOutcome::contact_lost);
  hold.fingers_in_contact = {Sensor::index, Sensor::middle};
  EXPECT_EQ(judge_sensed_hold(hold, ExecutionOptions{}).reason, ExecutionOutcome::contact_lost);
}

// A hand that pressed down on the fixed object and holds nothing after the
// release reads a rise of its vertical load, but no load: not a hold. One
// that pushed up on the fixed object harder than the object weighs reads a
// fall of its load, and holds it.
TEST(JudgeSensedHold, TheLoadAfterTheLiftDecidesNotItsChange) {
  SensedHold hold = held_box();
  hold.load_before_release_z = -5.0;
  hold.load_lifted_z = 0.1;
  EXPECT_EQ(judge_sensed_hold(hold, ExecutionOptions{}).reason, ExecutionOutcome::no_load);
  hold.load_before_release_z = 8.0;
  hold.load_lifted_z = 2.5;
  EXPECT_TRUE(judge_sensed_hold(hold, ExecutionOptions{}).success);
}

TEST(JudgeSensedHold, AnArmThatDidNotRiseIsBlocked) {
  SensedHold hold = held_box();
  hold.tcp_rise = 0.02;
  EXPECT_EQ(judge_sensed_hold(hold, ExecutionOptions{}).reason, ExecutionOutcome::lift_blocked);
}

TEST(ApplyPreset, PaperIsSectionIVB3) {
  ExecutionOptions options;
  const std::vector<std::string> set = apply_preset(options, "paper", [](const std::string&) { return false; });
  EXPECT_EQ(options.preset, "paper");
  EXPECT_FALSE(options.plan_approach);
  EXPECT_FALSE(options.check_path_reachability);
  EXPECT_FALSE(options.align_pinch);
  EXPECT_FALSE(options.opposed_targets);
  EXPECT_FALSE(options.swap_thumb);
  EXPECT_EQ(options.max_roll, 0.0);
  EXPECT_DOUBLE_EQ(options.off_face_angle, static_cast<double>(EIGEN_PI));
  EXPECT_EQ(options.grasp_depth, 0.0);
  EXPECT_EQ(options.palm_shift, 0.0);
  EXPECT_FALSE(options.squeeze_thumb);
  EXPECT_FALSE(options.squeeze_fingers);
  EXPECT_FALSE(options.unload_before_release);
  EXPECT_FALSE(options.axial_squeeze);
  EXPECT_FALSE(options.reaim_pinch);
  EXPECT_FALSE(options.abort_on_approach_collision);
  EXPECT_GT(options.approach_stall_time, 0.0);
  EXPECT_NO_THROW(options.check());
  // Every option the preset sets is one the default preset has otherwise.
  const Json paper = options.to_json(), defaults = ExecutionOptions{}.to_json();
  for (const std::string& key : set) EXPECT_TRUE(paper.contains(key)) << key;
  for (const auto& [key, value] : defaults.items()) {
    if (key == "preset" || value == paper[key]) continue;
    EXPECT_NE(std::find(set.begin(), set.end(), key), set.end()) << key;
  }
}

TEST(ApplyPreset, AnExplicitOptionOverridesThePreset) {
  ExecutionOptions options;
  options.opposed_targets = true;
  apply_preset(options, "paper", [](const std::string& key) { return key == "opposed_targets"; });
  EXPECT_TRUE(options.opposed_targets);
  EXPECT_FALSE(options.align_pinch);
  ExecutionOptions defaults;
  EXPECT_TRUE(apply_preset(defaults, "default", [](const std::string&) { return false; }).empty());
  EXPECT_EQ(defaults.to_json(), ExecutionOptions{}.to_json());
  EXPECT_THROW(apply_preset(defaults, "fancy", [](const std::string&) { return false; }), InputError);
}

TEST(ExecuteGrasp, NoValidAffordanceIsAValidResult) {
  const BoxCase box;
  GraspSet none = box.grasps;
  for (Affordance& a : none.affordances) a.grasp.reset();
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, none, ExecutionOptions{});
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, ExecutionOutcome::no_valid_grasp);
  EXPECT_TRUE(result.attempts.empty());
  const Json json = result_to_json(result, ExecutionOptions{}, Json::object(), Json::object(), false);
  EXPECT_EQ(json["format"], "result");
  EXPECT_EQ(json["reason"], "no_valid_grasp");
  EXPECT_TRUE(json["affordance"].is_null());
}

TEST(ExecuteGrasp, ANamedInvalidAffordanceIsRefused) {
  const BoxCase box;
  auto invalid = std::find_if(box.grasps.affordances.begin(), box.grasps.affordances.end(),
                              [](const Affordance& a) { return !a.grasp; });
  ASSERT_NE(invalid, box.grasps.affordances.end());
  ExecutionOptions options;
  options.affordance = static_cast<int>(invalid - box.grasps.affordances.begin());
  EXPECT_THROW(execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options), InputError);
}

TEST(ExecuteGrasp, AGoalOutOfTheArmsReachIsUnreachable) {
  const BoxCase box;
  Grasp grasp = *box.grasps.affordances.front().grasp;
  for (Eigen::Vector3d* p : {&grasp.centre, &grasp.tcp_target, &grasp.thumb, &grasp.index, &grasp.middle})
    *p += Eigen::Vector3d(2.0, 0.0, 0.0);
  grasp.ring.reset();
  grasp.pinkie.reset();
  const Attempt a = execute_affordance(box.scene, box.robot, box.cloud, grasp, ExecutionOptions{});
  EXPECT_EQ(a.reason, ExecutionOutcome::unreachable);
  EXPECT_FALSE(a.planned);
}

// The grasps with a copy of the best one, moved by `offset` (its ring and
// pinkie dropped), put before it.
GraspSet with_a_moved_copy_of_the_best(const GraspSet& grasps, const Eigen::Vector3d& offset) {
  GraspSet set = grasps;
  Affordance moved = grasps.affordances.front();
  for (Eigen::Vector3d* p : {&moved.grasp->centre, &moved.grasp->tcp_target, &moved.grasp->thumb,
                             &moved.grasp->index, &moved.grasp->middle})
    *p += offset;
  moved.grasp->ring.reset();
  moved.grasp->pinkie.reset();
  set.affordances.insert(set.affordances.begin(), moved);
  return set;
}

// The box's grasps with an out-of-reach copy of its best affordance ranked
// first: the arm cannot reach it, which the robot knows before it moves.
GraspSet with_an_unreachable_best(const GraspSet& grasps) {
  return with_a_moved_copy_of_the_best(grasps, Eigen::Vector3d(2.0, 0.0, 0.0));
}

// skip_infeasible (default): the unreachable best is passed over before
// anything moves and listed as skipped; the executed best candidate is the
// next one, which lifts the box.
TEST(ExecuteGrasp, AnInfeasibleAffordanceIsPassedOverBeforeAnythingMoves) {
  seed_planner(1);
  const BoxCase box;
  const GraspSet grasps = with_an_unreachable_best(box.grasps);
  ASSERT_TRUE(grasps.affordances.front().grasp);
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, grasps, ExecutionOptions{});
  ASSERT_EQ(result.skipped.size(), 1u);
  EXPECT_EQ(result.skipped.front().rank, 0);
  EXPECT_EQ(result.skipped.front().reason, ExecutionOutcome::unreachable);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts.front().rank, 1);
  EXPECT_TRUE(result.attempts.front().simulated);
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  const Json json = result_to_json(result, ExecutionOptions{}, Json::object(), Json::object(), false);
  ASSERT_EQ(json["skipped"].size(), 1u);
  EXPECT_EQ(json["skipped"][0]["reason"], "unreachable");
}

// Without it (the paper's protocol) the unreachable best is the attempt, and
// the run fails; an explicitly named affordance is never passed over.
TEST(ExecuteGrasp, WithoutSkippingTheUnreachableBestIsTheAttempt) {
  const BoxCase box;
  const GraspSet grasps = with_an_unreachable_best(box.grasps);
  ExecutionOptions options;
  options.skip_infeasible = false;
  ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, grasps, options);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_TRUE(result.skipped.empty());
  EXPECT_EQ(result.attempts.front().rank, 0);
  EXPECT_FALSE(result.attempts.front().simulated);
  EXPECT_EQ(result.reason, ExecutionOutcome::unreachable);
  ExecutionOptions named;
  named.affordance = 0;
  result = execute_grasp(box.scene, box.robot, box.cloud, grasps, named);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_TRUE(result.skipped.empty());
  EXPECT_EQ(result.reason, ExecutionOutcome::unreachable);
}

// The preview (default 3): the best candidate, the box's best grasp moved 12
// cm sideways (reachable, collision-free), closes on air in the robot's
// model of the box (its triangulated cloud) as it would beside the box; the
// next one lifts the model, so it is the one executed, and it lifts the box.
// Without the preview the best candidate is the attempt and grips nothing.
TEST(ExecuteGrasp, ThePreviewExecutesFirstTheCandidateThatLiftsInTheRobotsModel) {
  const BoxCase box;
  const GraspSet grasps = with_a_moved_copy_of_the_best(box.grasps, Eigen::Vector3d(0.0, 0.12, 0.0));
  seed_planner(1);
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, grasps, ExecutionOptions{});
  ASSERT_EQ(result.previews.size(), 2u);
  EXPECT_EQ(result.previews[0].rank, 0);
  EXPECT_FALSE(result.previews[0].lifted);
  EXPECT_EQ(result.previews[1].rank, 1);
  EXPECT_TRUE(result.previews[1].lifted);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts.front().rank, 1);
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  const Json json = result_to_json(result, ExecutionOptions{}, Json::object(), Json::object(), false);
  ASSERT_EQ(json["previews"].size(), 2u);
  EXPECT_EQ(json["previews"][1]["lifted"], true);

  ExecutionOptions without;
  without.preview = 0;
  const ExecutionResult plain = execute_grasp(box.scene, box.robot, box.cloud, grasps, without);
  EXPECT_TRUE(plain.previews.empty());
  ASSERT_EQ(plain.attempts.size(), 1u);
  EXPECT_EQ(plain.attempts.front().rank, 0);
  EXPECT_FALSE(plain.success);
}

// Trials (ExecutionOptions::preview_trials): the candidate closing on air
// lifts in none of three, the box's best grasp in all three (a 2 mm shift
// of the model and another solver order change nothing for a box), which
// ends the preview.
TEST(ExecuteGrasp, ThePreviewCountsTheLiftsOfEachCandidatesTrials) {
  const BoxCase box;
  const GraspSet grasps = with_a_moved_copy_of_the_best(box.grasps, Eigen::Vector3d(0.0, 0.12, 0.0));
  ExecutionOptions options;
  options.preview_trials = 3;
  seed_planner(1);
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, grasps, options);
  ASSERT_EQ(result.previews.size(), 2u);
  EXPECT_EQ(result.previews[0].trials, 3);
  EXPECT_EQ(result.previews[0].lifts, 0);
  EXPECT_FALSE(result.previews[0].lifted);
  EXPECT_EQ(result.previews[1].trials, 3);
  EXPECT_EQ(result.previews[1].lifts, 3);
  EXPECT_TRUE(result.previews[1].lifted);
  EXPECT_EQ(result.previews[1].reason, "none");
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts.front().rank, 1);
  const Json json = result_to_json(result, options, Json::object(), Json::object(), false);
  EXPECT_EQ(json["previews"][0]["trials"], 3);
  EXPECT_EQ(json["previews"][0]["lifts"], 0);
  EXPECT_EQ(json["previews"][1]["lifts"], 3);
}

// The box's grasps executed with three preview trials whose model is
// shifted 10 cm after the first: a grasp of the box lifts in trial 0 only.
// preview_jobs: the trials simulated at once.
ExecutionResult execute_with_far_later_trials(const BoxCase& box, const GraspSet& grasps, int preview_jobs = 1) {
  ExecutionOptions options;
  options.preview_jobs = preview_jobs;
  options.preview_trials = 3;
  options.preview_offset = 0.1;
  seed_planner(1);
  return execute_grasp(box.scene, box.robot, box.cloud, grasps, options);
}

// A candidate that lifts in some trials only does not end the preview: with
// the model shifted 10 cm in the trials after the first, a grasp of the box
// closes on air there and lifts only in trial 0. The candidates: the box's
// best grasp moved 1 mm, the best grasp itself, the box's other grasp
// (infeasible, passed over). Both feasible ones are simulated, and the
// better-ranked, lifting as often as the other, is executed first.
TEST(ExecuteGrasp, ThePreviewPrefersTheBetterRankedAmongEqualLifts) {
  const BoxCase box;
  const ExecutionResult result = execute_with_far_later_trials(
      box, with_a_moved_copy_of_the_best(box.grasps, Eigen::Vector3d(0.0, 0.001, 0.0)));
  ASSERT_EQ(result.previews.size(), 2u);
  for (const ExecutionResult::Preview& preview : result.previews) {
    EXPECT_EQ(preview.trials, 3);
    EXPECT_EQ(preview.lifts, 1) << "rank " << preview.rank;
    EXPECT_FALSE(preview.lifted);
    EXPECT_NE(preview.reason, "none");
  }
  EXPECT_EQ(result.previews[0].rank, 0);
  EXPECT_EQ(result.previews[1].rank, 1);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts.front().rank, 0);
}

// A candidate's trials stop once they cannot change the choice: with the
// model shifted 10 cm in the trials after the first, the box's best grasp
// lifts in trial 0 only (1 of 3); the candidate behind it, the best grasp
// moved 12 cm sideways, closes on air in trial 0 and in trial 1, after which
// one trial left cannot give it more than 1 lift: it is not simulated a
// third time, and the best is executed.
TEST(ExecuteGrasp, ThePreviewStopsTheTrialsThatCannotChangeTheChoice) {
  const BoxCase box;
  GraspSet grasps = with_a_moved_copy_of_the_best(box.grasps, Eigen::Vector3d(0.0, 0.12, 0.0));
  std::swap(grasps.affordances[0], grasps.affordances[1]);
  const ExecutionResult result = execute_with_far_later_trials(box, grasps);
  ASSERT_GE(result.previews.size(), 2u);
  EXPECT_EQ(result.previews[0].rank, 0);
  EXPECT_EQ(result.previews[0].trials, 3);
  EXPECT_EQ(result.previews[0].lifts, 1);
  EXPECT_EQ(result.previews[1].rank, 1);
  EXPECT_EQ(result.previews[1].trials, 2);
  EXPECT_EQ(result.previews[1].lifts, 0);
  EXPECT_FALSE(result.previews[1].lifted);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts.front().rank, 0);
  const Json json = result_to_json(result, ExecutionOptions{}, Json::object(), Json::object(), false);
  EXPECT_EQ(json["previews"][1]["trials"], 2);
}

// The preview's trials simulated two or three at a time, in child
// processes, give the same result as one after the other: the same trials
// counted (the third trial of the second candidate, simulated at once with
// the others when three run at a time, is dropped as the rule drops it),
// the same lifts and reasons, the same candidate executed the same way.
TEST(ExecuteGrasp, ThePreviewIsTheSameForEveryNumberOfJobs) {
  const BoxCase box;
  GraspSet grasps = with_a_moved_copy_of_the_best(box.grasps, Eigen::Vector3d(0.0, 0.12, 0.0));
  std::swap(grasps.affordances[0], grasps.affordances[1]);
  const ExecutionResult one = execute_with_far_later_trials(box, grasps, 1);
  ASSERT_GE(one.previews.size(), 2u);
  ASSERT_EQ(one.previews[1].trials, 2);
  for (int jobs : {2, 3}) {
    const ExecutionResult many = execute_with_far_later_trials(box, grasps, jobs);
    ASSERT_EQ(many.previews.size(), one.previews.size()) << jobs << " jobs";
    for (std::size_t p = 0; p < one.previews.size(); ++p) {
      EXPECT_EQ(many.previews[p].rank, one.previews[p].rank) << jobs << " jobs, preview " << p;
      EXPECT_EQ(many.previews[p].trials, one.previews[p].trials) << jobs << " jobs, preview " << p;
      EXPECT_EQ(many.previews[p].lifts, one.previews[p].lifts) << jobs << " jobs, preview " << p;
      EXPECT_EQ(many.previews[p].lifted, one.previews[p].lifted) << jobs << " jobs, preview " << p;
      EXPECT_EQ(many.previews[p].reason, one.previews[p].reason) << jobs << " jobs, preview " << p;
    }
    ASSERT_EQ(many.attempts.size(), one.attempts.size());
    EXPECT_EQ(many.attempts.front().rank, one.attempts.front().rank);
    EXPECT_EQ(many.attempts.front().reason, one.attempts.front().reason);
    EXPECT_EQ(many.attempts.front().control_steps, one.attempts.front().control_steps);
    EXPECT_EQ(many.attempts.front().object_rise, one.attempts.front().object_rise) << "bit for bit";
  }
}

// end_when_dropped (the preview's simulations): on a nearly frictionless
// box the grasp drops it after the release; the attempt then ends as soon
// as no link has touched the box for end_when_dropped_after, with the
// verdict of the full lift, in fewer control steps. A grasp that holds runs
// its lift and hold to the end either way.
TEST(ExecuteGrasp, EndingWhenDroppedShortensASlipAndKeepsItsVerdict) {
  const BoxCase box;
  const Grasp& best = *box.grasps.affordances.front().grasp;
  Scene slippery = box.scene;
  slippery.physics.friction = 0.02;
  ExecutionOptions options;
  seed_planner(1);
  const Attempt full = execute_affordance(slippery, box.robot, box.cloud, best, options);
  options.end_when_dropped = true;
  seed_planner(1);
  const Attempt ended = execute_affordance(slippery, box.robot, box.cloud, best, options);
  ASSERT_EQ(full.reason, ExecutionOutcome::slipped) << full.detail;
  EXPECT_EQ(ended.reason, ExecutionOutcome::slipped) << ended.detail;
  EXPECT_FALSE(ended.success);
  // Simulated time, not the test's own: the control steps the lift ran.
  EXPECT_LT(ended.control_steps, full.control_steps);
  EXPECT_LT(ended.hold_time, full.hold_time);

  seed_planner(1);
  const Attempt held = execute_affordance(box.scene, box.robot, box.cloud, best, options);
  EXPECT_TRUE(held.success) << held.reason << ": " << held.detail;
  EXPECT_NEAR(held.hold_time, options.hold_time, 0.05);
}

// The preview's choice comes from the cloud and the robot's models alone:
// with the true box moved 30 cm out of the way the best grasp still lifts
// the model, and only the real attempt, which closes on air, differs.
TEST(ExecuteGrasp, ThePreviewSeesOnlyTheCloud) {
  const BoxCase box;
  const GraspSet& grasps = box.grasps;
  ExecutionOptions options;
  options.preview = 1;
  seed_planner(1);
  const ExecutionResult there = execute_grasp(box.scene, box.robot, box.cloud, grasps, options);
  Scene moved = box.scene;
  moved.object.position += Eigen::Vector3d(0.0, -0.3, 0.0);
  const ExecutionResult elsewhere = execute_grasp(moved, box.robot, box.cloud, grasps, options);
  ASSERT_EQ(there.previews.size(), 1u);
  ASSERT_EQ(elsewhere.previews.size(), 1u);
  EXPECT_EQ(there.previews[0].rank, elsewhere.previews[0].rank);
  EXPECT_EQ(there.previews[0].lifted, elsewhere.previews[0].lifted);
  EXPECT_EQ(there.previews[0].reason, elsewhere.previews[0].reason);
  EXPECT_TRUE(there.previews[0].lifted);
  EXPECT_TRUE(there.success) << there.reason << ": " << there.detail;
  EXPECT_FALSE(elsewhere.success);
  // The model: the scene's robot and time step, the object at the world
  // origin (the cloud's frame) with the assumed density and friction, not the
  // scene's.
  Scene slippery = box.scene;
  slippery.physics.friction = 0.1;
  const Scene model = model_scene(slippery, 700.0, 0.5);
  EXPECT_EQ(model.object.position, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(model.object.density, 700.0);
  EXPECT_FALSE(model.object.mass.has_value());
  EXPECT_DOUBLE_EQ(model.physics.friction, 0.5);
  EXPECT_EQ(model.physics.time_step, box.scene.physics.time_step);
}

TEST(ExecutionOptions, CheckNamesTheOption) {
  ExecutionOptions options;
  options.lift_ratio = 1.5;
  try {
    options.check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("option --lift-ratio: must be in (0, 1], got 1.5"), std::string::npos);
  }
}

// Compliant fingertips are off by default, recorded, and checked.
TEST(ExecutionOptions, FingertipStiffnessIsOffByDefaultAndChecked) {
  ExecutionOptions options;
  EXPECT_EQ(options.to_json().at("fingertip_stiffness"), 0.0);
  EXPECT_EQ(options.to_json().at("fingertip_damping"), 0.0);
  options.fingertip_stiffness = -1.0;
  try {
    options.check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("option --fingertip-stiffness: must be >= 0, got -1"), std::string::npos);
  }
}

}  // namespace
}  // namespace tg
