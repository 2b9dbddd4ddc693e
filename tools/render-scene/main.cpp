// render-scene SCENE.json CONTACTS.ply -o PICTURE.png [--explore-log LOG.json | --robot SNAPSHOT.ply]
// Fig. 4 (a): the scene of an exploration run: the object as the scene places
// it, the contacts, and the robot as that run left it (its explore log's
// final_joint_angles) or from a mesh (snapshot-robot).
#include "core/error.h"
#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "evaluate/cloud_evaluation.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/snapshot.h"
#include "object_mesh/simulation_copy.h"
#include "viz/figures.h"
#include "viz/render.h"

namespace {

// The robot's collision shapes at the joint angles the run's log records
// after its last control step (named, so a log of another robot fails).
tg::TriangleMesh robot_at_end_of_run(const tg::Scene& scene, const std::string& log_path) {
  const tg::JsonDocument log = tg::JsonDocument::read(log_path, "explore-log", 1);
  const auto angles = log.root().find("final_joint_angles");
  if (!angles || angles->is_null()) {
    throw tg::InputError(log_path + ": no final_joint_angles (written by simulate-explore since it records them)");
  }
  const tg::RobotModel robot = tg::load_scene_robot(scene);
  Eigen::VectorXd q = robot.initial_configuration();
  for (int dof = 0; dof < robot.dof_count(); ++dof) q[dof] = angles->at(robot.dof_joint(dof).name).number();
  const std::vector<Eigen::Isometry3d> X_WL =
      tg::link_poses(robot, tg::base_pose(scene.robot.base_position, scene.robot.base_yaw), q);
  return tg::robot_mesh(robot, X_WL).mesh;
}

// "the robot after control step N of this run", from the log's statistics.
std::string end_of_run_title(const std::string& log_path) {
  const tg::JsonDocument log = tg::JsonDocument::read(log_path, "explore-log", 1);
  return "the robot after control step " + std::to_string(log.root().at("statistics").at("control_steps").integer()) +
         " of this exploration";
}

}  // namespace

int main(int argc, char** argv) {
  tg::Tool tool("render-scene",
                "Picture of an exploration run (Fig. 4 (a)): the object posed by the scene, the contacts, and the\n"
                "robot at the end of the run (--explore-log) or from a mesh (--robot, snapshot-robot), as PNG (or\n"
                "SVG), drawn by gnuplot.");
  std::string scene_path, contacts_path, robot_path, log_path, output, gnuplot = "gnuplot";
  std::size_t max_triangles = 20000;
  tg::ViewOptions view;
  view.elevation_deg = 70.0;
  view.azimuth_deg = 25.0;
  tool.add_input(scene_path, "SCENE", "scene document");
  tool.add_input(contacts_path, "CONTACTS", "contact cloud (PLY)");
  tool.add_output(output, "picture (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  CLI::Option* robot_option =
      app.add_option("--robot", robot_path, "mesh of the robot in the world (PLY, e.g. from snapshot-robot)");
  app.add_option("--explore-log", log_path,
                 "explore log of the run (simulate-explore --log): draws the robot at its final_joint_angles")
      ->excludes(robot_option);
  app.add_option("--max-triangles", max_triangles,
                 "draw the object simplified to at most this many triangles (gnuplot draws each as a polygon)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(4), std::size_t(1000000)));
  tg::add_view_options(tool, view);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    view.check();
    if (view.title.empty() && !log_path.empty()) view.title = end_of_run_title(log_path);
    const tg::Scene scene = tg::read_scene(scene_path);
    tg::TriangleMesh object_M = tg::read_mesh(scene.object.mesh);
    if (object_M.triangle_count() > max_triangles) {
      object_M = tg::cached_simplification(object_M, max_triangles, scene.object.mesh);
    }
    const tg::TriangleMesh object_W = tg::posed_object_mesh(object_M, scene.object);
    const tg::TriangleMesh robot_W = !log_path.empty()    ? robot_at_end_of_run(scene, log_path)
                                     : robot_path.empty() ? tg::TriangleMesh()
                                                          : tg::read_mesh(robot_path);
    const tg::OrientedCloud contacts = tg::read_cloud_ply(contacts_path);
    tg::render_picture(tg::scene_picture(robot_W, object_W, contacts), view, output, gnuplot);
    return 0;
  });
}
