// simulate-explore SCENE.json -o CONTACTS.ply [--steps 2000] [--seed S] [--log LOG.json]
//                  [--no-gap-sources] [--no-isolated-charges] [--params FILE] [every option]
// Tactile exploration of the scene's object by the dynamic potential field
// (paper Sec. IV-A) in the ODE simulation; writes the oriented contact cloud
// (PLY with sensor and step per point) and, with --log, the explore-log.

#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/stopwatch.h"
#include "core/tool.h"
#include "explore/estimate.h"
#include "explore/explorer.h"
#include "faces/faces.h"
#include "grasp/planner.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "scene/scene_overrides.h"
#include "sim/pose_recorder.h"

int main(int argc, char** argv) {
  tg::Tool tool("simulate-explore",
                "Tactile exploration of the scene's object by a dynamic potential field in the ODE simulation "
                "(Bierbaum et al. 2009, Sec. IV-A). Writes the oriented contact cloud (PLY with sensor and "
                "control step per point) and, with --log, the explore-log (JSON).");
  std::string scene_path, output_path, log_path, at_steps_path;
  bool ascii = false;
  // 6, not 3, since 18 Dec 2026: on 168 development runs the best candidate
  // then lifts 118 against 109 (+16 / -7), for about 10 % more steps
  // (docs/exploration.md, "A field that runs dry").
  int until_affordances = 6;
  tg::ExplorerOptions o;
  tg::SceneOverrides overrides;
  tg::PoseRecordingOptions poses;
  tool.add_input(scene_path, "SCENE", "scene (JSON, format scene)");
  tool.add_output(output_path, "contact cloud (PLY; '-' for stdout)");
  const tg::OptionList& scene_options = tool.add_options("scene overrides", [&](tg::OptionList& list) {
    tg::declare_seed_and_sensing(list, overrides, "seed of the rough estimate's error");
    tg::declare_estimate_and_sensor(list, overrides);
  });
  tool.app().add_option("--log", log_path, "write the explore-log (JSON) here")->type_name("LOG.json");
  tg::add_pose_recording_options(tool, poses);
  tool.app().add_flag("--ascii", ascii, "write the cloud as ascii PLY (default binary_little_endian)");
  tg::add_declared(tool, o, "explorer options");
  tool.app()
      .add_option("--until-affordances", until_affordances,
                  "adaptive budget (--max-steps): valid affordances the cloud must give to stop")
      ->check(CLI::Range(1, 1000000));
  tool.app().add_option("--output-at-steps", at_steps_path,
                        "also write the cloud as it was after --steps (PLY; the fixed budget's cloud when "
                        "--max-steps went on)")
      ->type_name("FILE");

  return tool.run(argc, argv, [&] {
    poses.check();
    tg::Scene scene = tg::read_scene(scene_path);
    tg::apply_overrides(overrides, scene_options, scene);
    const tg::RobotModel robot = tg::load_scene_robot(scene);
    const tg::TriangleMesh mesh_M = tg::read_mesh(scene.object.mesh);
    // The mesh's bounding box becomes the rough estimate; the controller never sees the mesh itself.
    const tg::ObjectEstimate estimate = tg::rough_estimate(scene, mesh_M, scene.seed);

    const bool show_progress = tg::stderr_is_terminal();
    const tg::Stopwatch since_start;
    tg::Stopwatch since_print;
    // The robot's joint angles after the last control step, for the log:
    // the picture of the run (render-scene --explore-log) shows it there.
    Eigen::VectorXd final_angles;
    tg::PoseRecorder pose_recorder(robot, "simulate-explore", poses.every);
    const tg::ExplorationProgress progress = [&](const tg::ExplorationCounts& c, const tg::Simulation& sim) {
      final_angles = sim.joint_angles();
      if (!poses.path.empty()) pose_recorder.observe(sim);
      if (!show_progress) return;
      if (since_print.seconds() < 0.25 && c.step != static_cast<std::uint32_t>(o.steps)) return;
      since_print.restart();
      const double seconds = since_start.seconds();
      std::fprintf(stderr, "\rsimulate-explore: step %u/%d  contacts %zu  %.0f steps/s   ", c.step, o.steps,
                   c.contacts, seconds > 0.0 ? c.step / seconds : 0.0);
      std::fflush(stderr);
    };
    // The adaptive budget's test: the planning stages with their default
    // parameters on the cloud so far (the cloud alone, what the robot sensed).
    // The hand's filters and geometry come with the robot (the scene's profile).
    const tg::CloudTest enough = [&](const tg::OrientedCloud& cloud) {
      tg::CloudVerdict verdict;
      try {
        verdict.count = tg::plan_grasps_from_cloud(cloud, robot.hand()).valid_count();
      } catch (const tg::InputError&) {
        verdict.count = 0;  // too few points to grow faces or patches from
      }
      verdict.enough = verdict.count >= static_cast<std::size_t>(until_affordances);
      return verdict;
    };
    const tg::ExplorationResult result = tg::explore_object(scene, robot, mesh_M, estimate, o, progress, enough);
    if (show_progress) std::fprintf(stderr, "\n");
    if (result.status != tg::ExplorationStatus::completed) std::fprintf(stderr, "simulate-explore: warning: %s\n", result.message.c_str());
    if (!result.budget_checks.empty()) {
      const tg::BudgetCheck& last = result.budget_checks.back();
      if (last.enough) {
        std::fprintf(stderr, "simulate-explore: adaptive budget: stopped at step %u (%zu valid affordances)\n",
                     result.steps_done, last.count);
      } else {
        std::fprintf(stderr,
                     "simulate-explore: adaptive budget: ran to step %u; the last look, at step %u, found %zu valid "
                     "affordances of %d wanted\n",
                     result.steps_done, last.step, last.count, until_affordances);
      }
    }
    if (result.physics_recoveries > 0) {
      std::fprintf(stderr,
                   "simulate-explore: warning: the physics watchdog caught %ld step(s); each was solved again from "
                   "rest (statistics/physics_recoveries in the log)\n",
                   result.physics_recoveries);
    }

    tg::write_cloud_ply(result.cloud, output_path,
                        ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    if (!at_steps_path.empty()) {
      tg::write_cloud_ply(result.cloud_at_steps, at_steps_path,
                          ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    }
    if (!poses.path.empty()) tg::write_poses(poses.path, pose_recorder.recording());
    if (!log_path.empty()) {
      tg::Json options = tool.resolved_options();
      options["seed"] = scene.seed;
      tg::Json log = tg::explore_log_to_json(result, o, options, tg::scene_to_json(scene));
      tg::Json joints = tg::Json::object();
      for (int dof = 0; dof < final_angles.size(); ++dof) joints[robot.dof_joint(dof).name] = final_angles[dof];
      log["final_joint_angles"] = joints;
      tg::write_json(log_path, log);
    }
    return 0;
  });
}
