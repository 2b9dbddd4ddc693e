// snapshot-robot SCENE -o SNAPSHOT.ply [--joint NAME=ANGLE]... [--closure C] [--steps N] [--no-object] [--ascii]
// The robot's collision shapes as simulated (capsules, boxes) and the object,
// as one coloured PLY mesh to open in MeshLab: the initial configuration, a
// given joint configuration, or the state after N control steps of the touch
// demo (every RCP heads for the object centre; lib/sim/demo.h).

#include <cstdlib>

#include "core/error.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/demo.h"
#include "sim/simulation.h"
#include "sim/snapshot.h"

int main(int argc, char** argv) {
  tg::Tool tool("snapshot-robot",
                "Writes the robot (collision shapes as simulated) and the object of a scene as a coloured PLY "
                "mesh: at the initial configuration, with joints set, or after --steps N control steps of the "
                "touch demo.");
  std::string scene_path;
  std::string output_path;
  std::vector<std::string> joints;
  double closure = -1.0;
  long steps = 0;
  bool ascii = false;
  tg::SnapshotOptions snapshot;
  tg::TouchDemoOptions demo;
  tool.add_input(scene_path, "SCENE", "scene (JSON, docs/formats/scene.md)");
  tool.add_output(output_path, "snapshot mesh (PLY with vertex colours; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_option("--joint", joints,
                 "NAME=ANGLE (rad): set a joint of the initial configuration before anything else; repeatable");
  app.add_option("--closure", closure,
                 "set every finger between open (0) and closed (1); negative keeps the configuration's fingers")
      ->capture_default_str();
  app.add_option("--steps", steps, "control steps of the touch demo to simulate before the snapshot")
      ->capture_default_str();
  tool.add_options("snapshot options", [&](tg::OptionList& list) {
    tg::declare_options(list, demo);
    tg::declare_options(list, snapshot);
  });
  app.add_flag("--ascii", ascii, "write ascii PLY instead of binary_little_endian");

  return tool.run(argc, argv, [&] {
    tg::require_input(steps >= 0, "option --steps", "must be >= 0, got " + std::to_string(steps));
    tg::require_input(closure <= 1.0, "option --closure", "must be <= 1, got " + tg::number_text(closure));
    const tg::Scene scene = tg::read_scene(scene_path);
    const tg::RobotModel robot = tg::load_scene_robot(scene);
    Eigen::VectorXd q = robot.initial_configuration();
    for (const std::string& entry : joints) {
      const std::size_t equals = entry.find('=');
      tg::require_input(equals != std::string::npos, "option --joint " + entry, "expected NAME=ANGLE");
      const std::string name = entry.substr(0, equals);
      const int dof = robot.find_dof(name);
      tg::require_input(dof >= 0, "option --joint " + entry, "no revolute joint \"" + name + "\" in " + robot.urdf_path());
      char* end = nullptr;
      const std::string value = entry.substr(equals + 1);
      const double angle = std::strtod(value.c_str(), &end);
      tg::require_input(!value.empty() && end != nullptr && *end == '\0', "option --joint " + entry, "angle is not a number");
      const tg::RobotJoint& joint = robot.dof_joint(dof);
      tg::require_input(angle >= joint.lower && angle <= joint.upper, "option --joint " + entry,
                        "angle outside the joint's limits [" + std::to_string(joint.lower) + ", " +
                            std::to_string(joint.upper) + "]");
      q[dof] = angle;
    }
    if (closure >= 0.0) q = robot.with_fingers(q, closure);
    tg::Simulation sim(scene, robot, tg::SimulationOptions{});
    sim.set_configuration(q);
    tg::run_touch_demo(sim, steps, demo);
    const tg::ColoredMesh picture = tg::robot_mesh(sim, snapshot);
    tg::write_mesh_ply(picture.mesh, output_path, ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian,
                       {}, picture.colors);
    return 0;
  });
}
