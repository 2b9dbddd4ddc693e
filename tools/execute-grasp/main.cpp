// execute-grasp SCENE.json CONTACTS.ply GRASPS.json -o RESULT.json
// Executes the best valid grasp affordance on the simulation and writes the
// `result` document (docs/formats/result.md, docs/execution.md).

#include <string>
#include <vector>

#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "execute/grasp_execution.h"
#include "grasp/grasp.h"
#include "approach/approach_planner.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "scene/scene_overrides.h"
#include "sim/pose_recorder.h"

int main(int argc, char** argv) {
  tg::Tool tool("execute-grasp",
                "Plans the hand's approach to the best valid grasp affordance against the contact cloud (OMPL), "
                "executes and lifts it in the simulation, and writes the result.");
  std::string scene_path, cloud_path, grasps_path, output;
  bool no_timings = false;
  tg::ExecutionOptions o;
  tg::SceneOverrides overrides;
  tg::PoseRecordingOptions poses;
  tool.add_input(scene_path, "SCENE", "scene (JSON)");
  tool.add_input(cloud_path, "CONTACTS", "contact cloud (PLY) the planner avoids");
  tool.add_input(grasps_path, "GRASPS", "grasp affordances (JSON, from filter-grasps)");
  tool.add_output(output);
  const tg::OptionList& scene_options = tool.add_options("scene overrides", [&](tg::OptionList& list) {
    tg::declare_seed_and_sensing(list, overrides, "seed of the IK restarts, the planner and the simulation's solver");
  });
  tg::OptionList& options = tg::add_declared(tool, o, "execution options");
  tg::add_pose_recording_options(tool, poses);
  tool.app().add_flag("--no-timings", no_timings, "leave wall-clock times out (byte-identical outputs)");

  return tool.run(argc, argv, [&] {
    // The preset's values for every option not given on the command line or
    // in --params; the recorded tool options show the values used.
    const std::vector<std::string> preset_set =
        tg::apply_preset(o, o.preset, [&](const std::string& key) { return options.given(key); });
    tg::Json tool_options = tool.resolved_options();
    options.record_values(tool_options, preset_set);
    o.check();
    poses.check();
    tg::Scene scene = tg::read_scene(scene_path);
    // One seed for every stochastic step, as in simulate-explore: ODE's
    // solver orders its constraints at random, and a marginal hold can
    // lift with one order and slip with another.
    tg::apply_overrides(overrides, scene_options, scene);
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
