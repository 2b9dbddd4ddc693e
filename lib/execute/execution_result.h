#pragma once
// What grasp execution reports (docs/formats/result.md): one Attempt per
// affordance tried, and the ExecutionResult of a run. Written by
// result_to_json (execute/grasp_execution.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/cloud.h"
#include "execute/execution_outcome.h"
#include "approach/approach_planner.h"

namespace tg {

// The reachability check of one TCP pose.
struct ReachCheck {
  bool reached = false;
  double position_error = 0.0;  // m
  double angle_error = 0.0;     // rad
};

// One row of the recorded trajectory.
struct TrajectorySample {
  long step = 0;                 // control step
  double time = 0.0;             // s, simulated
  Eigen::Vector3d object_p_W;    // object mesh frame origin
  Eigen::Quaterniond object_q_W;
  Eigen::Vector3d tcp_p_W;
  // Mean force the robot exerted on the object over the control step's
  // physics steps (world, N; the sum over its contacts), and the number of
  // robot-object contact points: a held object takes its weight from it.
  Eigen::Vector3d hand_force_W = Eigen::Vector3d::Zero();
  int contacts = 0;
  // Sensors touching the object in the control step: bit s set for Sensor s
  // (thumb 1, index 2, middle 4, ring 8, pinkie 16, palm 32).
  int touching = 0;
};

struct PhaseSpan {
  std::string name;              // approach, preshape, close, hold, lift, hold_lifted
  long first_step = 0;
  long last_step = 0;
};

// One robot link's push on the object, mean over a control step.
struct LinkContactForce {
  std::string link;                                  // the URDF link's name
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // N, on the object
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  // mean of its contact points (m)
};

struct Attempt {
  int rank = -1;                              // affordance rank in the grasps file
  int face_1 = 0, face_2 = 0;
  double score = 0.0;
  // Ground truth (the object's true motion), for evaluation only.
  bool success = false;
  ExecutionOutcome reason = ExecutionOutcome::none;
  std::string detail;                         // one line, human readable
  // What the robot senses (judge_sensed_hold): decides the fallback.
  bool sensed_success = false;
  ExecutionOutcome sensed_reason = ExecutionOutcome::none;
  std::string sensed_detail;
  // Modelled wrist force sensor (ExecutionOptions::wrist_force_noise): mean
  // load over sensed_load_window before the release and at the end of the
  // lifted hold (world, N).
  Eigen::Vector3d wrist_load_before_release_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_load_lifted_W = Eigen::Vector3d::Zero();
  Eigen::Isometry3d goal_W = Eigen::Isometry3d::Identity();   // TCP goal pose
  Eigen::Vector3d pinch_offset_H = Eigen::Vector3d::Zero();   // applied goal shift (hand frame)
  // Hand-frame direction turned onto the grasp's thumb-to-fingers line (the
  // TCP's x axis without align_pinch).
  Eigen::Vector3d pinch_direction_H = Eigen::Vector3d::UnitX();
  double pinch_closure = 0.0;                                  // closure at which the pinch was taken
  // The goal variant used (the one reported when every variant failed: the
  // one that got furthest, IK < planning < path IK, then the smallest IK
  // position error).
  bool thumb_swapped = false;                 // thumb on the grasp's finger face (thumb_swapped())
  bool pinch_turned = false;                  // the hand's pinch direction, not the TCP x axis, on the grasp
  double goal_roll = 0.0;                     // rad about the palm normal (ExecutionOptions::max_roll)
  // Opposing fingers that first touched off their face and were opened
  // (ExecutionOptions::off_face_angle).
  std::vector<Sensor> fingers_off_face;
  // The fingertip targets executed: the grasp's, or exchanged (thumb_swapped).
  std::vector<std::pair<Sensor, Eigen::Vector3d>> finger_targets;
  ReachCheck goal_reach;
  int path_reach_checked = 0;                 // waypoints checked by IK
  int path_reach_failed = -1;                 // first failing waypoint, -1 when none
  bool planned = false;
  PlanResult plan;
  std::vector<Sensor> fingers_used;           // thumb and the opposing fingers with a target
  std::vector<Sensor> fingers_in_contact_closed;  // after closing
  std::vector<Sensor> fingers_in_contact;     // at the end
  std::vector<double> closure_at_release;     // per used finger (fingers_used order), 0 open .. 1 closed
  int contacts_at_release = 0;                // robot-object contact points in the control step before the release
  double object_rise = 0.0;                   // m, after the lift and hold
  double tcp_rise = 0.0;                      // m
  double lift_commanded = 0.0;                // m
  double hold_time = 0.0;                     // s held after the lift
  // The hand's mean force on the object in the last control step before the
  // release (world, N; what the fixture took).
  Eigen::Vector3d hand_force_at_release_W = Eigen::Vector3d::Zero();
  // The unit direction the squeeze pressed along at the release (world; the
  // thumb towards the fingers; re-aimed with reaim_pinch).
  Eigen::Vector3d squeeze_axis_W = Eigen::Vector3d::Zero();
  // The same push per link that touched the object (link order): which
  // finger, or the palm, the fixture's load came through. Ground truth for
  // judging and debugging grasps, not a sensor reading (the tactile sensors
  // report no force).
  std::vector<LinkContactForce> contact_forces_at_release;
  // Every goal variant tried, in order, with how it ended (none for the
  // one that was executed).
  struct GoalTrial {
    bool thumb_swapped = false;
    bool pinch_turned = false;
    double roll = 0.0;
    ExecutionOutcome reason = ExecutionOutcome::none;
    ReachCheck goal_reach;
  };
  std::vector<GoalTrial> goal_trials;
  std::vector<PhaseSpan> phases;
  std::vector<TrajectorySample> trajectory;
  // False when the attempt ended before anything moved: no goal variant
  // was reachable, collision-free and planned (choose_goal).
  bool simulated = false;
  long control_steps = 0;
  double simulated_time = 0.0;                // s
  // Wall clock (s).
  double ik_time = 0.0, planning_time = 0.0, simulation_time = 0.0;
};

struct ExecutionResult {
  // The chosen attempt's verdicts (ground truth; sensed).
  bool success = false;
  ExecutionOutcome reason = ExecutionOutcome::none;
  std::string detail;
  bool sensed_success = false;
  ExecutionOutcome sensed_reason = ExecutionOutcome::none;
  // Index into attempts of the reported attempt (the sensed success, or else
  // the first), -1 when none.
  // Affordances passed over before the executed ones because none of their
  // goal variants was feasible (ExecutionOptions::skip_infeasible): the
  // robot knows this from its kinematics and its cloud before it moves.
  struct Skipped {
    int rank = -1;
    ExecutionOutcome reason = ExecutionOutcome::none;
    std::string detail;
  };
  std::vector<Skipped> skipped;
  // The candidates executed in the robot's own model before the real attempt
  // (ExecutionOptions::preview), in the order tried.
  struct Preview {
    int rank = -1;
    bool lifted = false;           // held and lifted in the model, in every trial
    // Simulations of it: ExecutionOptions::preview_trials, fewer when the
    // rest could not have made it lift more often than the best before it.
    int trials = 0;
    int lifts = 0;                 // of them, the ones that lifted
    // The first trial's outcome (execution_outcome_name) when it lifted in
    // every trial, else the first failed trial's, or "simulation_diverged"
    // when that trial's simulation blew up (counted as not lifted: a model
    // that cannot be simulated predicts nothing, and the real attempt goes on).
    std::string reason;
  };
  std::vector<Preview> previews;
  int chosen = -1;
  std::vector<Attempt> attempts;
  std::size_t cloud_points = 0;
  std::size_t valid_affordances = 0;
  double total_time = 0.0;                    // s, wall clock
};

}  // namespace tg
