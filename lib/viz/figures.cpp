#include "viz/figures.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/error.h"

namespace tg {

namespace {

std::string fixed(double value, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

const Face& face_by_id(const FaceSet& faces, int id, const std::string& source) {
  for (const Face& face : faces.faces) {
    if (face.id == id) return face;
  }
  throw InputError(source + ": no face with id " + std::to_string(id) + " (named by the grasps)");
}

void check_members(const Face& face, const OrientedCloud& cloud, const std::string& source) {
  for (int member : face.members) {
    require_input(member >= 0 && static_cast<std::size_t>(member) < cloud.size(), source,
                  "face " + std::to_string(face.id) + ": member index " + std::to_string(member) +
                      " outside the cloud of " + std::to_string(cloud.size()) + " points (is it the faces' cloud?)");
  }
}

// Points of `cloud` split by a colour per point (-1: the background colour),
// one add_points call per colour, so each keeps its normal shading.
void add_coloured_cloud(Picture& picture, const OrientedCloud& cloud, const std::vector<int>& colour_of_point,
                        const std::vector<Rgb>& palette, Rgb background, double highlighted_radius) {
  std::map<int, std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>>> groups;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& group = groups[colour_of_point[i]];
    group.first.push_back(cloud.positions[i]);
    if (cloud.has_normals()) group.second.push_back(cloud.normals[i]);
  }
  for (const auto& [colour, group] : groups) {
    if (colour < 0) picture.add_points(group.first, group.second, background, 0.8);
    else picture.add_points(group.first, group.second, palette[static_cast<std::size_t>(colour)], highlighted_radius);
  }
}

}  // namespace

Picture scene_picture(const TriangleMesh& robot_W, const TriangleMesh& object_W, const OrientedCloud& contacts_W,
                      const FigureColors& colors) {
  Picture picture;
  if (!robot_W.empty()) picture.add_mesh(robot_W, colors.robot);
  picture.add_mesh(object_W, colors.object);
  // Contacts sized by the object (1.5% of its extent), not by the whole
  // picture, which with the robot is ten times larger; but never below 0.4%
  // of the picture, so they stay visible next to the robot.
  Eigen::Vector3d object_min, object_max, all_min, all_max;
  bounding_box(object_W, object_min, object_max);
  picture.bounds(all_min, all_max);
  const double object_extent = (object_max - object_min).maxCoeff();
  const double picture_extent = std::max((all_max - all_min).maxCoeff(), 1e-3);
  const double radius = std::max(0.015 * object_extent, 0.004 * picture_extent);
  const double factor = radius / (kDefaultPointRadiusShare * picture_extent);
  // No normal shading: the contacts must stand out against the object.
  picture.add_points(contacts_W.positions, {}, colors.contacts, factor);
  if (!robot_W.empty()) picture.add_legend("robot", colors.robot);
  picture.add_legend("object", colors.object);
  picture.add_legend("contacts (" + std::to_string(contacts_W.size()) + ")", colors.contacts);
  return picture;
}

Picture cloud_picture(const OrientedCloud& cloud_W, const FigureColors& colors) {
  Picture picture;
  picture.add_points(cloud_W.positions, cloud_W.normals, Rgb{60, 110, 200}, 1.0);
  picture.add_legend("contacts (" + std::to_string(cloud_W.size()) + ")" +
                         (cloud_W.has_normals() ? ", shaded by normal" : ""),
                     Rgb{60, 110, 200});
  (void)colors;
  return picture;
}

bool has_valid_grasp(const GraspSet& grasps) {
  return std::any_of(grasps.affordances.begin(), grasps.affordances.end(),
                     [](const Affordance& a) { return a.filters.valid && a.grasp; });
}

Picture candidates_picture(const OrientedCloud& cloud_W, const FaceSet& faces, const GraspSet& grasps, int count,
                           bool valid_only, const std::string& faces_source, const FigureColors& colors) {
  TG_DEMAND(count >= 0 && count <= static_cast<int>(rank_colors().size()));
  std::vector<const Affordance*> chosen;
  for (const Affordance& affordance : grasps.affordances) {
    if (static_cast<int>(chosen.size()) == count) break;
    if (valid_only && !affordance.filters.valid) continue;
    // Antipodal patch pairs (grasp/antipodal.h) have no faces to draw here.
    if (affordance.source == AffordanceSource::antipodal) continue;
    chosen.push_back(&affordance);
  }
  // A face shared by several pairs takes the colour of its best pair.
  std::vector<int> colour_of_point(cloud_W.size(), -1);
  Picture picture;
  std::vector<std::pair<const Face*, const Face*>> pairs;
  for (std::size_t rank = 0; rank < chosen.size(); ++rank) {
    const Face& f1 = face_by_id(faces, chosen[rank]->face_1, faces_source);
    const Face& f2 = face_by_id(faces, chosen[rank]->face_2, faces_source);
    for (const Face* face : {&f1, &f2}) {
      check_members(*face, cloud_W, faces_source);
      for (int member : face->members) {
        int& colour = colour_of_point[static_cast<std::size_t>(member)];
        if (colour < 0) colour = static_cast<int>(rank);
      }
    }
    pairs.emplace_back(&f1, &f2);
  }
  add_coloured_cloud(picture, cloud_W, colour_of_point, rank_colors(), colors.cloud, 1.2);
  for (std::size_t rank = 0; rank < pairs.size(); ++rank) {
    const Rgb colour = rank_colors()[rank];
    const auto [f1, f2] = pairs[rank];
    picture.add_outline(f1->boundary, colour, 1.5);
    picture.add_outline(f2->boundary, colour, 1.5);
    picture.add_segment(f1->centroid, f2->centroid, colour, 2.5);
    picture.add_marker(f1->centroid, colors.face_centre, 1.4);
    picture.add_marker(f2->centroid, colors.face_centre, 1.4);
    const Affordance& a = *chosen[rank];
    picture.add_legend(std::to_string(rank + 1) + ": faces " + std::to_string(a.face_1) + "+" +
                           std::to_string(a.face_2) + ", score " + fixed(a.filters.score, 3) +
                           (a.filters.valid ? "" : " (invalid)"),
                       colour);
  }
  if (pairs.empty()) picture.add_legend("no face pairs", colors.cloud);
  return picture;
}

Picture best_grasp_picture(const OrientedCloud& cloud_W, const FaceSet& faces, const GraspSet& grasps,
                           const std::string& faces_source, const FigureColors& colors) {
  Picture picture;
  const Affordance* best = nullptr;
  for (const Affordance& affordance : grasps.affordances) {
    if (affordance.filters.valid && affordance.grasp) {
      best = &affordance;
      break;
    }
  }
  if (best == nullptr) {
    picture.add_points(cloud_W.positions, cloud_W.normals, colors.cloud, 0.8);
    picture.add_legend("no valid grasp affordance", colors.cloud);
    return picture;
  }
  const Grasp& grasp = *best->grasp;
  const std::vector<Rgb> palette = {Rgb{250, 170, 60}, Rgb{90, 190, 110}};
  if (best->source == AffordanceSource::antipodal) {
    // A patch pair of the cloud, not faces: the cloud plain, the seeds marked.
    picture.add_points(cloud_W.positions, cloud_W.normals, colors.cloud, 0.8);
    picture.add_legend("antipodal pair, cloud points " + std::to_string(best->point_1) + " and " +
                           std::to_string(best->point_2),
                       palette[0]);
  } else {
    const Face& thumb_face = face_by_id(faces, grasp.thumb_face, faces_source);
    const Face& finger_face = face_by_id(faces, grasp.finger_face, faces_source);
    check_members(thumb_face, cloud_W, faces_source);
    check_members(finger_face, cloud_W, faces_source);
    std::vector<int> colour_of_point(cloud_W.size(), -1);
    for (int member : thumb_face.members) colour_of_point[static_cast<std::size_t>(member)] = 0;
    for (int member : finger_face.members) colour_of_point[static_cast<std::size_t>(member)] = 1;
    add_coloured_cloud(picture, cloud_W, colour_of_point, palette, colors.cloud, 1.0);
    picture.add_outline(thumb_face.boundary, palette[0].scaled(0.7), 1.5);
    picture.add_outline(finger_face.boundary, palette[1].scaled(0.7), 1.5);
    picture.add_legend("thumb face " + std::to_string(thumb_face.id), palette[0]);
    picture.add_legend("finger face " + std::to_string(finger_face.id), palette[1]);
  }

  picture.add_segment(grasp.tcp_target, grasp.centre, colors.tcp_target, 2.0);
  picture.add_segment(grasp.thumb, grasp.index, colors.finger_target.scaled(0.8), 1.0);
  picture.add_marker(grasp.centre, colors.grasp_centre, 1.3);
  picture.add_marker(grasp.tcp_target, colors.tcp_target, 2.2);
  picture.add_marker(grasp.thumb, colors.thumb_target, 2.0, MarkerShape::triangle);
  int fingers = 2;
  picture.add_marker(grasp.index, colors.finger_target, 2.0);
  picture.add_marker(grasp.middle, colors.finger_target, 2.0);
  for (const auto& target : {grasp.ring, grasp.pinkie}) {
    if (target) {
      picture.add_marker(*target, colors.finger_target, 2.0);
      ++fingers;
    }
  }
  picture.add_legend("thumb target", colors.thumb_target, MarkerShape::triangle);
  picture.add_legend("finger targets (" + std::to_string(fingers) + " fingers)", colors.finger_target);
  picture.add_legend("TCP target, approach", colors.tcp_target);
  picture.add_legend("grasp centre (score " + fixed(best->filters.score, 3) + ")", colors.grasp_centre);
  return picture;
}

JsonDocument read_cloud_report(const std::string& path) { return JsonDocument::read(path, "cloud-report", 1); }

LinePlot coverage_plot(const std::vector<JsonDocument>& reports, const std::vector<std::string>& labels) {
  TG_DEMAND(reports.size() == labels.size());
  const std::vector<Rgb>& palette = line_palette();
  LinePlot plot;
  plot.xlabel = "control step";
  plot.ylabel = "surface coverage";
  plot.ymin = 0.0;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const JsonView root = reports[r].root();
    LineSeries series;
    series.label = labels[r];
    series.color = palette[r % palette.size()];
    for (const JsonView& point : root.at("coverage_curve").elements()) {
      const std::vector<double> pair = point.numbers();
      if (pair.size() != 2) point.fail("expected [step, coverage]");
      series.x.push_back(pair[0]);
      series.y.push_back(pair[1]);
    }
    // An exploration without contacts is a valid result: no coverage at step 0.
    if (series.x.empty() && root.has("contacts") && root.at("contacts").integer() == 0) {
      series.x.push_back(0.0);
      series.y.push_back(0.0);
      series.label += " (no contacts)";
    }
    if (series.x.empty()) {
      root.at("coverage_curve").fail("no coverage curve (the cloud has no control steps)");
    }
    plot.series.push_back(std::move(series));
  }
  return plot;
}

}  // namespace tg
