#include "execute/attempt_controller.h"

#include <algorithm>
#include <cmath>

#include "execute/grasp_execution.h"
#include "execute/hand_model.h"

namespace tg {
namespace {

SimulationOptions simulation_options(const ExecutionOptions& execution, bool preview) {
  SimulationOptions options;
  options.report_mass_warnings = !preview;
  options.object_mode = ObjectMode::fixture;
  options.fingertip_max_force = execution.squeeze_force;
  options.fingertip_contact_stiffness = execution.fingertip_stiffness;
  options.fingertip_contact_damping = execution.fingertip_damping;
  return options;
}

PotentialFieldOptions field_options(const ExecutionOptions& options) {
  PotentialFieldOptions f;
  f.attractive_gain = options.control_gain;
  f.attractive_softening = options.control_softening;
  f.repulsive_cell_size = std::max(options.tcp_repulsive_range, options.fingertip_repulsive_range);
  return f;
}

}  // namespace

bool sensor_touching(const Simulation& sim, Sensor sensor) {
  for (const TactileContact& c : sim.contacts())
    if (c.sensor == sensor) return true;
  return false;
}

Eigen::Vector3d AttractiveSource::force(const Eigen::Vector3d& target_W, const Eigen::Vector3d& p_W) {
  if (id_ < 0 || !(field_.source(id_).p_W == target_W)) {
    if (id_ >= 0) field_.remove(id_);
    id_ = field_.add(SourceOrigin::estimate, target_W);
  }
  return field_.force(p_W, FieldQuery{});
}

AttemptController::AttemptController(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                                     const Grasp& grasp, const ExecutionOptions& options, Attempt& attempt,
                                     const TriangleMesh* object_mesh)
    : robot_(robot),
      grasp_(grasp),
      options_(options),
      attempt_(attempt),
      sim_(object_mesh ? Simulation(scene, robot, *object_mesh, simulation_options(options, true))
                       : Simulation(scene, robot, simulation_options(options, false))),
      steps_per_control_step_(scene.physics.steps_per_control_step),
      towards_fingers_((fingers_centre(grasp) - grasp.thumb).normalized()),
      pinch_axis_(towards_fingers_),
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

void AttemptController::run(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal) {
  if (!approach(path, X_WH_goal)) return;
  preshape(X_WH_goal);
  if (!close()) return;
  hold_and_lift();
}

void AttemptController::finish() {
  attempt_.control_steps = sim_.control_step_index();
  attempt_.simulated_time = sim_.time();
}

long AttemptController::steps_for(double seconds) const {
  return std::max(1L, static_cast<long>(std::ceil(seconds / dt() - 1e-9)));
}

Eigen::Vector3d AttemptController::velocity(Rcp rcp, const Eigen::Vector3d& target_W, double range,
                                            double max_speed) {
  const Eigen::Vector3d p = sim_.rcp_position_W(rcp);
  Eigen::Vector3d force = attractive_[static_cast<int>(rcp)].force(target_W, p);
  if (range > 0.0) force += repulsive_.force(p, FieldQuery{options_.repulsive_gain, range, false});
  return bounded_velocity(force, max_speed, options_.saturation_force);
}

void AttemptController::open_unused(ControlCommand& command, bool all) const {
  for (int f = 0; f < kFingerCount; ++f) {
    const Sensor finger = static_cast<Sensor>(f);
    const bool used = std::find(attempt_.fingers_used.begin(), attempt_.fingers_used.end(), finger) !=
                      attempt_.fingers_used.end();
    if (all || !used) command.finger_joint_targets[f] = finger_targets(robot_, finger, 0.0);
  }
}

void AttemptController::step(const ControlCommand& command) {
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
      if (sensor_touching(sim_, static_cast<Sensor>(s))) sample.touching |= 1 << s;
    attempt_.trajectory.push_back(sample);
  }
}

// Mean force the robot exerted on the object over the last control step
// (world, N): what a force-torque sensor in the wrist measures of the
// hand's push (the squeeze's internal forces cancel in the sum).
Eigen::Vector3d AttemptController::hand_force_W() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const RobotObjectContact& c : sim_.robot_object_contacts()) sum += c.force_on_object_W;
  return sum / static_cast<double>(steps_per_control_step_);
}

// hand_force_W per link that touched the object, with the mean of its
// contact points, in link order.
std::vector<LinkContactForce> AttemptController::link_contact_forces() const {
  std::vector<Eigen::Vector3d> force(robot_.links().size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> point_sum(robot_.links().size(), Eigen::Vector3d::Zero());
  std::vector<int> points(robot_.links().size(), 0);
  for (const RobotObjectContact& c : sim_.robot_object_contacts()) {
    if (c.link < 0 || static_cast<std::size_t>(c.link) >= force.size()) continue;
    force[c.link] += c.force_on_object_W;
    point_sum[c.link] += c.p_W;
    ++points[c.link];
  }
  std::vector<LinkContactForce> forces;
  for (std::size_t l = 0; l < force.size(); ++l) {
    if (points[l] == 0) continue;
    forces.push_back({robot_.links()[l].name, force[l] / static_cast<double>(steps_per_control_step_),
                      point_sum[l] / static_cast<double>(points[l])});
  }
  return forces;
}

// The modelled wrist force sensor's reading of the last control step: the
// mean force the hand's links exerted on the object (what the hand
// carries; links of the arm are not behind the wrist), plus the sensor's
// noise (ExecutionOptions::wrist_force_noise).
Eigen::Vector3d AttemptController::wrist_load_W() {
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
Eigen::Vector3d AttemptController::mean_wrist_load_W(double seconds) const {
  const std::size_t n = std::min<std::size_t>(wrist_log_.size(), static_cast<std::size_t>(steps_for(seconds)));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = wrist_log_.size() - n; i < wrist_log_.size(); ++i) sum += wrist_log_[i];
  return n == 0 ? sum : Eigen::Vector3d(sum / static_cast<double>(n));
}

void AttemptController::begin_phase(const std::string& name) {
  attempt_.phases.push_back(PhaseSpan{name, sim_.control_step_index() + 1, 0});
}

void AttemptController::end_phase() { attempt_.phases.back().last_step = sim_.control_step_index(); }

void AttemptController::fail(ExecutionOutcome reason, const std::string& detail) {
  end_phase();
  attempt_.success = false;
  attempt_.reason = reason;
  attempt_.detail = detail;
  attempt_.sensed_success = false;
  attempt_.sensed_reason = reason;
  attempt_.sensed_detail = detail;
}

std::vector<Sensor> AttemptController::used_fingers_touching() const {
  std::vector<Sensor> touching;
  for (const auto& [finger, target] : targets_)
    if (sensor_touching(sim_, finger)) touching.push_back(finger);
  return touching;
}

}  // namespace tg
