#pragma once
// The pictures of the paper's Fig. 4 and the plots of Fig. 5, built from the
// stages' own types (read with their own readers: read_cloud_ply,
// read_faces, read_grasps), so there is one reader per format:
//   (a) scene_picture       robot and object during exploration, with the contacts
//   (b) cloud_picture       the final contact cloud, shaded by its normals
//   (c) candidates_picture  the best face pairs coloured by rank (red, green,
//                           blue, magenta, cyan, yellow), face centres as black
//                           dots joined by a line of the pair's colour
//   (d) best_grasp_picture  the best valid affordance: finger targets (purple),
//                           thumb target, TCP target (red), approach line
// and coverage_plot, coverage over control steps from cloud-report documents.

#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "viz/charts.h"
#include "viz/picture.h"

namespace tg {

struct FigureColors {
  Rgb cloud{150, 150, 150};        // contacts that belong to no highlighted face
  Rgb contacts{220, 40, 30};       // contacts in the scene picture
  Rgb robot{120, 140, 170};
  Rgb object{215, 190, 140};
  Rgb face_centre{0, 0, 0};        // the paper's black dots
  Rgb finger_target{140, 0, 200};  // the paper's purple dots
  Rgb thumb_target{90, 0, 130};
  Rgb tcp_target{230, 0, 0};       // the paper's red dot
  Rgb grasp_centre{0, 0, 0};
};

// (a) `robot` may be empty (no snapshot); the object mesh is in the world.
Picture scene_picture(const TriangleMesh& robot_W, const TriangleMesh& object_W, const OrientedCloud& contacts_W,
                      const FigureColors& colors = {});
// (b)
Picture cloud_picture(const OrientedCloud& cloud_W, const FigureColors& colors = {});
// (c) the first `count` affordances of `grasps` (sorted by score); with
// valid_only, only valid ones. Throws InputError (naming faces_source) when a
// face member index lies outside the cloud or an affordance names a face
// that `faces` does not hold.
Picture candidates_picture(const OrientedCloud& cloud_W, const FaceSet& faces, const GraspSet& grasps, int count,
                           bool valid_only, const std::string& faces_source, const FigureColors& colors = {});
// (d) the first valid affordance; a picture of the bare cloud when there is
// none (a valid, empty result). Same errors as (c).
Picture best_grasp_picture(const OrientedCloud& cloud_W, const FaceSet& faces, const GraspSet& grasps,
                           const std::string& faces_source, const FigureColors& colors = {});
// True when `grasps` holds a valid affordance (the best grasp picture shows one).
bool has_valid_grasp(const GraspSet& grasps);

// One series per cloud-report document (format "cloud-report", version 1):
// its coverage_curve as [step, coverage]; labels name the series.
// InputError naming the document when it has no curve (a cloud without
// steps); a report of no contacts at all is a flat curve at 0.
LinePlot coverage_plot(const std::vector<JsonDocument>& reports, const std::vector<std::string>& labels);
// Reads a cloud-report document (the format of lib/evaluate's writer).
JsonDocument read_cloud_report(const std::string& path);

}  // namespace tg
