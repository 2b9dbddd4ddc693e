#pragma once
// The simulated part of one attempt (internal to lib/execute): the
// potential-field controller of Sec. IV-B.3 stepped one control step at a
// time through its phases. Its members are defined by phase:
//   attempt_controller.cpp  the simulation, sensing and the step
//   approach.cpp            approach along the planned path, preshape
//   closing.cpp             closing the fingers, the squeeze, the holding command
//   lift.cpp                hold, release, lift, hold lifted, the verdicts

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "core/cloud.h"
#include "core/random.h"
#include "execute/execution_outcome.h"
#include "execute/execution_result.h"
#include "explore/potential_field.h"
#include "grasp/grasp.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace tg {

struct ExecutionOptions;

// A sensor felt the object during the last control step (a sensed contact;
// the physics' own contact state is ground truth and is not asked).
bool sensor_touching(const Simulation& sim, Sensor sensor);

// The attractive source of one RCP: a one-source field whose source is
// moved (deleted and re-added) when the target moves.
class AttractiveSource {
 public:
  explicit AttractiveSource(const PotentialFieldOptions& options) : field_(options) {}
  Eigen::Vector3d force(const Eigen::Vector3d& target_W, const Eigen::Vector3d& p_W);

 private:
  PotentialField field_;
  int id_ = -1;
};

// Everything one simulated attempt needs. Fills the attempt's phases,
// trajectory, contacts and both verdicts.
class AttemptController {
 public:
  // `object_mesh`: the object the simulation collides, in the scene object's
  // frame; null: the scene's mesh (the true object).
  AttemptController(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud, const Grasp& grasp,
                    const ExecutionOptions& options, Attempt& attempt, const TriangleMesh* object_mesh = nullptr);

  // Runs the phases; fills attempt.success / reason.
  void run(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal);
  // Records the simulated steps and time.
  void finish();

 private:
  double dt() const { return sim_.control_period(); }
  long steps_for(double seconds) const;

  // --- attempt_controller.cpp ---
  Eigen::Vector3d velocity(Rcp rcp, const Eigen::Vector3d& target_W, double range, double max_speed);
  void open_unused(ControlCommand& command, bool all) const;
  void step(const ControlCommand& command);
  Eigen::Vector3d hand_force_W() const;
  std::vector<LinkContactForce> link_contact_forces() const;
  Eigen::Vector3d wrist_load_W();
  Eigen::Vector3d mean_wrist_load_W(double seconds) const;
  void begin_phase(const std::string& name);
  void end_phase();
  // Ends the phase with a failure the robot itself observes (every failure
  // before the lift): both verdicts get it.
  void fail(ExecutionOutcome reason, const std::string& detail);
  // The used fingers whose sensors touch the object now.
  std::vector<Sensor> used_fingers_touching() const;

  // --- approach.cpp ---
  bool approach(const std::vector<Eigen::Isometry3d>& path, const Eigen::Isometry3d& X_WH_goal);
  Eigen::Quaterniond palm_towards_centre() const;
  void preshape(const Eigen::Isometry3d& X_WH_goal);

  // --- closing.cpp ---
  bool close();
  void note_touch(std::size_t t, const Eigen::Vector3d& tcp_target);
  bool touch_is_off_face(Sensor finger) const;
  Eigen::Vector3d squeeze_velocity(const Eigen::Vector3d& to_aim, const Eigen::Vector3d& carry_W) const;
  double pinch_sign(std::size_t t) const;
  Eigen::Vector3d to_squeeze_aim(std::size_t t, const Eigen::Vector3d& tcp_target) const;
  Eigen::Vector3d squeeze_direction(std::size_t t, const Eigen::Vector3d& to_aim) const;
  void command_finger(ControlCommand& command, std::size_t t, const Eigen::Vector3d& tcp_target,
                      const Eigen::Vector3d& carry_W, double closure) const;
  std::size_t opposing_in_grasp() const;
  ControlCommand holding_command(const Eigen::Vector3d& tcp_target, const Eigen::Vector3d& carry_W);

  // --- lift.cpp ---
  void hold_and_lift();
  void hold_before_release();
  void lift_and_hold(const Eigen::Vector3d& tcp0);
  bool object_dropped();
  void judge(double object_z0, const Eigen::Vector3d& tcp0);

  const RobotModel& robot_;
  const Grasp& grasp_;
  const ExecutionOptions& options_;
  Attempt& attempt_;
  Simulation sim_;
  int steps_per_control_step_ = 10;  // physics steps per control step (the scene's)
  // Unit direction from the thumb target to the fingers' centre: the pinch
  // direction, and the finger face's outward normal.
  Eigen::Vector3d towards_fingers_;
  // Unit direction the squeeze presses along: towards_fingers_, or with
  // reaim_pinch, once a finger is opened off its face, from the thumb's
  // target to the centre of the targets of the opposing fingers left.
  Eigen::Vector3d pinch_axis_;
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
  long untouched_steps_ = 0;  // control steps since the robot last touched the object (lift.cpp)
};

}  // namespace tg
