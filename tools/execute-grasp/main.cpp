// execute-grasp SCENE.json CONTACTS.ply GRASPS.json -o RESULT.json
// Executes the best valid grasp affordance on the simulation and writes the
// `result` document (docs/formats/result.md, docs/execution.md).

#include <algorithm>
#include <string>
#include <vector>

#include "core/ply_io.h"
#include "core/tool.h"
#include "execute/grasp_execution.h"
#include "grasp/grasp.h"
#include "hand/hand_profile.h"
#include "plan/approach_planner.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/pose_recorder.h"

int main(int argc, char** argv) {
  tg::Tool tool("execute-grasp",
                "Plans the hand's approach to the best valid grasp affordance against the contact cloud (OMPL), "
                "executes and lifts it in the simulation, and writes the result.");
  std::string scene_path, cloud_path, grasps_path, output;
  std::uint64_t seed = 1;
  bool no_timings = false;
  bool ideal_sensing = false;
  tg::ExecutionOptions o;
  tg::PoseRecordingOptions poses;
  tool.add_input(scene_path, "SCENE", "scene (JSON)");
  tool.add_input(cloud_path, "CONTACTS", "contact cloud (PLY) the planner avoids");
  tool.add_input(grasps_path, "GRASPS", "grasp affordances (JSON, from filter-grasps)");
  tool.add_output(output);
  CLI::Option* seed_option = tool.add_seed(seed);
  seed_option->description(
      "seed of the IK restarts, the planner and the simulation's solver (overrides the scene's seed when given; "
      "default: the scene's seed)");
  CLI::App& app = tool.app();
  app.add_option("--preset", o.preset,
                 "default: the executor with its improvements; paper: Sec. IV-B.3 as written (docs/execution.md); "
                 "options given explicitly override the preset's")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  app.add_option("--affordance", o.affordance, "rank of the affordance to execute (0 = best); -1: best valid")
      ->capture_default_str();
  app.add_flag("--fallback", o.fallback,
               "on a sensed failure (never the ground truth's), try the next valid affordances in rank order");
  app.add_option("--max-attempts", o.max_attempts, "most attempts with --fallback")->capture_default_str();
  app.add_option("--plan-approach", o.plan_approach,
                 "plan the approach with OMPL against the cloud (false: the TCP's source runs straight to the goal, as "
                 "in the paper)")
      ->capture_default_str();
  app.add_option("--planner", o.planner.planner,
                 "OMPL planner: rrtconnect, rrt, rrtstar, informedrrtstar, prm, prmstar, lazyprm, bitstar, kpiece, "
                 "bkpiece, est, sbl")
      ->capture_default_str();
  app.add_option("--plan-time", o.planner.time_limit, "planning time bound (s)")->capture_default_str();
  app.add_flag("--optimize", o.planner.optimize,
               "asymptotically optimal planners use the whole --plan-time instead of stopping at the first path");
  app.add_option("--simplify-rounds", o.planner.simplify_rounds, "path simplification rounds (0 = none)")
      ->capture_default_str();
  app.add_option("--rotation-weight", o.planner.rotation_weight, "m per rad in the SE(3) metric")
      ->capture_default_str();
  app.add_option("--motion-resolution", o.planner.motion_resolution, "largest step between checked states")
      ->capture_default_str();
  app.add_option("--bounds-padding", o.planner.bounds_padding, "planning box around start and goal (m)")
      ->capture_default_str();
  app.add_option("--safety-margin", o.collision.safety_margin, "smallest hand-to-cloud distance (m)")
      ->capture_default_str();
  app.add_option("--inside-test", o.collision.inside_test, "refuse poses inside the cloud by its normals")
      ->capture_default_str();
  app.add_option("--inside-neighbours", o.collision.inside_neighbours, "neighbours voting in the inside test")
      ->capture_default_str();
  app.add_option("--align-pinch", o.align_pinch,
                 "shift the TCP goal so the hand's pinch point, not the TCP, is on the approach line")
      ->capture_default_str();
  app.add_option("--pinch-closure", o.pinch_closure,
                 "finger closure at which the pinch point and direction are taken (-1: where the hand spans the grasp's width)")
      ->capture_default_str();
  app.add_option("--pinch-width-margin", o.pinch_width_margin,
                 "m added to the grasp's width for --pinch-closure -1")
      ->capture_default_str();
  app.add_option("--opposed-targets", o.opposed_targets,
                 "put thumb and fingers opposite each other across the grasp centre (false: at the two face centres, "
                 "as the paper does)")
      ->capture_default_str();
  app.add_option("--swap-thumb", o.swap_thumb,
                 "when the grasp's goal fails before the simulation, try the hand turned 180 degrees about the "
                 "approach (thumb on the other face)")
      ->capture_default_str();
  app.add_option("--swap-before-unturned", o.swap_before_unturned,
                 "try the swapped turned pinch before the unswapped paper orientation")
      ->capture_default_str();
  app.add_option("--max-roll", o.max_roll,
                 "rad: when no goal is usable, also roll the hand about the palm normal up to this (0: never)")
      ->capture_default_str();
  app.add_option("--roll-step", o.roll_step, "rad between the tried rolls")->capture_default_str();
  app.add_option("--check-path-reachability", o.check_path_reachability, "IK along the planned path too")
      ->capture_default_str();
  app.add_option("--path-reachability-step", o.path_reachability_step, "TCP travel between IK checks (m)")
      ->capture_default_str();
  app.add_option("--path-speed", o.path_speed, "speed of the attractive source along the path (m/s)")
      ->capture_default_str();
  app.add_option("--path-lead", o.path_lead, "largest lead of that source over the TCP (m)")->capture_default_str();
  app.add_option("--tcp-max-speed", o.tcp_max_speed, "m/s")->capture_default_str();
  app.add_option("--fingertip-max-speed", o.fingertip_max_speed, "m/s")->capture_default_str();
  app.add_option("--control-gain", o.control_gain, "gain of the attractive sources")->capture_default_str();
  app.add_option("--control-softening", o.control_softening, "softening of the attractive potential (m)")
      ->capture_default_str();
  app.add_option("--saturation-force", o.saturation_force, "field force below which the speed falls")
      ->capture_default_str();
  app.add_option("--repulsive-gain", o.repulsive_gain, "gain of the repulsive sources at the contacts")
      ->capture_default_str();
  app.add_option("--tcp-repulsive-range", o.tcp_repulsive_range, "m")->capture_default_str();
  app.add_option("--fingertip-repulsive-range", o.fingertip_repulsive_range, "m")->capture_default_str();
  app.add_option("--target-plane-tolerance", o.target_plane_tolerance,
                 "repulsive sources this close to a target face plane are deleted (m)")
      ->capture_default_str();
  app.add_option("--near-distance", o.near_distance, "TCP this close to its goal starts the fingers (m)")
      ->capture_default_str();
  app.add_option("--finger-reach-distance", o.finger_reach_distance, "fingertip this close to its target is there (m)")
      ->capture_default_str();
  app.add_option("--preshape-time", o.preshape_time, "most time for the fingertips to reach their targets (s)")
      ->capture_default_str();
  app.add_option("--close-speed", o.close_speed, "finger closure per second while closing")->capture_default_str();
  app.add_option("--squeeze-thumb", o.squeeze_thumb,
                 "squeeze the thumb by its RCP actuator (false: close its joints until it touches, then fully)")
      ->capture_default_str();
  app.add_option("--squeeze-force", o.squeeze_force, "N, force bound of the squeeze (fingertip RCP actuators)")
      ->capture_default_str();
  app.add_option("--squeeze-speed", o.squeeze_speed, "m/s, commanded fingertip RCP speed while squeezing")
      ->capture_default_str();
  app.add_option("--squeeze-overshoot", o.squeeze_overshoot,
                 "m, squeeze aim past a finger's target along the pinch direction")
      ->capture_default_str();
  app.add_option("--squeeze-fingers", o.squeeze_fingers,
                 "squeeze the touching opposing fingers by their RCP actuators too (false: by their joints)")
      ->capture_default_str();
  app.add_option("--balance-squeeze", o.balance_squeeze,
                 "opposing fingers share the thumb's squeeze force (false: each presses with --squeeze-force)")
      ->capture_default_str();
  app.add_option("--fingertip-stiffness", o.fingertip_stiffness,
                 "N/m per contact point: compliant fingertip contacts with the object (0: off, rigid)")
      ->capture_default_str();
  app.add_option("--fingertip-damping", o.fingertip_damping, "N s/m of the compliant fingertip contacts")
      ->capture_default_str();
  app.add_option("--off-face-angle", o.off_face_angle,
                 "rad: an opposing finger that first touches where the object's normal is farther than this from "
                 "its face's is opened and left out (pi: never)")
      ->capture_default_str();
  app.add_option("--squeeze-from-touch", o.squeeze_from_touch,
                 "a squeezed finger aims past where it touched along the pinch direction (false: past its target)")
      ->capture_default_str();
  app.add_option("--grasp-depth", o.grasp_depth, "m, TCP moved from the planned goal towards the grasp centre")
      ->capture_default_str();
  app.add_option("--palm-shift", o.palm_shift, "m, TCP moved from the planned goal along the TCP y axis")
      ->capture_default_str();
  app.add_option("--hold-before-release", o.hold_before_release, "s")->capture_default_str();
  app.add_option("--unload-before-release", o.unload_before_release,
                 "during that hold, the TCP gives way to the hand's net push on the object (wrist force sensor)")
      ->capture_default_str();
  app.add_option("--unload-gain", o.unload_gain, "m/s of giving way per N of push")->capture_default_str();
  app.add_option("--unload-max-speed", o.unload_max_speed, "m/s")->capture_default_str();
  app.add_option("--approach-timeout", o.approach_timeout, "s")->capture_default_str();
  app.add_option("--abort-on-approach-collision", o.abort_on_approach_collision,
                 "stop with collision_on_approach when a tactile sensor feels the object on the path")
      ->capture_default_str();
  app.add_option("--approach-stall-time", o.approach_stall_time,
                 "s: stop with approach_blocked when the TCP moves slower than --approach-stall-ratio of its command "
                 "this long (0: never)")
      ->capture_default_str();
  app.add_option("--approach-stall-ratio", o.approach_stall_ratio, "fraction of the commanded TCP speed")
      ->capture_default_str();
  app.add_option("--approach-stall-min-speed", o.approach_stall_min_speed,
                 "m/s: slower commands are not judged")
      ->capture_default_str();
  app.add_option("--wrist-force-noise", o.wrist_force_noise,
                 "N, standard deviation per axis and control step of the modelled wrist force sensor")
      ->capture_default_str();
  app.add_option("--sensed-min-load", o.sensed_min_load,
                 "N: least vertical wrist load after the lift of a sensed hold")
      ->capture_default_str();
  app.add_option("--sensed-load-window", o.sensed_load_window, "s over which wrist readings are averaged")
      ->capture_default_str();
  app.add_option("--lift-height", o.lift_height, "m (0: no lift)")->capture_default_str();
  app.add_option("--lift-speed", o.lift_speed, "m/s")->capture_default_str();
  app.add_option("--hold-time", o.hold_time, "holding after the lift (s)")->capture_default_str();
  app.add_option("--lift-ratio", o.lift_ratio, "success: object rise >= ratio * lift height")->capture_default_str();
  app.add_option("--record-trajectory", o.record_trajectory, "object and TCP pose at every control step")
      ->capture_default_str();
  app.add_flag("--ideal-sensing", ideal_sensing,
               "exact contacts instead of the scene's tactile sensor model (docs/robot.md), for ablation");
  tg::add_pose_recording_options(tool, poses);
  app.add_flag("--no-timings", no_timings, "leave wall-clock times out (byte-identical outputs)");

  return tool.run(argc, argv, [&] {
    // The preset's values for every option not given on the command line or
    // in --params; the recorded tool options show the values used.
    const auto option_name = [](std::string key) {
      std::replace(key.begin(), key.end(), '_', '-');
      return "--" + key;
    };
    const std::vector<std::string> preset_set = tg::apply_preset(o, o.preset, [&](const std::string& key) {
      const CLI::Option* option = app.get_option_no_throw(option_name(key));
      return option != nullptr && option->count() > 0;
    });
    tg::Json tool_options = tool.resolved_options();
    const tg::Json resolved = o.to_json();
    for (const std::string& key : preset_set) tool_options[option_name(key).substr(2)] = resolved[key];
    o.check();
    poses.check();
    tg::Scene scene = tg::read_scene(scene_path);
    // One seed for every stochastic step, as in simulate-explore: ODE's
    // solver orders its constraints at random, and a marginal hold can
    // lift with one order and slip with another.
    if (seed_option->count() > 0) scene.seed = seed;
    if (ideal_sensing) scene.sensor_model.ideal = true;
    o.ik.seed = scene.seed;
    tg::seed_planner(scene.seed);
    const tg::OrientedCloud cloud = tg::read_cloud_ply(cloud_path);
    const tg::GraspSet grasps = tg::read_grasps(grasps_path);
    const tg::RobotModel robot = tg::load_scene_robot(scene);
    tg::PoseRecorder pose_recorder(robot, "execute-grasp", poses.every);
    if (!poses.path.empty()) o.control_step_observer = [&](const tg::Simulation& sim) { pose_recorder.observe(sim); };
    const tg::ExecutionResult result = tg::execute_grasp(scene, robot, cloud, grasps, o);
    if (!poses.path.empty()) tg::write_poses(poses.path, pose_recorder.recording());
    const tg::Json inputs = {{"scene", scene_path}, {"contacts", cloud_path}, {"grasps", grasps_path}};
    tg::write_json(output, tg::result_to_json(result, o, inputs, tool_options, !no_timings));
    return 0;
  });
}
