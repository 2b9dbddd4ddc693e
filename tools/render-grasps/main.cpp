// render-grasps CLOUD.ply FACES.json GRASPS.json -o PICTURE.png [--show candidates|best]
// Fig. 4 (c): the six best candidate face pairs coloured by rank (red, green,
// blue, magenta, cyan, yellow), their centres as black dots joined by lines;
// Fig. 4 (d): the best grasp with its finger targets and TCP target.
#include "core/error.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "viz/figures.h"
#include "viz/render.h"

int main(int argc, char** argv) {
  tg::Tool tool("render-grasps",
                "Pictures of grasp affordances (Fig. 4): --show candidates draws the --count best face pairs\n"
                "coloured by rank (red, green, blue, magenta, cyan, yellow), face centres as black dots joined\n"
                "by a line of the pair's colour; --show best draws the best valid affordance with the thumb\n"
                "target, the finger targets (purple), the TCP target (red) and the approach line.");
  std::string cloud_path, faces_path, grasps_path, output, gnuplot = "gnuplot", show = "candidates";
  int count = 6;
  bool valid_only = false;
  tg::ViewOptions view;
  tool.add_input(cloud_path, "CLOUD", "the contact cloud the faces were extracted from (PLY)");
  tool.add_input(faces_path, "FACES", "faces document (extract-faces)");
  tool.add_input(grasps_path, "GRASPS", "grasps document (filter-grasps)");
  tool.add_output(output, "picture (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  app.add_option("--show", show, "candidates (Fig. 4 c) or best (Fig. 4 d)")
      ->capture_default_str()
      ->check(CLI::IsMember({"candidates", "best"}));
  app.add_option("--count", count, "face pairs drawn by --show candidates (1 to 6, one rank colour each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 6));
  app.add_flag("--valid-only", valid_only, "draw only valid affordances (score >= 4) as candidates");
  tg::add_view_options(tool, view);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    view.check();
    const tg::OrientedCloud cloud = tg::read_cloud_ply(cloud_path);
    const tg::FaceSet faces = tg::read_faces(faces_path);
    const tg::GraspSet grasps = tg::read_grasps(grasps_path);
    tg::require_input(faces.point_count == cloud.size(), faces_path,
                      "was extracted from a cloud of " + std::to_string(faces.point_count) + " points, " +
                          cloud_path + " has " + std::to_string(cloud.size()));
    const tg::Picture picture = show == "best" ? tg::best_grasp_picture(cloud, faces, grasps, faces_path)
                                               : tg::candidates_picture(cloud, faces, grasps, count, valid_only, faces_path);
    tg::render_picture(picture, view, output, gnuplot);
    return 0;
  });
}
