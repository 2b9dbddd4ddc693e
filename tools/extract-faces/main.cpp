// extract-faces CLOUD.ply -o FACES.json
#include "core/error.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "faces/faces.h"

int main(int argc, char** argv) {
  tg::Tool tool("extract-faces",
                "Planar faces of an oriented point cloud by region growing (Sec. IV-B.1), PCL kd-tree.\n"
                "A neighbour joins a face when its normal is within --angle-threshold of its neighbour's\n"
                "AND of the face's running normal, and it is within --max-plane-distance of the face's\n"
                "running plane; members that end farther from the fitted plane normal are released, so\n"
                "faces stay planar (a cylinder side never becomes one wrapping face). Per face: members,\n"
                "centroid (mean), normal (least-squares plane fit, oriented like the members), area and\n"
                "boundary (convex hull of the members projected into the face plane), RMS residual.\n"
                "Faces are ordered by decreasing area. Details: docs/planning.md.");
  std::string input, output;
  tg::FaceExtractionOptions options;
  tool.add_input(input, "CLOUD", "oriented cloud (PLY with nx ny nz, or use --estimate-normals)");
  tool.add_output(output, "faces document (JSON; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_option("--neighbours", options.neighbours,
                 "k nearest neighbours per point, the point itself included (used when --radius is 0)")
      ->capture_default_str();
  app.add_option("--radius", options.radius, "when > 0: neighbours are all points within this distance (m)")
      ->capture_default_str();
  app.add_option("--angle-threshold", options.angle_threshold,
                 "largest angle (rad) of a member's normal to its neighbour's and to the face normal")
      ->capture_default_str();
  app.add_option("--min-points", options.min_points, "smallest number of points of a face")->capture_default_str();
  app.add_option("--max-plane-distance", options.max_plane_distance,
                 "largest distance (m) of a member from the face plane")
      ->capture_default_str();
  app.add_flag("--estimate-normals", options.estimate_normals,
               "estimate normals from the geometry (plane fit of --normal-neighbours points, oriented away "
               "from the centroid), replacing any in the cloud");
  app.add_option("--normal-neighbours", options.normal_neighbours,
                 "neighbours (the point included) of the normal estimation")
      ->capture_default_str();
  return tool.run(argc, argv, [&] {
    options.check();
    const tg::OrientedCloud cloud = tg::read_cloud_ply(input);
    tg::FaceSet faces;
    try {
      faces = tg::extract_faces(cloud, options);
    } catch (const tg::InputError& e) {
      throw tg::InputError(input + ": " + e.what());
    }
    faces.source = input;  // faces.options holds the exact option values (CLI11 prints 6 digits)
    tg::write_json(output, tg::faces_to_json(faces));
    return 0;
  });
}
