#include "execute/grasp_execution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/random.h"
#include "execute/hand_model.h"
#include "explore/potential_field.h"
#include "explore/sensor_normal.h"

namespace tg {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

const Sensor kOpposing[] = {Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie};

// Fingertip targets of the grasp; ring and pinkie only when the grasp uses them.
std::vector<std::pair<Sensor, Eigen::Vector3d>> finger_targets_of(const Grasp& grasp) {
  std::vector<std::pair<Sensor, Eigen::Vector3d>> targets{
      {Sensor::thumb, grasp.thumb}, {Sensor::index, grasp.index}, {Sensor::middle, grasp.middle}};
  if (grasp.ring) targets.emplace_back(Sensor::ring, *grasp.ring);
  if (grasp.pinkie) targets.emplace_back(Sensor::pinkie, *grasp.pinkie);
  return targets;
}

// A sensor felt the object during the last control step (a sensed contact;
// the physics' own contact state is ground truth and is not asked).
bool touching(const Simulation& sim, Sensor sensor) {
  for (const TactileContact& c : sim.contacts())
    if (c.sensor == sensor) return true;
  return false;
}

// How far a finger is closed: the mean over its joints of (q - open) / (closed - open), in [0, 1].
double closure_of(const RobotModel& robot, const Eigen::VectorXd& q, Sensor finger) {
  const RobotFinger& f = robot.finger(finger);
  double sum = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < f.dofs.size(); ++j) {
    const double span = f.closed_angles[j] - f.open_angles[j];
    if (std::abs(span) < 1e-9) continue;
    sum += (q[f.dofs[j]] - f.open_angles[j]) / span;
    ++n;
  }
  return n == 0 ? 0.0 : std::clamp(sum / n, 0.0, 1.0);
}

std::string sensor_list(const std::vector<Sensor>& sensors) {
  std::string s;
  for (Sensor sensor : sensors) s += (s.empty() ? "" : ", ") + std::string(sensor_name(sensor));
  return s.empty() ? "none" : s;
}

// The attractive source of one RCP: a one-source field whose source is
// moved (deleted and re-added) when the target moves.
class AttractiveSource {
 public:
  explicit AttractiveSource(const PotentialFieldOptions& options) : field_(options) {}
  Eigen::Vector3d force(const Eigen::Vector3d& target_W, const Eigen::Vector3d& p_W) {
    if (id_ < 0 || !(field_.source(id_).p_W == target_W)) {
      if (id_ >= 0) field_.remove(id_);
      id_ = field_.add(SourceOrigin::estimate, target_W);
    }
    return field_.force(p_W, FieldQuery{});
  }

 private:
  PotentialField field_;
  int id_ = -1;
};

// Everything one simulated attempt needs, stepped one control step at a time.
class Controller {
 public:
  Controller(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud, const Grasp& grasp,
             const ExecutionOptions& options, Attempt& attempt)
      : robot_(robot),
        grasp_(grasp),
        options_(options),
        attempt_(attempt),
        sim_(scene, robot, simulation_options(options)),
        steps_per_control_step_(scene.physics.steps_per_control_step),
        towards_fingers_((fingers_centre(grasp) - grasp.thumb).normalized()),
        field_options_(field_options(options)),
        repulsive_(field_options_),
        wrist_noise_(scene.seed) {
    for (const int l : hand_links(robot)) {
      if (static_cast<std::size_t>(l) >= is_hand_link_.size()) is_hand_link_.resize(l + 1, false);
      is_hand_link_[l] = true;
    }
    for (int r = 0; r < kRcpCount; ++r) attractive_.emplace_back(field_options_);
    targets_ = finger_targets_of(grasp);
    for (const auto& [finger, target] : targets_) attempt_.fingers_used.push_back(finger);
    // Shared repulsive sources at the contacts, except in the target faces'
    // planes (the paper deletes those so the fingers may reach the faces).
    const Eigen::Vector3d n = grasp.plane_normal.normalized();
    const Eigen::Vector3d finger_face = fingers_centre(grasp);
    for (const Eigen::Vector3d& p : cloud.positions) {
      if (std::abs((p - grasp.thumb).dot(n)) < options.target_plane_tolerance) continue;
      if (std::abs((p - finger_face).dot(n)) < options.target_plane_tolerance) continue;
      repulsive_.add(SourceOrigin::contact, p);
    }
  }

  // Runs the phases; fills attempt.success / reason.
  void run(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal) {
    if (!approach(path, X_WH_goal)) return;
    preshape(X_WH_goal);
    if (!close()) return;
    hold_and_lift();
  }

 private:
  static SimulationOptions simulation_options(const ExecutionOptions& execution) {
    SimulationOptions options;
    options.object_mode = ObjectMode::fixture;
    options.fingertip_max_force = execution.squeeze_force;
    options.fingertip_contact_stiffness = execution.fingertip_stiffness;
    options.fingertip_contact_damping = execution.fingertip_damping;
    return options;
  }
  static PotentialFieldOptions field_options(const ExecutionOptions& options) {
    PotentialFieldOptions f;
    f.attractive_gain = options.control_gain;
    f.attractive_softening = options.control_softening;
    f.repulsive_cell_size = std::max(options.tcp_repulsive_range, options.fingertip_repulsive_range);
    return f;
  }

  double dt() const { return sim_.control_period(); }
  long steps_for(double seconds) const { return std::max(1L, static_cast<long>(std::ceil(seconds / dt() - 1e-9))); }

  Eigen::Vector3d velocity(Rcp rcp, const Eigen::Vector3d& target_W, double range, double max_speed) {
    const Eigen::Vector3d p = sim_.rcp_position_W(rcp);
    Eigen::Vector3d force = attractive_[static_cast<int>(rcp)].force(target_W, p);
    if (range > 0.0) force += repulsive_.force(p, FieldQuery{options_.repulsive_gain, range, false});
    return bounded_velocity(force, max_speed, options_.saturation_force);
  }

  void open_unused(ControlCommand& command, bool all) {
    for (int f = 0; f < kFingerCount; ++f) {
      const Sensor finger = static_cast<Sensor>(f);
      const bool used = std::find(attempt_.fingers_used.begin(), attempt_.fingers_used.end(), finger) !=
                        attempt_.fingers_used.end();
      if (all || !used) command.finger_joint_targets[f] = finger_targets(robot_, finger, 0.0);
    }
  }

  void step(const ControlCommand& command) {
    sim_.step_control(command);
    wrist_log_.push_back(wrist_load_W());
    if (options_.control_step_observer) options_.control_step_observer(sim_);
    if (options_.record_trajectory) {
      const Eigen::Isometry3d X_WO = sim_.object_pose_W();
      TrajectorySample sample{sim_.control_step_index(), sim_.time(), X_WO.translation(),
                              Eigen::Quaterniond(X_WO.linear()), sim_.rcp_position_W(Rcp::tcp)};
      sample.hand_force_W = hand_force_W();
      sample.contacts = static_cast<int>(sim_.robot_object_contacts().size());
      for (int s = 0; s < kSensorCount; ++s)
        if (touching(sim_, static_cast<Sensor>(s))) sample.touching |= 1 << s;
      attempt_.trajectory.push_back(sample);
    }
  }

  // Mean force the robot exerted on the object over the last control step
  // (world, N): what a force-torque sensor in the wrist measures of the
  // hand's push (the squeeze's internal forces cancel in the sum).
  Eigen::Vector3d hand_force_W() const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const RobotObjectContact& c : sim_.robot_object_contacts()) sum += c.force_on_object_W;
    return sum / static_cast<double>(steps_per_control_step_);
  }

  // The modelled wrist force sensor's reading of the last control step: the
  // mean force the hand's links exerted on the object (what the hand
  // carries; links of the arm are not behind the wrist), plus the sensor's
  // noise (ExecutionOptions::wrist_force_noise).
  Eigen::Vector3d wrist_load_W() {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const RobotObjectContact& c : sim_.robot_object_contacts())
      if (c.link >= 0 && static_cast<std::size_t>(c.link) < is_hand_link_.size() && is_hand_link_[c.link])
        sum += c.force_on_object_W;
    Eigen::Vector3d load = sum / static_cast<double>(steps_per_control_step_);
    if (options_.wrist_force_noise > 0.0)
      for (int axis = 0; axis < 3; ++axis) load[axis] += options_.wrist_force_noise * wrist_noise_.normal();
    return load;
  }

  // Mean wrist reading over the last `seconds` of control steps.
  Eigen::Vector3d mean_wrist_load_W(double seconds) const {
    const std::size_t n = std::min<std::size_t>(wrist_log_.size(), static_cast<std::size_t>(steps_for(seconds)));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = wrist_log_.size() - n; i < wrist_log_.size(); ++i) sum += wrist_log_[i];
    return n == 0 ? sum : Eigen::Vector3d(sum / static_cast<double>(n));
  }

  void begin_phase(const std::string& name) { attempt_.phases.push_back(PhaseSpan{name, sim_.control_step_index() + 1, 0}); }
  void end_phase() { attempt_.phases.back().last_step = sim_.control_step_index(); }

  void fail(const std::string& reason, const std::string& detail) {
    end_phase();
    attempt_.success = false;
    attempt_.reason = reason;
    attempt_.detail = detail;
    // Every failure before the lift is the robot's own observation.
    attempt_.sensed_success = false;
    attempt_.sensed_reason = reason;
    attempt_.sensed_detail = detail;
  }

  // The TCP follows an attractive source that moves along the path, fingers
  // held open, the palm turned as the path says.
  bool approach(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal) {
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
        fail("collision_on_approach", detail.str());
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
        fail("approach_blocked", detail.str());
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
    fail("approach_timeout", detail.str());
    return false;
  }

  // The palm normal towards the grasp centre, seen from the hand's pinch point.
  Eigen::Quaterniond palm_towards_centre() const {
    const Eigen::Vector3d p = sim_.rcp_position_W(Rcp::tcp) + attempt_.goal_W.linear() * attempt_.pinch_offset_H;
    const Eigen::Vector3d fingers = fingers_centre(grasp_) - grasp_.thumb;
    return Eigen::Quaterniond(
        tcp_rotation(robot_.palm_normal_in_tcp(), (grasp_.centre - p).normalized(), fingers, attempt_.pinch_direction_H));
  }

  // Near the goal: the fingertip RCPs in use move to their targets, the
  // unused fingers stay open, the palm normal points at the grasp centre.
  void preshape(const Eigen::Isometry3d& X_WH_goal) {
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
        all_there = all_there && (there || touching(sim_, finger));
      }
      open_unused(command, false);
      step(command);
      if (all_there) break;
    }
    palm_hold_ = palm_towards_centre();
    end_phase();
  }

  // Direct joint control: each used finger closes from where it is until its
  // sensor touches, then is driven fully closed (squeezing with its joints'
  // effort bound); a finger that closes fully without touching has missed.
  bool close() {
    begin_phase("close");
    const Eigen::VectorXd q = sim_.joint_angles();
    std::vector<double> closure;
    touched_.assign(targets_.size(), false);
    off_face_.assign(targets_.size(), false);
    touch_anchor_.assign(targets_.size(), Eigen::Vector3d::Zero());
    for (const auto& [finger, target] : targets_) closure.push_back(closure_of(robot_, q, finger));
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
    attempt_.fingers_in_contact_closed.clear();
    for (std::size_t t = 0; t < targets_.size(); ++t)
      if (touching(sim_, targets_[t].first)) attempt_.fingers_in_contact_closed.push_back(targets_[t].first);
    if (!thumb_and_opposing(attempt_.fingers_in_contact_closed)) {
      fail("contact_missing", "after closing, in contact: " + sensor_list(attempt_.fingers_in_contact_closed) +
                                  " (needed: the thumb and at least one opposing finger)");
      return false;
    }
    end_phase();
    return true;
  }

  // Marks targets_[t] as touched once its sensor touches, and keeps where its
  // RCP was then, relative to the TCP's target (so that it rises with the lift).
  void note_touch(std::size_t t, const Eigen::Vector3d& tcp_target) {
    if (touched_[t] || off_face_[t] || !touching(sim_, targets_[t].first)) return;
    if (targets_[t].first != Sensor::thumb && touch_is_off_face(targets_[t].first)) {
      off_face_[t] = true;
      attempt_.fingers_off_face.push_back(targets_[t].first);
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
  bool touch_is_off_face(Sensor finger) const {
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

  static bool thumb_and_opposing(const std::vector<Sensor>& in_contact) {
    const auto has = [&](Sensor s) { return std::find(in_contact.begin(), in_contact.end(), s) != in_contact.end(); };
    return has(Sensor::thumb) && std::any_of(std::begin(kOpposing), std::end(kOpposing), has);
  }

  // The velocity of targets_[t]'s RCP while squeezing: towards a point
  // squeeze_overshoot along the pinch direction (the thumb towards the
  // fingers' face, an opposing finger towards the thumb's face) past where
  // the RCP touched (squeeze_from_touch; before its touch, and without it,
  // past its target), moved with the TCP's target, plus the velocity
  // `carry_W` of that target (the lift), so that the squeeze speed is not
  // spent on following the hand. A blocked RCP presses with its actuator's
  // force bound.
  Eigen::Vector3d squeeze_velocity(std::size_t t, const Eigen::Vector3d& tcp_target,
                                   const Eigen::Vector3d& carry_W) const {
    const Sensor finger = targets_[t].first;
    const double sign = finger == Sensor::thumb ? 1.0 : -1.0;
    const Eigen::Vector3d& base = options_.squeeze_from_touch && touched_[t] ? touch_anchor_[t] : targets_[t].second;
    const Eigen::Vector3d aim = base + sign * options_.squeeze_overshoot * towards_fingers_ + (tcp_target - tcp_hold_);
    const Eigen::Vector3d to_aim = aim - sim_.rcp_position_W(fingertip_rcp(finger));
    const double distance = to_aim.norm();
    return distance < 1e-9 ? carry_W : Eigen::Vector3d(carry_W + options_.squeeze_speed / distance * to_aim);
  }

  // The command of targets_[t] while closing and holding: the thumb is
  // squeezed by its RCP actuator; an opposing finger that has touched is
  // squeezed the same way (options.squeeze_fingers) or driven fully closed by
  // its joints; one that has not touched yet is driven to `closure`.
  void command_finger(ControlCommand& command, std::size_t t, const Eigen::Vector3d& tcp_target,
                      const Eigen::Vector3d& carry_W, double closure) const {
    const Sensor finger = targets_[t].first;
    if (off_face_[t]) {
      command.finger_joint_targets[static_cast<int>(finger)] = finger_targets(robot_, finger, 0.0);
      return;
    }
    const bool squeezed = finger == Sensor::thumb ? options_.squeeze_thumb : touched_[t] && options_.squeeze_fingers;
    if (squeezed) {
      const Rcp rcp = fingertip_rcp(finger);
      command.rcp_velocity_W[static_cast<int>(rcp)] = squeeze_velocity(t, tcp_target, carry_W);
      if (options_.balance_squeeze && finger != Sensor::thumb)
        command.rcp_max_force[static_cast<int>(rcp)] = options_.squeeze_force / static_cast<double>(opposing_in_grasp());
    } else {
      command.finger_joint_targets[static_cast<int>(finger)] =
          finger_targets(robot_, finger, touched_[t] ? 1.0 : closure);
    }
  }

  // Opposing fingers that share the squeeze: all but those off their face.
  std::size_t opposing_in_grasp() const {
    std::size_t count = 0;
    for (std::size_t t = 0; t < targets_.size(); ++t)
      if (targets_[t].first != Sensor::thumb && !(t < off_face_.size() && off_face_[t])) ++count;
    return std::max<std::size_t>(1, count);
  }

  // carry_W: the velocity of tcp_target (the lift).
  ControlCommand holding_command(const Eigen::Vector3d& tcp_target, const Eigen::Vector3d& carry_W) {
    ControlCommand command;
    command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] =
        velocity(Rcp::tcp, tcp_target, 0.0, options_.tcp_max_speed);
    command.palm_orientation_W = palm_hold_;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
      note_touch(t, tcp_target);
      command_finger(command, t, tcp_target, carry_W, 1.0);
    }
    open_unused(command, false);
    return command;
  }

  // Hold, release the virtual fixture, lift, hold lifted, judge.
  void hold_and_lift() {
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
    attempt_.wrist_load_before_release_W = mean_wrist_load_W(options_.sensed_load_window);
    end_phase();
    const Eigen::VectorXd q = sim_.joint_angles();
    for (const auto& [finger, target] : targets_) attempt_.closure_at_release.push_back(closure_of(robot_, q, finger));
    attempt_.contacts_at_release = static_cast<int>(sim_.robot_object_contacts().size());
    sim_.release_fixture();
    const double object_z0 = sim_.object_pose_W().translation().z();
    const Eigen::Vector3d tcp0 = sim_.rcp_position_W(Rcp::tcp);
    begin_phase("lift");
    attempt_.lift_commanded = options_.lift_height;
    double lifted = 0.0;
    while (lifted < options_.lift_height) {
      lifted = std::min(options_.lift_height, lifted + options_.lift_speed * dt());
      step(holding_command(tcp0 + Eigen::Vector3d(0.0, 0.0, lifted), Eigen::Vector3d(0.0, 0.0, options_.lift_speed)));
    }
    end_phase();
    begin_phase("hold_lifted");
    const Eigen::Vector3d top = tcp0 + Eigen::Vector3d(0.0, 0.0, options_.lift_height);
    const long hold_steps = steps_for(options_.hold_time);
    for (long i = 0; i < hold_steps; ++i) step(holding_command(top, Eigen::Vector3d::Zero()));
    end_phase();
    attempt_.hold_time = hold_steps * dt();
    attempt_.object_rise = sim_.object_pose_W().translation().z() - object_z0;
    attempt_.tcp_rise = sim_.rcp_position_W(Rcp::tcp).z() - tcp0.z();
    attempt_.fingers_in_contact.clear();
    for (const auto& [finger, target] : targets_)
      if (touching(sim_, finger)) attempt_.fingers_in_contact.push_back(finger);
    const bool risen = attempt_.object_rise >= options_.lift_ratio * options_.lift_height;
    const bool held = thumb_and_opposing(attempt_.fingers_in_contact);
    std::ostringstream detail;
    detail << "object rose " << attempt_.object_rise << " m of a " << options_.lift_height << " m lift; in contact: "
           << sensor_list(attempt_.fingers_in_contact);
    attempt_.detail = detail.str();
    attempt_.success = risen && held;
    attempt_.reason = attempt_.success ? "none" : "slipped";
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

 public:
  void finish() {
    attempt_.control_steps = sim_.control_step_index();
    attempt_.simulated_time = sim_.time();
  }

 private:
  const RobotModel& robot_;
  const Grasp& grasp_;
  const ExecutionOptions& options_;
  Attempt& attempt_;
  Simulation sim_;
  int steps_per_control_step_ = 10;  // physics steps per control step (the scene's)
  // Unit direction from the thumb target to the fingers' centre: the pinch
  // direction, and the finger face's outward normal.
  Eigen::Vector3d towards_fingers_;
  PotentialFieldOptions field_options_;
  PotentialField repulsive_;
  std::vector<AttractiveSource> attractive_;
  Random wrist_noise_;                  // the wrist force sensor's noise
  std::vector<bool> is_hand_link_;      // per link: behind the wrist sensor
  std::vector<Eigen::Vector3d> wrist_log_;  // wrist reading per control step
  std::vector<std::pair<Sensor, Eigen::Vector3d>> targets_;
  std::vector<bool> touched_;  // per targets_ entry: its sensor has touched since `close` began
  std::vector<bool> off_face_;  // per targets_ entry: it touched off its face, and is opened (off_face_angle)
  std::vector<Eigen::Vector3d> touch_anchor_;  // per targets_ entry: its RCP at the touch, relative to the TCP target
  Eigen::Quaterniond palm_hold_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d tcp_hold_ = Eigen::Vector3d::Zero();
};

std::string plan_reason(PlanStatus status) {
  switch (status) {
    case PlanStatus::start_invalid: return "start_in_collision";
    case PlanStatus::goal_invalid: return "goal_in_collision";
    default: return "no_path";
  }
}

}  // namespace

SensedVerdict judge_sensed_hold(const SensedHold& hold, const ExecutionOptions& options) {
  const auto has = [&](Sensor s) {
    return std::find(hold.fingers_in_contact.begin(), hold.fingers_in_contact.end(), s) != hold.fingers_in_contact.end();
  };
  std::ostringstream detail;
  detail << "TCP rose " << hold.tcp_rise << " m of a " << hold.lift_commanded << " m lift; wrist load "
         << hold.load_lifted_z << " N up (" << hold.load_before_release_z << " N before the release); feeling the object: "
         << sensor_list(hold.fingers_in_contact);
  SensedVerdict verdict;
  verdict.detail = detail.str();
  if (hold.tcp_rise < 0.5 * hold.lift_commanded) {
    verdict.reason = "lift_blocked";
  } else if (!has(Sensor::thumb) || !std::any_of(std::begin(kOpposing), std::end(kOpposing), has)) {
    verdict.reason = "contact_lost";
  } else if (hold.load_lifted_z < options.sensed_min_load) {
    verdict.reason = "no_load";
  }
  verdict.success = verdict.reason == "none";
  return verdict;
}

namespace {

// One goal of an affordance: which face gets the thumb, and which hand
// direction is turned onto the grasp's thumb-to-fingers line.
struct GoalVariant {
  bool thumb_swapped = false;
  bool pinch_turned = false;
  Eigen::Vector3d offset_H = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_H = Eigen::Vector3d::UnitX();
  double roll = 0.0;  // rad, direction_H turned by this about the palm normal
};

// How far a goal variant got before the simulation.
enum class GoalStage { goal_unreachable = 0, not_planned = 1, path_unreachable = 2, ready = 3 };

// The goal of one variant: IK at the goal, the approach plan, IK along the
// path. Fills the attempt's goal, reachability, plan, reason and timings.
GoalStage prepare_goal(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                       const CloudCollisionChecker& checker, const Grasp& grasp, const GoalVariant& variant,
                       const ExecutionOptions& options, Attempt& attempt) {
  auto clock = Clock::now();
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
  TcpTarget target;
  target.p_W = X_WH_goal.translation();
  target.palm_normal_W = X_WH_goal.linear() * robot.palm_normal_in_tcp().normalized();
  target.finger_direction_W = X_WH_goal.linear().col(0);
  const IkResult goal_ik = solve_tcp_ik(robot, X_WB, target, q0, options.ik);
  attempt.goal_reach = ReachCheck{goal_ik.reached, goal_ik.position_error, goal_ik.angle_error};
  attempt.ik_time += seconds_since(clock);
  if (!goal_ik.reached) {
    std::ostringstream detail;
    detail << "no IK solution for the TCP goal within the joint limits (best: " << goal_ik.position_error << " m, "
           << goal_ik.angle_error << " rad off)";
    attempt.reason = "unreachable";
    attempt.detail = detail.str();
    return GoalStage::goal_unreachable;
  }

  // The approach against the cloud, hand open; without planning (the
  // paper) the TCP's source runs straight from the start to the goal and
  // the potential field's repulsive sources alone keep the hand off the cloud.
  clock = Clock::now();
  const Eigen::Isometry3d X_WH_start = tcp_pose(robot, link_poses(robot, X_WB, q0));
  if (!options.plan_approach) {
    attempt.plan = PlanResult{};
    attempt.plan.status = PlanStatus::solved;
    attempt.plan.path = {X_WH_start, X_WH_goal};
  } else {
    attempt.plan = plan_approach(checker, X_WH_start, X_WH_goal, options.planner);
    attempt.planned = true;
  }
  attempt.planning_time += seconds_since(clock);
  if (attempt.plan.status != PlanStatus::solved) {
    attempt.reason = plan_reason(attempt.plan.status);
    attempt.detail = std::string("planner: ") + plan_status_name(attempt.plan.status) + " (" +
                     attempt.plan.statistics.ompl_status + ")";
    return GoalStage::not_planned;
  }

  // The arm along the path, warm-started waypoint by waypoint.
  if (options.check_path_reachability) {
    clock = Clock::now();
    const auto waypoints = interpolate_path(attempt.plan.path, options.path_reachability_step, 1e-9);
    Eigen::VectorXd q = q0;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
      TcpTarget t;
      t.p_W = waypoints[i].translation();
      t.palm_normal_W = waypoints[i].linear() * robot.palm_normal_in_tcp().normalized();
      t.finger_direction_W = waypoints[i].linear().col(0);
      const IkResult ik = solve_tcp_ik(robot, X_WB, t, q, options.ik);
      ++attempt.path_reach_checked;
      if (!ik.reached) {
        attempt.path_reach_failed = static_cast<int>(i);
        break;
      }
      q = ik.q;
    }
    attempt.ik_time += seconds_since(clock);
    if (attempt.path_reach_failed >= 0) {
      attempt.reason = "unreachable";
      attempt.detail = "no IK solution at path waypoint " + std::to_string(attempt.path_reach_failed) + " of " +
                       std::to_string(waypoints.size());
      return GoalStage::path_unreachable;
    }
  }
  return GoalStage::ready;
}

}  // namespace

Attempt execute_affordance(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                           const Grasp& planned, const ExecutionOptions& options) {
  options.check();
  const Grasp grasp = options.opposed_targets ? opposed_targets(planned) : planned;
  const Eigen::Isometry3d X_WB = base_pose(scene.robot.base_position, scene.robot.base_yaw);
  const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
  // The goal variants, in the order tried. With align_pinch the hand's own
  // pinch (offset and direction) on the grasp; when the arm cannot reach that
  // orientation, the paper's (TCP x axis on the thumb-to-fingers line),
  // which is reachable more often (the pinch direction is turned 28 degrees
  // about the palm normal against it), with the pinch offset only. With
  // swap_thumb the same with the thumb on the other face.
  double pinch_closure = 0.0;
  std::vector<GoalVariant> variants;
  if (options.align_pinch) {
    pinch_closure = options.pinch_closure >= 0.0
                        ? options.pinch_closure
                        : closure_for_width(robot, q0, grasp_width(grasp) + options.pinch_width_margin);
    const HandPinch pinch = hand_pinch(robot, q0, pinch_closure);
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

  auto clock = Clock::now();
  const CloudCollisionChecker checker(cloud, hand_collision_model(robot, q0), options.collision);
  const double checker_time = seconds_since(clock);
  const Grasp swapped_grasp = thumb_swapped(grasp);
  std::optional<Attempt> best;
  GoalStage best_stage = GoalStage::goal_unreachable;
  std::vector<Attempt::GoalTrial> trials;
  double ik_time = 0.0, planning_time = checker_time;
  for (const GoalVariant& variant : variants) {
    Attempt candidate;
    candidate.pinch_closure = pinch_closure;
    const Grasp& g = variant.thumb_swapped ? swapped_grasp : grasp;
    const GoalStage stage = prepare_goal(robot, X_WB, q0, checker, g, variant, options, candidate);
    trials.push_back(Attempt::GoalTrial{variant.thumb_swapped, variant.pinch_turned, variant.roll,
                                        stage == GoalStage::ready ? "none" : candidate.reason, candidate.goal_reach});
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
  Attempt attempt = std::move(*best);
  attempt.goal_trials = std::move(trials);
  attempt.ik_time = ik_time;
  attempt.planning_time = planning_time;
  if (best_stage != GoalStage::ready) {
    // Known to the robot before it moves.
    attempt.sensed_success = false;
    attempt.sensed_reason = attempt.reason;
    attempt.sensed_detail = attempt.detail;
    return attempt;
  }

  clock = Clock::now();
  const Grasp& executed = attempt.thumb_swapped ? swapped_grasp : grasp;
  const Eigen::Isometry3d X_WH_goal = attempt.goal_W;
  const std::vector<Eigen::Isometry3d> path = attempt.plan.path;
  Controller controller(scene, robot, cloud, executed, options, attempt);
  controller.run(path, X_WH_goal);
  controller.finish();
  attempt.simulation_time = seconds_since(clock);
  return attempt;
}

ExecutionResult execute_grasp(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                              const GraspSet& grasps, const ExecutionOptions& options) {
  options.check();
  const auto start = Clock::now();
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
    result.reason = "no_valid_grasp";
    result.detail = "the grasps file has no valid affordance";
    result.sensed_reason = result.reason;
    result.total_time = seconds_since(start);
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
  result.total_time = seconds_since(start);
  return result;
}

}  // namespace tg
