#pragma once
// How an execution attempt ended: one enum for the ground-truth `reason` and
// for the robot's own `sensed_reason` of a result (docs/formats/result.md),
// and one table that spells each as the result document writes it (the model
// is OMPL's PlannerStatus: an enum and its name).
//
// The ground-truth reasons (`reason`, "none" on success; every one but
// `slipped` is known to the robot and is also its `sensed_reason`):
//   no_valid_grasp         the grasps file has no valid affordance (a valid
//                          result, not an error)
//   unreachable            no IK solution for the TCP pose within the joint
//                          limits, at the goal or along the path
//   goal_in_collision      the TCP pose puts the open hand into the cloud
//                          (or inside it, by the cloud's normals)
//   start_in_collision     the hand's start pose already touches the cloud
//   no_path                OMPL found no exact path within the time bound
//   collision_on_approach  a tactile sensor felt the object while following
//                          the path (the cloud missed a part); contacts of
//                          links without a sensor are not felt
//   approach_blocked       the TCP's virtual actuator saturated on the path:
//                          the TCP moved at less than approach_stall_ratio of
//                          its commanded speed for approach_stall_time (an
//                          unfelt contact of the arm, a joint at its limit)
//   approach_timeout       the TCP did not reach the goal in time
//   contact_missing        the thumb and at least one opposing finger did not
//                          both touch after closing
//   slipped                (ground truth) after the lift and hold the object
//                          had not risen with the hand (< lift_ratio of the
//                          lift) or the thumb and every opposing finger had
//                          lost contact
//
// The sensed reasons of the lift (`sensed_reason`, judge_sensed_hold):
//   lift_blocked           the TCP rose less than half the commanded lift
//   contact_lost           the thumb, or every opposing finger, no longer
//                          feels the object at the end of the hold
//   no_load                the modelled wrist force sensor does not carry a
//                          load: its vertical reading after the lift is
//                          below sensed_min_load. (Not its change from
//                          before the release: the fixture takes the hand's
//                          push until then, 7.4 N up on the box, 12.7 N
//                          down on the explored receiver.)

#include <iosfwd>

namespace tg {

enum class ExecutionOutcome {
  none,  // success
  no_valid_grasp,
  unreachable,
  goal_in_collision,
  start_in_collision,
  no_path,
  collision_on_approach,
  approach_blocked,
  approach_timeout,
  contact_missing,
  slipped,
  lift_blocked,
  contact_lost,
  no_load,
};
constexpr int kExecutionOutcomeCount = static_cast<int>(ExecutionOutcome::no_load) + 1;

// The outcome's word in the result document: "none", "no_valid_grasp", ...
const char* execution_outcome_name(ExecutionOutcome outcome);
// Writes execution_outcome_name (for messages and test failures).
std::ostream& operator<<(std::ostream& out, ExecutionOutcome outcome);

}  // namespace tg
