// render-scene SCENE.json CONTACTS.ply -o PICTURE.png [--robot SNAPSHOT.ply]
// Fig. 4 (a): the scene during exploration: the object as the scene places
// it, the robot (a snapshot-robot mesh) and the contacts.
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "evaluate/cloud_evaluation.h"
#include "scene/scene.h"
#include "surface/simplify.h"
#include "viz/figures.h"
#include "viz/render.h"

int main(int argc, char** argv) {
  tg::Tool tool("render-scene",
                "Picture of the scene during exploration (Fig. 4 (a)): the object posed by the scene, the robot\n"
                "from a mesh (snapshot-robot) and the contacts, as PNG (or SVG), drawn by gnuplot.");
  std::string scene_path, contacts_path, robot_path, output, gnuplot = "gnuplot";
  std::size_t max_triangles = 20000;
  tg::ViewOptions view;
  view.elevation_deg = 70.0;
  view.azimuth_deg = 25.0;
  tool.add_input(scene_path, "SCENE", "scene document");
  tool.add_input(contacts_path, "CONTACTS", "contact cloud (PLY)");
  tool.add_output(output, "picture (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  app.add_option("--robot", robot_path, "mesh of the robot in the world (PLY, e.g. from snapshot-robot)");
  app.add_option("--max-triangles", max_triangles,
                 "draw the object simplified to at most this many triangles (gnuplot draws each as a polygon)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(4), std::size_t(1000000)));
  tg::add_view_options(tool, view);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    view.check();
    const tg::Scene scene = tg::read_scene(scene_path);
    tg::TriangleMesh object_M = tg::read_mesh(scene.object.mesh);
    if (object_M.triangle_count() > max_triangles) {
      tg::SimplifyOptions simplify;
      simplify.target_triangles = max_triangles;
      object_M = tg::simplify_mesh(object_M, simplify, scene.object.mesh);
    }
    const tg::TriangleMesh object_W = tg::posed_object_mesh(object_M, scene.object);
    const tg::TriangleMesh robot_W = robot_path.empty() ? tg::TriangleMesh() : tg::read_mesh(robot_path);
    const tg::OrientedCloud contacts = tg::read_cloud_ply(contacts_path);
    tg::render_picture(tg::scene_picture(robot_W, object_W, contacts), view, output, gnuplot);
    return 0;
  });
}
