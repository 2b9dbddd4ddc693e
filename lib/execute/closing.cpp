// Closing the fingers and the squeeze of an attempt (AttemptController):
// from the close phase on, every command of the fingers comes from here.
#include <algorithm>
#include <cmath>
#include <optional>

#include "execute/attempt_controller.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "explore/sensor_normal.h"

namespace tg {

// Direct joint control: each used finger closes from where it is until its
// sensor touches, then is driven fully closed (squeezing with its joints'
// effort bound); a finger that closes fully without touching has missed.
bool AttemptController::close() {
  begin_phase("close");
  const Eigen::VectorXd q = sim_.joint_angles();
  std::vector<double> closure;
  touched_.assign(targets_.size(), false);
  off_face_.assign(targets_.size(), false);
  touch_anchor_.assign(targets_.size(), Eigen::Vector3d::Zero());
  for (const auto& [finger, target] : targets_) closure.push_back(finger_closure(robot_, q, finger));
  const long limit = steps_for(1.0 / options_.close_speed + 1.0);
  for (long i = 0; i < limit; ++i) {
    ControlCommand command;
    command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] =
        velocity(Rcp::tcp, tcp_hold_, options_.tcp_repulsive_range, options_.tcp_max_speed);
    command.palm_orientation_W = palm_hold_;
    bool done = true;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
      note_touch(t, tcp_hold_);
      if (!touched_[t]) closure[t] = std::min(1.0, closure[t] + options_.close_speed * dt());
      command_finger(command, t, tcp_hold_, Eigen::Vector3d::Zero(), closure[t]);
      done = done && (touched_[t] || off_face_[t] || closure[t] >= 1.0);
    }
    open_unused(command, false);
    step(command);
    if (done) break;
  }
  attempt_.fingers_in_contact_closed = used_fingers_touching();
  if (!thumb_and_opposing(attempt_.fingers_in_contact_closed)) {
    fail(ExecutionOutcome::contact_missing, "after closing, in contact: " +
                                                sensor_list(attempt_.fingers_in_contact_closed) +
                                                " (needed: the thumb and at least one opposing finger)");
    return false;
  }
  end_phase();
  return true;
}

// Marks targets_[t] as touched once its sensor touches, and keeps where its
// RCP was then, relative to the TCP's target (so that it rises with the lift).
void AttemptController::note_touch(std::size_t t, const Eigen::Vector3d& tcp_target) {
  if (touched_[t] || off_face_[t] || !sensor_touching(sim_, targets_[t].first)) return;
  if (targets_[t].first != Sensor::thumb && touch_is_off_face(targets_[t].first)) {
    off_face_[t] = true;
    attempt_.fingers_off_face.push_back(targets_[t].first);
    if (options_.reaim_pinch) {
      if (const std::optional<Eigen::Vector3d> axis = pinch_axis_of(targets_, off_face_)) pinch_axis_ = *axis;
    }
    return;
  }
  touched_[t] = true;
  touch_anchor_[t] = sim_.rcp_position_W(fingertip_rcp(targets_[t].first)) - (tcp_target - tcp_hold_);
}

// Whether an opposing finger touches the object away from its face: the
// object's normal where the sensor touches (the opposite of the sensor
// shape's outward normal there, what the tactile sensor knows of itself)
// is more than off_face_angle from the finger face's outward normal
// (from the thumb towards the fingers). A fingertip resting on the
// object's top instead of its side presses along the approach, not the
// pinch.
bool AttemptController::touch_is_off_face(Sensor finger) const {
  if (!(options_.off_face_angle < EIGEN_PI)) return false;
  const std::vector<Eigen::Isometry3d> X_WL = sim_.link_poses_W();
  for (const TactileContact& c : sim_.contacts()) {
    if (c.sensor != finger) continue;
    const std::optional<Eigen::Vector3d> n = sensor_surface_normal(robot_, X_WL, finger, c.p_W);
    const Eigen::Vector3d object_normal = -(n ? *n : c.pad_normal_W);
    if (object_normal.dot(towards_fingers_) >= std::cos(options_.off_face_angle)) return false;
  }
  return true;
}

// The velocity of targets_[t]'s RCP while squeezing: towards a point
// squeeze_overshoot along the pinch axis (pinch_axis_; the thumb towards the
// fingers' face, an opposing finger towards the thumb's face) past where
// the RCP touched (squeeze_from_touch; before its touch, and without it,
// past its target), moved with the TCP's target, plus the velocity
// `carry_W` of that target (the lift), so that the squeeze speed is not
// spent on following the hand. A blocked RCP presses with its actuator's
// force bound. to_aim: from the RCP to that point (to_squeeze_aim).
Eigen::Vector3d AttemptController::squeeze_velocity(const Eigen::Vector3d& to_aim,
                                                    const Eigen::Vector3d& carry_W) const {
  const double distance = to_aim.norm();
  return distance < 1e-9 ? carry_W : Eigen::Vector3d(carry_W + options_.squeeze_speed / distance * to_aim);
}

// +1 for the thumb (it squeezes towards the fingers), -1 for an opposing
// finger (towards the thumb).
double AttemptController::pinch_sign(std::size_t t) const {
  return targets_[t].first == Sensor::thumb ? 1.0 : -1.0;
}

// From targets_[t]'s RCP to its squeeze aim (see squeeze_velocity).
Eigen::Vector3d AttemptController::to_squeeze_aim(std::size_t t, const Eigen::Vector3d& tcp_target) const {
  const Eigen::Vector3d& base = options_.squeeze_from_touch && touched_[t] ? touch_anchor_[t] : targets_[t].second;
  const Eigen::Vector3d aim =
      base + pinch_sign(t) * options_.squeeze_overshoot * pinch_axis_ + (tcp_target - tcp_hold_);
  return aim - sim_.rcp_position_W(fingertip_rcp(targets_[t].first));
}

// The direction targets_[t]'s squeeze presses along (axial_squeeze): to its
// aim, or along the pinch direction once the RCP is at its aim.
Eigen::Vector3d AttemptController::squeeze_direction(std::size_t t, const Eigen::Vector3d& to_aim) const {
  return to_aim.norm() < 1e-9 ? Eigen::Vector3d(pinch_sign(t) * pinch_axis_) : Eigen::Vector3d(to_aim.normalized());
}

// The command of targets_[t] while closing and holding: the thumb is
// squeezed by its RCP actuator; an opposing finger that has touched is
// squeezed the same way (options.squeeze_fingers) or driven fully closed by
// its joints; one that has not touched yet is driven to `closure`.
void AttemptController::command_finger(ControlCommand& command, std::size_t t, const Eigen::Vector3d& tcp_target,
                                       const Eigen::Vector3d& carry_W, double closure) const {
  const Sensor finger = targets_[t].first;
  if (off_face_[t]) {
    command.finger_joint_targets[static_cast<int>(finger)] = finger_targets(robot_, finger, 0.0);
    return;
  }
  const bool squeezed = finger == Sensor::thumb ? options_.squeeze_thumb : touched_[t] && options_.squeeze_fingers;
  if (squeezed) {
    const int r = static_cast<int>(fingertip_rcp(finger));
    const Eigen::Vector3d to_aim = to_squeeze_aim(t, tcp_target);
    command.rcp_velocity_W[r] = squeeze_velocity(to_aim, carry_W);
    // Unset, the bound is the attempt's fingertip_max_force, squeeze_force.
    if (options_.balance_squeeze && finger != Sensor::thumb)
      command.rcp_max_force[r] = options_.squeeze_force / static_cast<double>(opposing_in_grasp());
    if (options_.axial_squeeze) {
      command.rcp_push_axis_W[r] = squeeze_direction(t, to_aim);
      if (options_.squeeze_cross_force > 0.0) command.rcp_cross_max_force[r] = options_.squeeze_cross_force;
    }
  } else {
    command.finger_joint_targets[static_cast<int>(finger)] =
        finger_targets(robot_, finger, touched_[t] ? 1.0 : closure);
  }
}

// Opposing fingers that share the squeeze: all but those off their face.
std::size_t AttemptController::opposing_in_grasp() const {
  std::size_t count = 0;
  for (std::size_t t = 0; t < targets_.size(); ++t)
    if (targets_[t].first != Sensor::thumb && !(t < off_face_.size() && off_face_[t])) ++count;
  return std::max<std::size_t>(1, count);
}

// carry_W: the velocity of tcp_target (the lift).
ControlCommand AttemptController::holding_command(const Eigen::Vector3d& tcp_target, const Eigen::Vector3d& carry_W) {
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = velocity(Rcp::tcp, tcp_target, 0.0, options_.tcp_max_speed);
  command.palm_orientation_W = palm_hold_;
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    note_touch(t, tcp_target);
    command_finger(command, t, tcp_target, carry_W, 1.0);
  }
  open_unused(command, false);
  return command;
}

}  // namespace tg
