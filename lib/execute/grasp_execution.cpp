#include "execute/grasp_execution.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/forked.h"
#include "cloud_geometry/triangulation.h"
#include "core/stopwatch.h"
#include "execute/attempt_controller.h"
#include "execute/goal_selection.h"
#include "execute/hand_model.h"

namespace tg {

namespace {

// An attempt's planning half (goal_selection.h: the goal, its variants and
// the approach path; no simulation). The preview and the real attempt share
// it, so that the real attempt executes exactly the plan the preview tried:
// a planner run again would draw other random numbers (OMPL's seed is
// process-wide) and could plan another path.
struct PlannedAttempt {
  Grasp grasp;            // the targets the executor uses (opposed_targets)
  Grasp swapped_grasp;
  Attempt attempt;        // the goal and plan filled in; the reason when infeasible
  bool feasible = false;
};

PlannedAttempt plan_attempt(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                            const Grasp& planned, const ExecutionOptions& options) {
  options.check();
  PlannedAttempt plan;
  plan.grasp = options.opposed_targets ? opposed_targets(planned) : planned;
  plan.swapped_grasp = thumb_swapped(plan.grasp);
  const Eigen::Isometry3d X_WB = base_pose(scene.robot.base_position, scene.robot.base_yaw);
  const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
  plan.feasible = choose_goal(robot, X_WB, q0, cloud, plan.grasp, plan.swapped_grasp, options, plan.attempt);
  return plan;
}

// The simulated half, on `object_mesh` (null: the scene's object).
Attempt simulate_attempt(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                         const PlannedAttempt& plan, const ExecutionOptions& options,
                         const TriangleMesh* object_mesh) {
  Attempt attempt = plan.attempt;
  if (!plan.feasible) return attempt;
  const Stopwatch clock;
  const Grasp& executed = attempt.thumb_swapped ? plan.swapped_grasp : plan.grasp;
  AttemptController controller(scene, robot, cloud, executed, options, attempt, object_mesh);
  controller.run(plan.attempt.plan.path, plan.attempt.goal_W);
  controller.finish();
  attempt.simulated = true;
  attempt.simulation_time = clock.seconds();
  return attempt;
}

}  // namespace

Attempt execute_affordance(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                           const Grasp& planned, const ExecutionOptions& options, const TriangleMesh* object_mesh) {
  return simulate_attempt(scene, robot, cloud, plan_attempt(scene, robot, cloud, planned, options), options,
                          object_mesh);
}

Scene model_scene(const Scene& scene, double density, double friction) {
  Scene model = scene;
  model.object.mesh = "the robot's model of the object (triangulated contact cloud)";
  model.object.position = Eigen::Vector3d::Zero();
  model.object.orientation = Eigen::Quaterniond::Identity();
  model.object.scale = 1.0;
  model.object.density = density;
  model.object.mass.reset();
  model.physics.friction = friction;
  return model;
}

namespace {

// The plans of the affordances, made once each, when first needed.
class Plans {
 public:
  Plans(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud, const GraspSet& grasps,
        const ExecutionOptions& options)
      : scene_(scene), robot_(robot), cloud_(cloud), grasps_(grasps), options_(options) {}
  const PlannedAttempt& of(int rank) {
    auto found = plans_.find(rank);
    if (found == plans_.end())
      found = plans_.emplace(rank, plan_attempt(scene_, robot_, cloud_, *grasps_.affordances[rank].grasp, options_))
                  .first;
    return found->second;
  }

 private:
  const Scene& scene_;
  const RobotModel& robot_;
  const OrientedCloud& cloud_;
  const GraspSet& grasps_;
  const ExecutionOptions& options_;
  std::map<int, PlannedAttempt> plans_;
};

// The model of one preview trial (ExecutionOptions::preview_trials): trial
// 0 is the model as sensed; trial t > 0 has the solver seed plus t and the
// model shifted by preview_offset along the axis directions +x, -x, +y, -y,
// +z, -z in turn.
Scene preview_trial_scene(const Scene& scene_of_model, int trial, double offset) {
  Scene trial_scene = scene_of_model;
  if (trial == 0) return trial_scene;
  trial_scene.seed = scene_of_model.seed + static_cast<std::uint64_t>(trial);
  const int direction = (trial - 1) % 6;
  trial_scene.object.position[direction / 2] = direction % 2 == 0 ? offset : -offset;
  return trial_scene;
}

// What the preview keeps of one trial; as text, the answer of a trial run
// in a child process (core/forked.h).
struct TrialOutcome {
  bool lifted = false;
  std::string reason;
  std::string to_text() const { return (lifted ? "1 " : "0 ") + reason; }
  static TrialOutcome from_text(const std::string& text) {
    TrialOutcome outcome;
    outcome.lifted = text.rfind("1 ", 0) == 0;
    outcome.reason = text.size() > 2 ? text.substr(2) : std::string();
    return outcome;
  }
};

// One preview trial on the model; a diverged simulation is a failed trial.
TrialOutcome simulate_trial(const Scene& trial_scene, const RobotModel& robot, const OrientedCloud& cloud,
                            const PlannedAttempt& plan, const ExecutionOptions& preview_options,
                            const TriangleMesh& model) {
  TrialOutcome outcome;
  try {
    const Attempt attempt = simulate_attempt(trial_scene, robot, cloud, plan, preview_options, &model);
    outcome.lifted = attempt.success;
    outcome.reason = execution_outcome_name(attempt.reason);
  } catch (const WorkError&) {
    outcome.reason = "simulation_diverged";
  }
  return outcome;
}

// The preview (ExecutionOptions::preview): executes candidates in the
// robot's model of the object, best first, passing over those the arm cannot
// execute (skip_infeasible), each preview_trials times, until one lifts in
// every trial or `preview` of them were simulated (a candidate's trials
// end early once it cannot lift more often than the best before it); moves
// the one that lifted in the most trials (the better-ranked among equals) to
// the front of `ranks`, none when none lifted. The options of the real
// attempt, less what records it (trajectory, observer), and a trial ends
// when the object has left the hand (end_when_dropped).
void preview_in_model(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud, Plans& plans,
                      const ExecutionOptions& options, std::vector<int>& ranks, ExecutionResult& result) {
  // The model is triangulated once, when the first candidate to try on it
  // comes up (none may: every candidate infeasible).
  std::optional<TriangleMesh> model;
  const Scene scene_of_model = model_scene(scene, options.preview_density, options.preview_friction);
  ExecutionOptions preview_options = options;
  preview_options.record_trajectory = false;
  preview_options.control_step_observer = nullptr;
  preview_options.end_when_dropped = true;
  int simulated = 0;
  std::size_t best = 0;
  int best_lifts = 0;
  for (std::size_t a = 0; a < ranks.size() && simulated < options.preview; ++a) {
    const PlannedAttempt& plan = plans.of(ranks[a]);
    if (!plan.feasible) {
      // The arm cannot execute it: passed over as skip_infeasible passes it
      // over (and kept when it is the last one). Without skip_infeasible it
      // is the attempt when its turn comes, and no candidate behind it may
      // overtake it.
      if (!options.skip_infeasible) break;
      if (ranks.size() == 1) break;
      result.skipped.push_back({ranks[a], plan.attempt.reason, plan.attempt.detail});
      ranks.erase(ranks.begin() + a);
      --a;
      continue;
    }
    if (!model) model = triangulate_cloud(cloud, TriangulationOptions{});
    if (model->triangles.empty()) return;  // too few or collinear points: no surface to try on
    ++simulated;
    ExecutionResult::Preview preview;
    preview.rank = ranks[a];
    const auto run_trial = [&](int trial) {
      return simulate_trial(preview_trial_scene(scene_of_model, trial, options.preview_offset), robot, cloud, plan,
                            preview_options, *model);
    };
    std::vector<std::optional<TrialOutcome>> outcomes(static_cast<std::size_t>(options.preview_trials));
    for (int trial = 0; trial < options.preview_trials; ++trial) {
      // A candidate behind the best so far is executed first only if it
      // lifts in more trials: once its lifts and the trials left cannot
      // exceed the best's, its remaining trials cannot change the choice.
      if (preview.lifts + (options.preview_trials - trial) <= best_lifts) break;
      if (!outcomes[trial]) {
        // This trial and the next ones, up to preview_jobs, at once in child
        // processes; an outcome the rule above then does not ask for is
        // dropped, so the result is the same for every preview_jobs.
        const int batch = std::min(options.preview_trials - trial, options.preview_jobs);
        const std::vector<std::optional<std::string>> answers =
            run_forked(static_cast<std::size_t>(batch), static_cast<std::size_t>(batch),
                       [&](std::size_t k) { return run_trial(trial + static_cast<int>(k)).to_text(); });
        for (int k = 0; k < batch; ++k)
          if (answers[k]) outcomes[trial + k] = TrialOutcome::from_text(*answers[k]);
        if (!outcomes[trial]) outcomes[trial] = run_trial(trial);
      }
      const TrialOutcome& outcome = *outcomes[trial];
      // The reason shown: trial 0's, until a later trial is the first to fail.
      const bool first_failure = !outcome.lifted && preview.lifts == trial;
      if (trial == 0 || first_failure) preview.reason = outcome.reason;
      ++preview.trials;
      if (outcome.lifted) ++preview.lifts;
    }
    preview.lifted = preview.lifts == options.preview_trials;
    result.previews.push_back(preview);
    if (preview.lifts > best_lifts) {
      best = a;
      best_lifts = preview.lifts;
    }
    if (preview.lifted) break;
  }
  if (best_lifts > 0) std::rotate(ranks.begin(), ranks.begin() + best, ranks.begin() + best + 1);
}

}  // namespace

ExecutionResult execute_grasp(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                              const GraspSet& grasps, const ExecutionOptions& options) {
  options.check();
  const Stopwatch clock;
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
    result.reason = ExecutionOutcome::no_valid_grasp;
    result.detail = "the grasps file has no valid affordance";
    result.sensed_reason = result.reason;
    result.total_time = clock.seconds();
    return result;
  }
  Plans plans(scene, robot, cloud, grasps, options);
  if (options.preview > 0 && options.affordance < 0) preview_in_model(scene, robot, cloud, plans, options, ranks, result);
  const std::size_t most_attempts = options.fallback ? options.max_attempts : 1;
  for (std::size_t a = 0; a < ranks.size() && result.attempts.size() < most_attempts; ++a) {
    const Affordance& affordance = grasps.affordances[ranks[a]];
    Attempt attempt = simulate_attempt(scene, robot, cloud, plans.of(ranks[a]), options, nullptr);
    if (!attempt.simulated && options.skip_infeasible && options.affordance < 0 && a + 1 < ranks.size()) {
      result.skipped.push_back({ranks[a], attempt.reason, attempt.detail});
      continue;
    }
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
  result.total_time = clock.seconds();
  return result;
}

}  // namespace tg
