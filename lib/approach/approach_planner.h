#pragma once
// OMPL planning of the hand's approach in SE(3): the pose X_WH of the hand
// frame (the TCP frame) from the start pose to the grasp's TCP target,
// collision-free against the contact cloud under a const CloudCollisionChecker.
//
// Why the hand's SE(3) and not the arm's joint space: the obstacle is the
// object as the explorer knows it, and only the hand comes near it; the
// execution controller is a task-space (Virtual Model Control) controller that
// commands TCP velocities, so an SE(3) path is what it follows; and the
// checker needs only the hand's shapes in one frame, which makes a check a few
// kd-tree queries (the planning median target is 0.2 s). The arm's part is
// reachability, checked separately by numerical IK at the goal and along the
// returned path (execute/), where joint limits live.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "approach/collision_checker.h"

namespace tg {

struct PlannerOptions {
  // OMPL planner: rrtconnect (default), rrt, rrtstar, informedrrtstar, prm,
  // prmstar, lazyprm, bitstar, kpiece, bkpiece, est, sbl.
  std::string planner = "rrtconnect";
  // Wall-clock bound of the planner's search (s).
  double time_limit = 1.0;
  // Asymptotically optimal planners (rrtstar, prm, bitstar, ...) keep improving
  // until time_limit when true; when false they stop at their first solution.
  bool optimize = false;
  // The planning box: start, goal and cloud bounds grown by this much (m).
  double bounds_padding = 0.15;
  // Weight of rotation (rad) against translation (m) in the SE(3) metric:
  // roughly the distance from the TCP to the fingertips (m/rad).
  double rotation_weight = 0.1;
  // Largest step between two checked states along a motion, in the SE(3)
  // metric (m of translation + rotation_weight * rad).
  double motion_resolution = 0.003;
  // The planner's extension length in the SE(3) metric; 0 = OMPL's default.
  double range = 0.0;
  // Shortcut and vertex-reduction rounds of path simplification; 0 = none.
  int simplify_rounds = 5;

  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (approach_options.cpp): command-line
// names, keys, descriptions, checks.
void declare_options(OptionList& list, PlannerOptions& options);

// How planning ended; an approximate solution is not a solution.
enum class PlanStatus { solved, start_invalid, goal_invalid, no_path };
const char* plan_status_name(PlanStatus status);

struct PlannerStatistics {
  std::string planner;            // as in PlannerOptions
  std::string ompl_status;        // OMPL's PlannerStatus as text
  double planning_time = 0.0;     // s, wall clock of the search
  double simplify_time = 0.0;     // s, wall clock of simplification
  std::size_t planner_states = 0; // vertices in the planner's graph / trees
  std::size_t raw_path_states = 0;
  double raw_path_length = 0.0;   // SE(3) metric
  std::size_t path_states = 0;    // after simplification
  double path_length = 0.0;       // SE(3) metric, after simplification
  double translation_length = 0.0;  // m, TCP travel along the simplified path
  double rotation_length = 0.0;     // rad, summed rotation along the simplified path
  double min_clearance = 0.0;       // m, over the path checked at motion_resolution

  // Wall-clock values are left out when `with_times` is false (byte-identical outputs).
  Json to_json(bool with_times) const;
};

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  std::vector<Eigen::Isometry3d> path;  // X_WH waypoints, start first, goal last; empty unless solved
  PlannerStatistics statistics;
};

// Inputs:
//   checker  collision checker of the hand against the cloud
//   X_WH_start, X_WH_goal  start and goal poses of the hand frame
// Start or goal in collision are refused before the search (start_invalid /
// goal_invalid); no exact solution within the time limit is no_path.
// Deterministic for a given OMPL seed (seed_planner) and call sequence.
PlanResult plan_approach(const CloudCollisionChecker& checker, const Eigen::Isometry3d& X_WH_start,
                         const Eigen::Isometry3d& X_WH_goal, const PlannerOptions& options);

// Seeds OMPL's process-wide random generator. OMPL takes its seed once, before
// it creates its first generator: call this at the start of a program.
void seed_planner(std::uint64_t seed);

// Names accepted by PlannerOptions::planner, in the order of the list above.
std::vector<std::string> planner_names();

// Poses between waypoints: translation linear, rotation slerp, no two
// successive poses more than `step` apart in the metric of rotation_weight.
std::vector<Eigen::Isometry3d> interpolate_path(const std::vector<Eigen::Isometry3d>& waypoints, double step,
                                                double rotation_weight);
// Distance of two poses in the planner's metric.
double pose_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double rotation_weight);

}  // namespace tg
