#include "summary.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "hand/hand_profile.h"
#include "scene/scene.h"
#include "object_mesh/mesh_topology.h"

namespace tg {

namespace {

constexpr const char* kFormat = "inspect-summary";
constexpr int kVersion = 1;

// Folder that relative paths in a document are resolved against.
std::string folder_of(const std::string& path) {
  if (path == "-") return ".";
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// What the typed readers do not keep of a PLY header: the encoding and the
// vertex properties.
Json ply_header_summary(const PlyLayout& layout) {
  Json vertex_properties = Json::array();
  for (const PlyLayoutElement& element : layout.elements)
    if (element.name == "vertex")
      for (const std::string& name : element.properties) vertex_properties.push_back(name);
  Json summary = Json::object();
  summary["encoding"] = ply_encoding_name(layout.encoding);
  summary["vertex_properties"] = vertex_properties;
  return summary;
}

Json bounds_json(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return nullptr;
  Eigen::Vector3d lo = points.front();
  Eigen::Vector3d hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return Json{{"min", to_json(lo)}, {"max", to_json(hi)}, {"center", to_json(0.5 * (lo + hi))}, {"size", to_json(hi - lo)}};
}

Json summarize_scene(const Scene& scene) {
  Json summary = Json::object();
  summary["document"] = scene_to_json(scene);
  // The object model is read too: a scene whose mesh the simulation cannot load is a bad scene.
  const TriangleMesh mesh = read_mesh(scene.object.mesh);
  summary["object_mesh"] = summarize_mesh(mesh);
  return summary;
}

Json summarize_hand_profile(const HandProfile& hand) {
  Json summary = Json::object();
  summary["name"] = hand.name;
  summary["urdf"] = hand.urdf;
  summary["tcp_link"] = hand.tcp_link;
  Json sensors = Json::array();
  for (const SensorArea& area : hand.sensors)
    sensors.push_back({{"sensor", sensor_name(area.sensor)}, {"link", area.link}});
  summary["sensors"] = sensors;
  Json control_points = Json::array();
  for (const ControlPoint& point : hand.control_points)
    control_points.push_back({{"name", point.name}, {"link", point.link}});
  summary["control_points"] = control_points;
  Json fingers = Json::array();
  for (const FingerJoints& finger : hand.fingers)
    fingers.push_back({{"finger", sensor_name(finger.finger)}, {"joints", finger.joints.size()}});
  summary["fingers"] = fingers;
  summary["filters"] = {{"phi_max", hand.filters.phi_max}, {"a_min", hand.filters.a_min},
                        {"k_a", hand.filters.k_a},         {"k_mv", hand.filters.k_mv},
                        {"d_min", hand.filters.d_min},     {"d_max", hand.filters.d_max}};
  return summary;
}

// Any other touchgrasp document: its format, version and top-level keys.
Json summarize_document(const Json& json, const std::string& source) {
  require_input(json.is_object(), source, "not a touchgrasp document: the top level is not a JSON object");
  require_input(json.contains("format") && json["format"].is_string(), source,
                "not a touchgrasp document: missing string field /format");
  require_input(json.contains("version") && json["version"].is_number_integer(), source,
                "not a touchgrasp document: missing integer field /version");
  Json keys = Json::array();
  for (const auto& item : json.items()) keys.push_back(item.key());
  return Json{{"format", json["format"]}, {"version", json["version"]}, {"keys", keys}};
}

// The kind of a file by its content, then its extension: a PLY with faces
// is a mesh, without a cloud; a JSON document by its own "format".
InspectKind guess_kind(const std::string& bytes, const std::string& path) {
  if (has_ply_magic(bytes)) {
    return parse_ply_layout(bytes, path).count("face") > 0 ? InspectKind::mesh : InspectKind::cloud;
  }
  const std::string extension = lower_extension(path);
  if (bytes.compare(0, 3, "OFF") == 0 || extension == "off" || extension == "stl" || extension == "obj" ||
      bytes.compare(0, 5, "solid") == 0) {
    return InspectKind::mesh;
  }
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || bytes[first] != '{') {
    throw InputError(path + ": not a file inspect knows: expected PLY, OFF, STL, OBJ or a JSON document");
  }
  // A syntax error is reported as such.
  const JsonDocument document = JsonDocument::parse_plain(bytes, path);
  const Json& json = document.json();
  const std::string format =
      json.is_object() && json.contains("format") && json["format"].is_string() ? json["format"].get<std::string>() : "";
  if (format == "scene") return InspectKind::scene;
  if (format == "hand-profile") return InspectKind::hand_profile;
  return InspectKind::json;
}

}  // namespace

InspectKind inspect_kind_from_name(const std::string& name) {
  if (name == "auto") return InspectKind::automatic;
  if (name == "cloud") return InspectKind::cloud;
  if (name == "mesh") return InspectKind::mesh;
  if (name == "scene") return InspectKind::scene;
  if (name == "hand-profile") return InspectKind::hand_profile;
  if (name == "json") return InspectKind::json;
  throw InputError("option --kind: must be one of auto, cloud, mesh, scene, hand-profile, json, got " + name);
}

Json summarize_cloud(const OrientedCloud& cloud) {
  Json summary = Json::object();
  summary["points"] = cloud.size();
  summary["has_normals"] = cloud.has_normals();
  summary["has_sensors"] = cloud.has_sensors();
  summary["has_steps"] = cloud.has_steps();
  summary["bounds"] = bounds_json(cloud.positions);
  if (!cloud.empty()) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : cloud.positions) sum += p;
    summary["centroid"] = to_json(sum / static_cast<double>(cloud.size()));
  }
  if (cloud.has_normals() && !cloud.empty()) {
    double shortest = std::numeric_limits<double>::infinity();
    double longest = 0.0;
    for (const Eigen::Vector3d& n : cloud.normals) {
      shortest = std::min(shortest, n.norm());
      longest = std::max(longest, n.norm());
    }
    summary["normal_length"] = {{"min", shortest}, {"max", longest}};
  }
  if (cloud.has_sensors()) {
    std::array<std::size_t, kSensorCount> counts{};
    std::size_t unknown = 0;
    for (std::uint8_t s : cloud.sensors) {
      if (s < kSensorCount)
        ++counts[s];
      else
        ++unknown;
    }
    Json per_sensor = Json::object();
    for (int s = 0; s < kSensorCount; ++s) per_sensor[sensor_name(static_cast<Sensor>(s))] = counts[s];
    if (unknown > 0) per_sensor["unknown"] = unknown;
    summary["points_per_sensor"] = per_sensor;
  }
  if (cloud.has_steps() && !cloud.empty()) {
    const auto [lo, hi] = std::minmax_element(cloud.steps.begin(), cloud.steps.end());
    summary["steps"] = {{"min", *lo}, {"max", *hi}};
  }
  return summary;
}

Json summarize_mesh(const TriangleMesh& mesh) {
  const MeshTopology topology = mesh_topology(mesh);
  Json summary = Json::object();
  summary["vertices"] = mesh.vertex_count();
  summary["triangles"] = mesh.triangle_count();
  summary["bounds"] = bounds_json(mesh.vertices);
  summary["area"] = surface_area(mesh);
  summary["signed_volume"] = topology.signed_volume;
  summary["closed"] = topology.closed();
  summary["outward"] = topology.outward();
  summary["edges"] = topology.edges;
  summary["boundary_edges"] = topology.boundary_edges;
  summary["non_manifold_edges"] = topology.non_manifold_edges;
  summary["inconsistent_edges"] = topology.inconsistent_edges;
  summary["degenerate_triangles"] = topology.degenerate_triangles;
  summary["unused_vertices"] = topology.unused_vertices;
  return summary;
}

Json inspect_file(const std::string& path, InspectKind kind) {
  const std::string bytes = read_file(path);
  const bool is_ply = has_ply_magic(bytes);
  if (kind == InspectKind::automatic) kind = guess_kind(bytes, path);

  Json summary = make_document(kFormat, kVersion);
  summary["file"] = path;
  switch (kind) {
    case InspectKind::cloud: {
      summary["kind"] = "cloud";
      const OrientedCloud cloud = parse_cloud_ply(bytes, path);
      summary["cloud"] = summarize_cloud(cloud);
      if (is_ply) summary["ply"] = ply_header_summary(parse_ply_layout(bytes, path));
      break;
    }
    case InspectKind::mesh: {
      summary["kind"] = "mesh";
      summary["mesh"] = summarize_mesh(parse_mesh(bytes, path));
      if (is_ply) summary["ply"] = ply_header_summary(parse_ply_layout(bytes, path));
      break;
    }
    case InspectKind::scene:
      summary["kind"] = "scene";
      summary["scene"] = summarize_scene(parse_scene(bytes, path, folder_of(path)));
      break;
    case InspectKind::hand_profile:
      summary["kind"] = "hand-profile";
      // The profile's urdf is relative to its folder, so it is read from its path.
      require_input(path != "-", path, "a hand profile cannot be inspected from stdin: its urdf path is relative to its folder");
      summary["hand_profile"] = summarize_hand_profile(read_hand_profile(path));
      break;
    case InspectKind::json:
      summary["kind"] = "json";
      summary["document"] = summarize_document(JsonDocument::parse_plain(bytes, path).json(), path);
      break;
    case InspectKind::automatic:
      TG_DEMAND(false);
  }
  return summary;
}

}  // namespace tg
