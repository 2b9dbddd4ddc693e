#include "view/view_run.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>

#include "core/cloud.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/pose_recorder.h"
#include "sim/snapshot.h"
#include "object_mesh/simulation_copy.h"
#include "view/page_template.h"

namespace tg {

namespace {

constexpr const char* kDataFormat = "view-data";
constexpr int kDataVersion = 1;

double rounded(double value) { return display_rounded(value); }

Json point_json(const Eigen::Vector3d& p) { return Json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())}); }

void append_flat(Json& flat, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) flat.push_back(rounded(p[i]));
}

Json mesh_json(const TriangleMesh& mesh) {
  Json positions = Json::array(), triangles = Json::array();
  for (const Eigen::Vector3d& v : mesh.vertices) append_flat(positions, v);
  for (const auto& t : mesh.triangles)
    for (int i : t) triangles.push_back(i);
  return Json{{"positions", positions}, {"triangles", triangles}};
}

Json object_json(const Scene& scene, const ViewOptions& options) {
  const TriangleMesh mesh_M = read_mesh(scene.object.mesh);
  const TriangleMesh shown_M = cached_simplification(mesh_M, options.max_object_triangles, scene.object.mesh);
  const TriangleMesh shown_W = posed_object_mesh(shown_M, scene.object);
  Eigen::Vector3d lo = shown_W.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : shown_W.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  Json object = mesh_json(shown_W);
  object["mesh"] = scene.object.mesh;
  object["source_triangles"] = mesh_M.triangle_count();
  // The scene's pose of the mesh frame: the recorded object poses move the
  // drawn mesh by X_WO(t) * inverse(this).
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = scene.object.orientation.toRotationMatrix();
  X_WO.translation() = scene.object.position;
  Json pose = Json::array();
  append_display_pose(pose, X_WO);
  object["pose"] = pose;
  object["centre"] = point_json((lo + hi) / 2);
  object["size"] = rounded((hi - lo).norm());
  return object;
}

Json robot_json(const Scene& scene, const RobotModel& robot, const ViewOptions& options) {
  SnapshotOptions snapshot;
  snapshot.capsule_segments = options.capsule_segments;
  Json links = Json::array();
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const ColoredMesh mesh = link_mesh(robot, static_cast<int>(l), snapshot);
    Json link = mesh_json(mesh.mesh);
    Json colors = Json::array();
    // One colour per link part is enough for the page: the colours are per
    // vertex, so keep them.
    for (const auto& rgb : mesh.colors.rgb)
      for (unsigned char c : rgb) colors.push_back(c);
    link["colors"] = colors;
    link["name"] = robot.links()[l].name;
    links.push_back(link);
  }
  Json initial = Json::array();
  for (const Eigen::Isometry3d& X :
       link_poses(robot, base_pose(scene.robot.base_position, scene.robot.base_yaw), robot.initial_configuration()))
    append_display_pose(initial, X);
  return Json{{"urdf", robot.urdf_path()}, {"links", links}, {"initial_poses", initial}};
}

Json contacts_json(const std::string& path) {
  const OrientedCloud cloud = read_cloud_ply(path);
  Json positions = Json::array(), normals = Json::array(), sensors = Json::array(), steps = Json::array();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    append_flat(positions, cloud.positions[i]);
    if (cloud.has_normals()) append_flat(normals, cloud.normals[i]);
    // A cloud without sensors or steps (sample-surface's) is shown whole.
    sensors.push_back(cloud.has_sensors() ? static_cast<int>(cloud.sensors[i]) : -1);
    steps.push_back(cloud.has_steps() ? cloud.steps[i] : 0u);
  }
  return Json{{"count", cloud.size()}, {"positions", positions}, {"normals", normals}, {"sensors", sensors},
              {"steps", steps}};
}

// The faces and affordances as their documents write them (the faces without
// their member lists), each with its rank.
Json faces_json(const std::string& path) {
  Json faces = faces_to_json(read_faces(path))["faces"];
  for (std::size_t rank = 0; rank < faces.size(); ++rank) {
    faces[rank].erase("members");
    faces[rank]["rank"] = rank;
  }
  return faces;
}

Json grasps_json(const std::string& path) {
  Json affordances = grasps_to_json(read_grasps(path))["affordances"];
  for (std::size_t rank = 0; rank < affordances.size(); ++rank) affordances[rank]["rank"] = rank;
  return affordances;
}

void append_pose_view(Json& flat, const JsonView& pose) {
  const Eigen::Vector3d p = pose.at("position").vector3();
  const std::vector<double> q = pose.at("quaternion").numbers();
  if (q.size() != 4) pose.at("quaternion").fail("expected [x, y, z, w]");
  append_flat(flat, p);
  for (double c : q) flat.push_back(rounded(c));
}

// The object's path of one attempt from its trajectory table: the object
// columns, evenly thinned to at most max_points rows (the last one kept).
Json object_path_json(const JsonView& trajectory, std::size_t max_points) {
  const std::vector<JsonView> columns = trajectory.at("columns").elements();
  int step_column = -1, x_column = -1;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].string() == "step") step_column = static_cast<int>(c);
    if (columns[c].string() == "object_x") x_column = static_cast<int>(c);
  }
  if (step_column < 0 || x_column < 0) trajectory.at("columns").fail("needs the columns step and object_x, _y, _z");
  const std::vector<JsonView> rows = trajectory.at("rows").elements();
  const std::size_t stride = std::max<std::size_t>(1, (rows.size() + max_points - 1) / std::max<std::size_t>(1, max_points));
  Json steps = Json::array(), positions = Json::array();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r % stride != 0 && r + 1 != rows.size()) continue;
    const std::vector<double> row = rows[r].numbers();
    if (row.size() != columns.size()) rows[r].fail("has " + std::to_string(row.size()) + " values for " +
                                                   std::to_string(columns.size()) + " columns");
    steps.push_back(static_cast<long>(row[step_column]));
    for (int i = 0; i < 3; ++i) positions.push_back(rounded(row[x_column + i]));
  }
  return Json{{"steps", steps}, {"positions", positions}};
}

void copy_sensed_verdict(const JsonView& from, Json& to) {
  // Present when the executor reports its own sensed verdict (result.md).
  if (const auto sensed = from.find("sensed_success")) to["sensed_success"] = sensed->boolean();
  if (const auto reason = from.find("sensed_reason")) to["sensed_reason"] = reason->string();
}

Json result_json(const std::string& path, const ViewOptions& options) {
  const JsonDocument document = JsonDocument::read(path, "result", 1);
  const JsonView root = document.root();
  Json out{{"success", root.at("success").boolean()}, {"reason", root.at("reason").string()},
           {"detail", root.at("detail").string()}, {"chosen_attempt", root.at("chosen_attempt").integer()},
           {"object_rise", root.at("object_rise").number()}};
  copy_sensed_verdict(root, out);
  Json attempts = Json::array();
  for (const JsonView& a : root.at("attempts").elements()) {
    Json attempt{{"rank", a.at("affordance").at("rank").integer()}, {"success", a.at("success").boolean()},
                 {"reason", a.at("reason").string()}, {"detail", a.at("detail").string()},
                 {"control_steps", a.at("control_steps").integer()}};
    copy_sensed_verdict(a, attempt);
    Json goal = Json::array();
    append_pose_view(goal, a.at("goal"));
    attempt["goal"] = goal;
    Json path_poses = Json::array();
    const JsonView plan = a.at("plan");
    if (!plan.is_null())
      if (const auto path_view = plan.find("path"))
        for (const JsonView& pose : path_view->elements()) append_pose_view(path_poses, pose);
    attempt["plan_path"] = path_poses;
    Json targets = Json::object();
    for (const auto& [name, value] : a.at("finger_targets").json().items())
      targets[name] = point_json(a.at("finger_targets").at(name).vector3());
    attempt["finger_targets"] = targets;
    Json phases = Json::array();
    for (const JsonView& phase : a.at("phases").elements())
      phases.push_back(Json{{"name", phase.at("name").string()}, {"first_step", phase.at("first_step").integer()},
                            {"last_step", phase.at("last_step").integer()}});
    attempt["phases"] = phases;
    const auto trajectory = a.find("trajectory");
    attempt["object_path"] = trajectory && !trajectory->is_null()
                                 ? object_path_json(*trajectory, options.max_trajectory_points)
                                 : Json{{"steps", Json::array()}, {"positions", Json::array()}};
    attempts.push_back(attempt);
  }
  out["attempts"] = attempts;
  return out;
}

// One recording's frames as flat arrays, each segment labelled: the
// exploration, or the execution attempt it simulated (the attempts with
// control steps, in order: each one simulates from step 0 again).
Json poses_json(const std::string& path, const RobotModel& robot, const Json& result) {
  const PoseRecording recording = read_poses(path);
  const std::size_t link_count = robot.links().size();
  require_input(recording.links.size() == link_count, path,
                "recorded " + std::to_string(recording.links.size()) + " links, the scene's robot has " +
                    std::to_string(link_count) + " (" + robot.urdf_path() + ")");
  for (std::size_t l = 0; l < link_count; ++l)
    require_input(recording.links[l] == robot.links()[l].name, path,
                  "link " + std::to_string(l) + " is \"" + recording.links[l] + "\", the scene's robot has \"" +
                      robot.links()[l].name + "\"");
  std::vector<int> simulated_attempts;
  if (!result.is_null())
    for (std::size_t a = 0; a < result["attempts"].size(); ++a)
      if (result["attempts"][a]["control_steps"].get<long>() > 0) simulated_attempts.push_back(static_cast<int>(a));
  const bool execution = recording.tool == "execute-grasp";
  Json segments = Json::array();
  for (std::size_t s = 0; s < recording.segments.size(); ++s) {
    Json steps = Json::array(), times = Json::array(), object = Json::array(), links = Json::array();
    for (const PoseFrame& frame : recording.segments[s].frames) {
      steps.push_back(frame.step);
      times.push_back(rounded(frame.time));
      append_display_pose(object, frame.X_WO);
      for (const Eigen::Isometry3d& X : frame.X_WL) append_display_pose(links, X);
    }
    Json segment{{"steps", steps}, {"times", times}, {"object", object}, {"links", links}};
    const int attempt = execution && s < simulated_attempts.size() ? simulated_attempts[s] : -1;
    segment["attempt"] = attempt;
    segment["label"] = !execution ? std::string("exploration")
                       : attempt >= 0 ? "attempt " + std::to_string(attempt + 1)
                                      : "execution " + std::to_string(s + 1);
    segments.push_back(segment);
  }
  return Json{{"source", path}, {"tool", recording.tool}, {"every", recording.every}, {"segments", segments}};
}

}  // namespace

void declare_options(OptionList& list, ViewOptions& o) {
  list.add("--max-object-triangles", o.max_object_triangles, "the object is drawn simplified to this").at_least(4);
  list.add("--max-trajectory-points", o.max_trajectory_points, "most points of an attempt's object trajectory")
      .at_least(2);
  list.add("--segments", "capsule_segments", o.capsule_segments, "segments around a robot capsule").range(4, 256);
}

void ViewOptions::check() const { check_declared(*this, "view options"); }

Json view_data(const ViewInputs& inputs, const ViewOptions& options) {
  options.check();
  const Scene scene = read_scene(inputs.scene);
  const RobotModel robot = load_scene_robot(scene);
  Json data = make_document(kDataFormat, kDataVersion);
  data["inputs"] = Json{{"scene", inputs.scene},   {"contacts", inputs.contacts}, {"faces", inputs.faces},
                        {"grasps", inputs.grasps}, {"result", inputs.result},     {"poses", inputs.poses}};
  Json sensor_names = Json::array();
  for (int s = 0; s < kSensorCount; ++s) sensor_names.push_back(sensor_name(static_cast<Sensor>(s)));
  data["sensor_names"] = sensor_names;
  data["control_period"] = scene.control_period();
  data["ground_z"] = 0.0;
  data["object"] = object_json(scene, options);
  data["robot"] = robot_json(scene, robot, options);
  data["contacts"] = inputs.contacts.empty() ? Json(nullptr) : contacts_json(inputs.contacts);
  data["faces"] = inputs.faces.empty() ? Json::array() : faces_json(inputs.faces);
  data["grasps"] = inputs.grasps.empty() ? Json::array() : grasps_json(inputs.grasps);
  data["result"] = inputs.result.empty() ? Json(nullptr) : result_json(inputs.result, options);
  Json poses = Json::array();
  for (const std::string& path : inputs.poses) poses.push_back(poses_json(path, robot, data["result"]));
  data["poses"] = poses;
  return data;
}

ThreeScripts read_three_scripts(const std::string& three_dir) {
  std::string dir = three_dir;
  if (dir.empty()) {
    const char* environment = std::getenv("TOUCHGRASP_THREE_DIR");
    dir = environment != nullptr && *environment != '\0' ? environment : TOUCHGRASP_THREE_DIR_DEFAULT;
  }
  const std::string three = dir + "/three.min.js";
  const std::string orbit = dir + "/examples/js/controls/OrbitControls.js";
  for (const std::string& file : {three, orbit})
    require_input(std::filesystem::is_regular_file(file), file,
                  "not found: the page inlines three.js r111 (Debian package libjs-three; or give its folder "
                  "with --three-dir)");
  return ThreeScripts{read_file(three), read_file(orbit)};
}

std::string view_page(const Json& data, const ThreeScripts& scripts) {
  // "</" inside a <script> element would end it early (a path in the data).
  std::string json = data.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  std::string page = kPageTemplate;
  const auto substitute = [&page](const std::string& marker, const std::string& text) {
    const std::size_t at = page.find(marker);
    TG_DEMAND(at != std::string::npos);
    page.replace(at, marker.size(), text);
  };
  // Data last: the scripts contain no marker, the data might.
  substitute("/*@THREE@*/", scripts.three);
  substitute("/*@ORBIT_CONTROLS@*/", scripts.orbit_controls);
  substitute("@DATA@", json);
  return page;
}

}  // namespace tg
