// extract-faces CLOUD.ply -o FACES.json
#include "core/error.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "faces/faces.h"

int main(int argc, char** argv) {
  tg::Tool tool("extract-faces",
                R"(Planar faces of an oriented point cloud by region growing (Sec. IV-B.1), PCL kd-tree.
A neighbour joins a face when its normal is within --angle-threshold of its neighbour's
AND of the face's running normal, and it is within --max-plane-distance of the face's
running plane; members that end farther from the fitted plane normal are released, so
faces stay planar (a cylinder side never becomes one wrapping face). Per face: members,
centroid (mean), normal (least-squares plane fit, oriented like the members), area and
boundary (convex hull of the members projected into the face plane), RMS residual.
Faces are ordered by decreasing area. Details: docs/planning.md.)");
  std::string input, output;
  tg::FaceExtractionOptions options;
  tool.add_input(input, "CLOUD", "oriented cloud (PLY with nx ny nz, or use --estimate-normals)");
  tool.add_output(output, "faces document (JSON; '-' for stdout)");
  tg::add_declared(tool, options, "face extraction options");
  return tool.run(argc, argv, [&] {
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
