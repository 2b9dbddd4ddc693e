#include "approach/approach_planner.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/stopwatch.h"

namespace tg {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Isometry3d pose_of(const ob::State* state) {
  const auto* se3 = state->as<ob::SE3StateSpace::StateType>();
  const auto& r = se3->rotation();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(se3->getX(), se3->getY(), se3->getZ());
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return X;
}

void set_pose(ob::State* state, const Eigen::Isometry3d& X) {
  auto* se3 = state->as<ob::SE3StateSpace::StateType>();
  se3->setXYZ(X.translation().x(), X.translation().y(), X.translation().z());
  const Eigen::Quaterniond q(X.linear());
  se3->rotation().x = q.x();
  se3->rotation().y = q.y();
  se3->rotation().z = q.z();
  se3->rotation().w = q.w();
}

// A planner of type P with OMPL's defaults but the step `range` (m; 0: OMPL's own).
template <typename P>
ob::PlannerPtr ranged(const ob::SpaceInformationPtr& si, double range) {
  auto p = std::make_shared<P>(si);
  if (range > 0.0) p->setRange(range);
  return p;
}

// The planners by name (PlannerOptions::planner), in the order planner_names lists them.
struct NamedPlanner {
  const char* name;
  ob::PlannerPtr (*make)(const ob::SpaceInformationPtr& si, const PlannerOptions& options);
};
const NamedPlanner kPlanners[] = {
    {"rrtconnect", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::RRTConnect>(si, o.range); }},
    {"rrt", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::RRT>(si, o.range); }},
    {"rrtstar", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::RRTstar>(si, o.range); }},
    {"informedrrtstar",
     [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::InformedRRTstar>(si, o.range); }},
    {"prm", [](const ob::SpaceInformationPtr& si, const PlannerOptions&) -> ob::PlannerPtr {
       return std::make_shared<og::PRM>(si);
     }},
    {"prmstar", [](const ob::SpaceInformationPtr& si, const PlannerOptions&) -> ob::PlannerPtr {
       return std::make_shared<og::PRMstar>(si);
     }},
    {"lazyprm", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::LazyPRM>(si, o.range); }},
    {"bitstar", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) -> ob::PlannerPtr {
       auto p = std::make_shared<og::BITstar>(si);
       p->setStopOnSolnImprovement(!o.optimize);
       return p;
     }},
    {"kpiece", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::KPIECE1>(si, o.range); }},
    {"bkpiece", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::BKPIECE1>(si, o.range); }},
    {"est", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::EST>(si, o.range); }},
    {"sbl", [](const ob::SpaceInformationPtr& si, const PlannerOptions& o) { return ranged<og::SBL>(si, o.range); }},
};

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si, const PlannerOptions& options) {
  for (const NamedPlanner& planner : kPlanners)
    if (name == planner.name) return planner.make(si, options);
  TG_DEMAND(false);  // names are checked by PlannerOptions::check()
  return nullptr;
}

// The planner's metric between the path's states, and its translation and
// rotation parts.
void measure(const std::vector<Eigen::Isometry3d>& path, double rotation_weight, double& length,
             double& translation, double& rotation) {
  length = translation = rotation = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double t = (path[i].translation() - path[i - 1].translation()).norm();
    const double r = Eigen::AngleAxisd(path[i - 1].linear().transpose() * path[i].linear()).angle();
    translation += t;
    rotation += r;
    length += t + rotation_weight * r;
  }
}

std::vector<Eigen::Isometry3d> poses_of(const og::PathGeometric& path) {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) poses.push_back(pose_of(path.getState(i)));
  return poses;
}

// SE(3) within the box of start and goal, padded by bounds_padding (every
// obstacle within reach of them), rotation weighted by rotation_weight.
std::shared_ptr<ob::SE3StateSpace> planning_space(const Eigen::Isometry3d& X_WH_start,
                                                  const Eigen::Isometry3d& X_WH_goal, const PlannerOptions& options) {
  Eigen::Vector3d lo = X_WH_start.translation().cwiseMin(X_WH_goal.translation());
  Eigen::Vector3d hi = X_WH_start.translation().cwiseMax(X_WH_goal.translation());
  lo.array() -= options.bounds_padding;
  hi.array() += options.bounds_padding;
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, lo[i]);
    bounds.setHigh(i, hi[i]);
  }
  space->setBounds(bounds);
  // OMPL's SO(3) distance is half the rotation angle.
  space->setSubspaceWeight(1, 2.0 * options.rotation_weight);
  return space;
}

// The problem on setup's space: validity from the checker, start, goal, the
// path length objective and the planner.
void set_up_problem(og::SimpleSetup& setup, const ob::StateSpacePtr& space, const CloudCollisionChecker& checker,
                    const Eigen::Isometry3d& X_WH_start, const Eigen::Isometry3d& X_WH_goal,
                    const PlannerOptions& options) {
  setup.setStateValidityChecker(
      [&checker](const ob::State* state) { return checker.is_valid(pose_of(state)); });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(options.motion_resolution /
                                                                  space->getMaximumExtent());
  ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
  set_pose(start.get(), X_WH_start);
  set_pose(goal.get(), X_WH_goal);
  setup.setStartAndGoalStates(start, goal);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation());
  if (!options.optimize) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  setup.setOptimizationObjective(objective);
  setup.setPlanner(make_planner(options.planner, setup.getSpaceInformation(), options));
  setup.setup();
}

// Fixed rounds rather than a time budget, so the result does not depend on
// the machine's speed.
void simplify(og::PathGeometric& path, const ob::SpaceInformationPtr& si, int rounds) {
  if (rounds <= 0) return;
  og::PathSimplifier simplifier(si);
  for (int round = 0; round < rounds; ++round) {
    const bool reduced = simplifier.reduceVertices(path);
    const bool shortened = simplifier.shortcutPath(path);
    if (!reduced && !shortened) break;
  }
  simplifier.collapseCloseVertices(path);
}

// The controller follows the interpolated path: every state of it must be
// valid, not only the states OMPL's motion validator happened to check.
// Records the least clearance; false when a state is invalid.
bool recheck_path(const CloudCollisionChecker& checker, const PlannerOptions& options, PlanResult& result) {
  double min_clearance = std::numeric_limits<double>::infinity();
  bool all_valid = true;
  for (const auto& X : interpolate_path(result.path, 0.5 * options.motion_resolution, options.rotation_weight)) {
    min_clearance = std::min(min_clearance, checker.clearance(X, min_clearance));
    all_valid = all_valid && checker.is_valid(X);
  }
  result.statistics.min_clearance = min_clearance;
  return all_valid;
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const NamedPlanner& planner : kPlanners) names.emplace_back(planner.name);
  return names;
}

const char* plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::solved: return "solved";
    case PlanStatus::start_invalid: return "start_invalid";
    case PlanStatus::goal_invalid: return "goal_invalid";
    case PlanStatus::no_path: return "no_path";
  }
  return "unknown";
}

Json PlannerStatistics::to_json(bool with_times) const {
  Json json;
  json["planner"] = planner;
  json["ompl_status"] = ompl_status;
  if (with_times) {
    json["planning_time"] = planning_time;
    json["simplify_time"] = simplify_time;
  }
  json["planner_states"] = planner_states;
  json["raw_path_states"] = raw_path_states;
  json["raw_path_length"] = raw_path_length;
  json["path_states"] = path_states;
  json["path_length"] = path_length;
  json["translation_length"] = translation_length;
  json["rotation_length"] = rotation_length;
  json["min_clearance"] = min_clearance;
  return json;
}

void seed_planner(std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  // OMPL's seed is 32 bits; fold the 64-bit seed so high bits still matter.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0xffffffffu));
}

double pose_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double rotation_weight) {
  return (a.translation() - b.translation()).norm() +
         rotation_weight * Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

std::vector<Eigen::Isometry3d> interpolate_path(const std::vector<Eigen::Isometry3d>& waypoints, double step,
                                                double rotation_weight) {
  TG_DEMAND(step > 0.0);
  std::vector<Eigen::Isometry3d> poses;
  if (waypoints.empty()) return poses;
  poses.push_back(waypoints.front());
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Eigen::Isometry3d& a = waypoints[i - 1];
    const Eigen::Isometry3d& b = waypoints[i];
    const int n = std::max(1, static_cast<int>(std::ceil(pose_distance(a, b, rotation_weight) / step)));
    const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
    for (int k = 1; k <= n; ++k) {
      const double s = double(k) / n;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = (1.0 - s) * a.translation() + s * b.translation();
      X.linear() = qa.slerp(s, qb).toRotationMatrix();
      poses.push_back(X);
    }
  }
  return poses;
}

PlanResult plan_approach(const CloudCollisionChecker& checker, const Eigen::Isometry3d& X_WH_start,
                         const Eigen::Isometry3d& X_WH_goal, const PlannerOptions& options) {
  options.check();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  PlanResult result;
  result.statistics.planner = options.planner;
  const bool start_valid = checker.is_valid(X_WH_start);
  if (!start_valid || !checker.is_valid(X_WH_goal)) {
    result.status = start_valid ? PlanStatus::goal_invalid : PlanStatus::start_invalid;
    result.statistics.ompl_status = "not run";
    return result;
  }

  const auto space = planning_space(X_WH_start, X_WH_goal, options);
  og::SimpleSetup setup(space);
  set_up_problem(setup, space, checker, X_WH_start, X_WH_goal, options);
  const Stopwatch search_clock;
  const ob::PlannerStatus status = setup.solve(options.time_limit);
  result.statistics.planning_time = search_clock.seconds();
  result.statistics.ompl_status = status.asString();
  {
    ob::PlannerData data(setup.getSpaceInformation());
    setup.getPlanner()->getPlannerData(data);
    result.statistics.planner_states = data.numVertices();
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.haveExactSolutionPath()) {
    result.status = PlanStatus::no_path;
    return result;
  }

  og::PathGeometric path = setup.getSolutionPath();
  double translation = 0.0, rotation = 0.0;
  measure(poses_of(path), options.rotation_weight, result.statistics.raw_path_length, translation, rotation);
  result.statistics.raw_path_states = path.getStateCount();
  const Stopwatch simplify_clock;
  simplify(path, setup.getSpaceInformation(), options.simplify_rounds);
  result.statistics.simplify_time = simplify_clock.seconds();

  result.path = poses_of(path);
  // The exact start and goal, not their float round trip through OMPL.
  result.path.front() = X_WH_start;
  result.path.back() = X_WH_goal;
  result.statistics.path_states = result.path.size();
  measure(result.path, options.rotation_weight, result.statistics.path_length, result.statistics.translation_length,
          result.statistics.rotation_length);
  if (!recheck_path(checker, options, result)) {
    result.status = PlanStatus::no_path;
    result.statistics.ompl_status = "path failed the re-check at half the motion resolution";
    result.path.clear();
    return result;
  }
  result.status = PlanStatus::solved;
  return result;
}

}  // namespace tg
