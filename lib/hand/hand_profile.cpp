#include "hand/hand_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <set>

#include "core/error.h"
#include "core/json_fields.h"
#include "core/json_io.h"

namespace tg {

namespace {

constexpr const char* kFormat = "hand-profile";
constexpr int kVersion = 1;
// A "unit" vector in the file may be off by this much (hand-typed 0.866025).
constexpr double kUnitTolerance = 1e-3;

void require_object(const JsonView& view) {
  if (!view.json().is_object()) view.fail("must be a JSON object");
}

Eigen::Vector3d unit_vector(const JsonView& view) {
  const Eigen::Vector3d v = view.vector3();
  const double norm = v.norm();
  if (std::abs(norm - 1.0) > kUnitTolerance) {
    view.fail("must be a unit vector (length " + number_text(norm) + ")");
  }
  return v / norm;
}

Sensor sensor_field(const JsonView& view) {
  const std::string name = view.string();
  const std::optional<Sensor> sensor = sensor_from_name(name);
  if (!sensor) view.fail("unknown sensor \"" + name + "\" (thumb, index, middle, ring, pinkie, palm)");
  return *sensor;
}

double positive(const JsonView& parent, const std::string& key, double fallback) {
  const double value = parent.number_or(key, fallback);
  if (!(value > 0.0)) parent.at(key).fail("must be > 0, got " + number_text(value));
  return value;
}

std::vector<SensorArea> read_sensors(const JsonView& list) {
  std::vector<SensorArea> sensors;
  std::set<Sensor> seen;
  for (const JsonView& entry : list.elements()) {
    refuse_unknown_keys(entry, {"sensor", "link", "pad_center", "pad_normal"});
    SensorArea area;
    area.sensor = sensor_field(entry.at("sensor"));
    if (!seen.insert(area.sensor).second) entry.at("sensor").fail("sensor listed twice");
    area.link = entry.at("link").string();
    if (area.link.empty()) entry.at("link").fail("must name a URDF link");
    area.pad_center = entry.at("pad_center").vector3();
    area.pad_normal = unit_vector(entry.at("pad_normal"));
    sensors.push_back(area);
  }
  if (static_cast<int>(seen.size()) != kSensorCount) {
    list.fail("must list the six sensors thumb, index, middle, ring, pinkie, palm");
  }
  return sensors;
}

std::vector<ControlPoint> read_control_points(const JsonView& list) {
  std::vector<ControlPoint> points;
  std::set<std::string> seen;
  for (const JsonView& entry : list.elements()) {
    refuse_unknown_keys(entry, {"name", "link", "offset"});
    ControlPoint point;
    point.name = entry.at("name").string();
    const bool fingertip = sensor_from_name(point.name).has_value() && point.name != "palm";
    if (!fingertip && point.name != "tcp") {
      entry.at("name").fail("unknown control point \"" + point.name +
                            "\" (thumb, index, middle, ring, pinkie, tcp)");
    }
    if (!seen.insert(point.name).second) entry.at("name").fail("control point listed twice");
    point.link = entry.at("link").string();
    if (point.link.empty()) entry.at("link").fail("must name a URDF link");
    point.offset = entry.at("offset").vector3();
    points.push_back(point);
  }
  if (seen.size() != 6) list.fail("must list the six control points thumb, index, middle, ring, pinkie, tcp");
  return points;
}

std::vector<FingerJoints> read_fingers(const JsonView& list) {
  std::vector<FingerJoints> fingers;
  std::set<Sensor> seen;
  std::set<std::string> joints_seen;
  for (const JsonView& entry : list.elements()) {
    refuse_unknown_keys(entry, {"finger", "joints", "open_angles", "closed_angles"});
    FingerJoints finger;
    finger.finger = sensor_field(entry.at("finger"));
    if (finger.finger == Sensor::palm) entry.at("finger").fail("the palm is not a finger");
    if (!seen.insert(finger.finger).second) entry.at("finger").fail("finger listed twice");
    for (const JsonView& joint : entry.at("joints").elements()) {
      finger.joints.push_back(joint.string());
      if (!joints_seen.insert(finger.joints.back()).second) joint.fail("joint belongs to two fingers");
    }
    if (finger.joints.empty()) entry.at("joints").fail("a finger needs at least one joint");
    finger.open_angles = entry.at("open_angles").numbers();
    finger.closed_angles = entry.at("closed_angles").numbers();
    if (finger.open_angles.size() != finger.joints.size()) {
      entry.at("open_angles").fail("needs one angle per joint");
    }
    if (finger.closed_angles.size() != finger.joints.size()) {
      entry.at("closed_angles").fail("needs one angle per joint");
    }
    fingers.push_back(finger);
  }
  if (seen.size() != 5) list.fail("must list the five fingers thumb, index, middle, ring, pinkie");
  return fingers;
}

std::vector<JointAngle> read_initial_configuration(const JsonView& view) {
  require_object(view);
  std::vector<JointAngle> angles;
  // nlohmann::json orders object keys by name, so this order is deterministic.
  for (const auto& item : view.json().items()) {
    const JsonView value = view.at(item.key());
    angles.push_back(JointAngle{item.key(), value.number()});
  }
  return angles;
}

GraspFilterParameters read_filters(const JsonView& view) {
  refuse_unknown_keys(view, {"phi_max", "a_min", "k_a", "k_mv", "d_min", "d_max"});
  GraspFilterParameters filters;
  filters.phi_max = positive(view, "phi_max", filters.phi_max);
  if (filters.phi_max > M_PI / 2) view.at("phi_max").fail("must be at most pi/2");
  filters.a_min = positive(view, "a_min", filters.a_min);
  filters.k_a = positive(view, "k_a", filters.k_a);
  filters.k_mv = positive(view, "k_mv", filters.k_mv);
  filters.d_min = view.number_or("d_min", filters.d_min);
  if (filters.d_min < 0.0) view.at("d_min").fail("must be >= 0");
  filters.d_max = positive(view, "d_max", filters.d_max);
  if (filters.d_max <= filters.d_min) {
    view.fail("d_max (" + number_text(filters.d_max) + ") must exceed d_min (" +
              number_text(filters.d_min) + ")");
  }
  return filters;
}

GraspGeometryParameters read_geometry(const JsonView& view) {
  refuse_unknown_keys(view, {"approach_distance", "finger_spacing"});
  GraspGeometryParameters geometry;
  geometry.approach_distance = positive(view, "approach_distance", geometry.approach_distance);
  geometry.finger_spacing = positive(view, "finger_spacing", geometry.finger_spacing);
  return geometry;
}

}  // namespace

const SensorArea* HandProfile::find_sensor(Sensor sensor) const {
  for (const SensorArea& area : sensors) {
    if (area.sensor == sensor) return &area;
  }
  return nullptr;
}

const ControlPoint* HandProfile::find_control_point(const std::string& point_name) const {
  for (const ControlPoint& point : control_points) {
    if (point.name == point_name) return &point;
  }
  return nullptr;
}

const FingerJoints* HandProfile::find_finger(Sensor finger) const {
  for (const FingerJoints& joints : fingers) {
    if (joints.finger == finger) return &joints;
  }
  return nullptr;
}

HandProfile read_hand_profile(const std::string& path) {
  const JsonDocument document = JsonDocument::read(path, kFormat, kVersion);
  const JsonView root = document.root();
  refuse_unknown_keys(root, {"format", "version", "name", "urdf", "tcp_link", "palm_normal_in_tcp",
                             "sensors", "control_points", "fingers", "initial_configuration",
                             "filters", "geometry"});
  HandProfile profile;
  profile.name = root.at("name").string();
  const std::string urdf = root.at("urdf").string();
  if (urdf.empty()) root.at("urdf").fail("must name the URDF file");
  const std::filesystem::path urdf_path(urdf);
  if (urdf_path.is_absolute() || path == "-") {
    profile.urdf = urdf;
  } else {
    profile.urdf = (std::filesystem::path(path).parent_path() / urdf_path).lexically_normal().string();
  }
  profile.tcp_link = root.at("tcp_link").string();
  if (profile.tcp_link.empty()) root.at("tcp_link").fail("must name a URDF link");
  if (const auto normal = root.find("palm_normal_in_tcp")) profile.palm_normal_in_tcp = unit_vector(*normal);
  profile.sensors = read_sensors(root.at("sensors"));
  profile.control_points = read_control_points(root.at("control_points"));
  profile.fingers = read_fingers(root.at("fingers"));
  if (const auto initial = root.find("initial_configuration")) {
    profile.initial_configuration = read_initial_configuration(*initial);
  }
  if (const auto filters = root.find("filters")) profile.filters = read_filters(*filters);
  if (const auto geometry = root.find("geometry")) profile.geometry = read_geometry(*geometry);
  return profile;
}

std::string default_hand_profile_path() {
  const char* data_dir = std::getenv("TOUCHGRASP_DATA_DIR");
  const std::string root = (data_dir != nullptr && *data_dir != '\0') ? data_dir : TOUCHGRASP_DEFAULT_DATA_DIR;
  return (std::filesystem::path(root) / "hands" / "frh4.json").string();
}

}  // namespace tg
