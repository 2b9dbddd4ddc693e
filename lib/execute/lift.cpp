// The hold, release, lift and the two verdicts of an attempt
// (AttemptController): the ground truth's from the object's true motion,
// the robot's own from its sensors (execute/sensed_verdict.h).
#include <algorithm>
#include <sstream>

#include "execute/attempt_controller.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "execute/sensed_verdict.h"

namespace tg {

void AttemptController::hold_and_lift() {
  hold_before_release();
  sim_.release_fixture();
  const double object_z0 = sim_.object_pose_W().translation().z();
  const Eigen::Vector3d tcp0 = sim_.rcp_position_W(Rcp::tcp);
  lift_and_hold(tcp0);
  judge(object_z0, tcp0);
}

// The hold phase, fixture still on, and what the robot notes at its end.
void AttemptController::hold_before_release() {
  begin_phase("hold");
  // While the fixture holds the object, the hand may push it (the palm
  // pressed onto it by the grasp depth, fingers that touched beside their
  // targets): the fixture takes that push and, released, hands it to the
  // grasp, which then loses the object (the explored receiver: 12.5 N down
  // onto it at the release, falling within 2 control steps). With
  // unload_before_release the hand gives way to its own net push, as an
  // admittance on the wrist's force sensor, fingers moving along.
  Eigen::Vector3d hold_target = tcp_hold_;
  for (long i = 0, n = steps_for(options_.hold_before_release); i < n; ++i) {
    step(holding_command(hold_target, Eigen::Vector3d::Zero()));
    if (!options_.unload_before_release) continue;
    Eigen::Vector3d give = -options_.unload_gain * wrist_log_.back();
    if (give.norm() > options_.unload_max_speed) give *= options_.unload_max_speed / give.norm();
    hold_target += give * dt();
  }
  attempt_.hand_force_at_release_W = hand_force_W();
  attempt_.squeeze_axis_W = pinch_axis_;
  attempt_.contact_forces_at_release = link_contact_forces();
  attempt_.wrist_load_before_release_W = mean_wrist_load_W(options_.sensed_load_window);
  end_phase();
  const Eigen::VectorXd q = sim_.joint_angles();
  for (const auto& [finger, target] : targets_) attempt_.closure_at_release.push_back(finger_closure(robot_, q, finger));
  attempt_.contacts_at_release = static_cast<int>(sim_.robot_object_contacts().size());
}

// The lift phase from the TCP's position at the release tcp0, then the
// hold_lifted phase at the top.
void AttemptController::lift_and_hold(const Eigen::Vector3d& tcp0) {
  begin_phase("lift");
  attempt_.lift_commanded = options_.lift_height;
  double lifted = 0.0;
  while (lifted < options_.lift_height) {
    lifted = std::min(options_.lift_height, lifted + options_.lift_speed * dt());
    step(holding_command(tcp0 + Eigen::Vector3d(0.0, 0.0, lifted), Eigen::Vector3d(0.0, 0.0, options_.lift_speed)));
    if (object_dropped()) {
      end_phase();
      return;
    }
  }
  end_phase();
  begin_phase("hold_lifted");
  const Eigen::Vector3d top = tcp0 + Eigen::Vector3d(0.0, 0.0, options_.lift_height);
  const long hold_steps = steps_for(options_.hold_time);
  long held = 0;
  while (held < hold_steps) {
    step(holding_command(top, Eigen::Vector3d::Zero()));
    ++held;
    if (object_dropped()) break;
  }
  end_phase();
  attempt_.hold_time = held * dt();
}

// With ExecutionOptions::end_when_dropped: whether the robot has touched
// the object with none of its links for end_when_dropped_after. The hand
// only rises or stays while the object falls or lies on the table, so
// the grasp cannot close on it again, and the rest of the lift would only
// confirm the slip.
bool AttemptController::object_dropped() {
  if (!options_.end_when_dropped) return false;
  untouched_steps_ = sim_.robot_object_contacts().empty() ? untouched_steps_ + 1 : 0;
  return untouched_steps_ >= steps_for(options_.end_when_dropped_after);
}

// Both verdicts at the end of the lifted hold; object_z0 and tcp0 were
// taken at the release.
void AttemptController::judge(double object_z0, const Eigen::Vector3d& tcp0) {
  attempt_.object_rise = sim_.object_pose_W().translation().z() - object_z0;
  attempt_.tcp_rise = sim_.rcp_position_W(Rcp::tcp).z() - tcp0.z();
  attempt_.fingers_in_contact = used_fingers_touching();
  const bool risen = attempt_.object_rise >= options_.lift_ratio * options_.lift_height;
  const bool held = thumb_and_opposing(attempt_.fingers_in_contact);
  std::ostringstream detail;
  detail << "object rose " << attempt_.object_rise << " m of a " << options_.lift_height << " m lift; in contact: "
         << sensor_list(attempt_.fingers_in_contact);
  attempt_.detail = detail.str();
  attempt_.success = risen && held;
  attempt_.reason = attempt_.success ? ExecutionOutcome::none : ExecutionOutcome::slipped;
  attempt_.wrist_load_lifted_W = mean_wrist_load_W(options_.sensed_load_window);
  SensedHold sensed;
  sensed.fingers_in_contact = attempt_.fingers_in_contact;
  sensed.tcp_rise = attempt_.tcp_rise;
  sensed.lift_commanded = options_.lift_height;
  sensed.load_before_release_z = attempt_.wrist_load_before_release_W.z();
  sensed.load_lifted_z = attempt_.wrist_load_lifted_W.z();
  const SensedVerdict verdict = judge_sensed_hold(sensed, options_);
  attempt_.sensed_success = verdict.success;
  attempt_.sensed_reason = verdict.reason;
  attempt_.sensed_detail = verdict.detail;
}

}  // namespace tg
