#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_fields.h"

namespace tg {

namespace {

constexpr const char* kFormat = "scene";
constexpr int kVersion = 1;
constexpr double kUnitTolerance = 1e-3;

// A path in the scene, relative to the scene's folder; the file must exist.
std::string resolved_path(const JsonView& view, const std::string& base_folder) {
  const std::string text = view.string();
  if (text.empty()) view.fail("must name a file");
  std::filesystem::path path(text);
  if (path.is_relative() && !base_folder.empty()) path = std::filesystem::path(base_folder) / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) view.fail("file not found: " + path.string());
  return path.string();
}

std::string default_path(const std::string& relative, const std::string& source, const std::string& pointer) {
  const std::filesystem::path path = std::filesystem::path(data_directory()) / relative;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(source + ": " + pointer + ": default file not found: " + path.string() +
                     " (set TOUCHGRASP_DATA_DIR or give the path)");
  }
  return path.lexically_normal().string();
}

double number_in(const JsonView& parent, const std::string& key, double fallback, double low, bool low_open,
                 double high, bool high_open) {
  if (!parent.has(key)) return fallback;
  const JsonView view = parent.at(key);
  const double value = view.number();
  const bool above = low_open ? value > low : value >= low;
  const bool below = high_open ? value < high : value <= high;
  if (!above || !below) {
    view.fail("must be in " + std::string(low_open ? "(" : "[") + number_text(low) + ", " +
              (std::isinf(high) ? std::string("inf") : number_text(high)) + (high_open ? ")" : "]") +
              ", got " + number_text(value));
  }
  return value;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::Quaterniond quaternion_from_rpy(const Eigen::Vector3d& rpy) {
  // URDF convention: fixed axes X, then Y, then Z.
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
}

SceneObject read_object(const JsonView& view, const std::string& base_folder) {
  refuse_unknown_keys(view, {"mesh", "position", "rpy", "quaternion", "scale", "density", "mass"});
  SceneObject object;
  object.mesh = resolved_path(view.at("mesh"), base_folder);
  object.position = view.at("position").vector3();
  const auto rpy = view.find("rpy");
  const auto quaternion = view.find("quaternion");
  if (rpy && quaternion) view.fail("give \"rpy\" or \"quaternion\", not both");
  if (rpy) object.orientation = quaternion_from_rpy(rpy->vector3());
  if (quaternion) {
    const std::vector<double> xyzw = quaternion->numbers();
    if (xyzw.size() != 4) quaternion->fail("must be [x, y, z, w]");
    Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    if (std::abs(q.norm() - 1.0) > kUnitTolerance) {
      quaternion->fail("must be a unit quaternion (norm " + number_text(q.norm()) + ")");
    }
    object.orientation = q.normalized();
  }
  object.scale = number_in(view, "scale", object.scale, 0.0, true, kInfinity, true);
  object.density = number_in(view, "density", object.density, 0.0, true, kInfinity, true);
  if (view.has("mass")) object.mass = number_in(view, "mass", 0.0, 0.0, true, kInfinity, true);
  return object;
}

SceneEstimate read_estimate(const JsonView& view) {
  refuse_unknown_keys(view, {"position_error", "size_error", "center", "size"});
  SceneEstimate estimate;
  estimate.position_error = number_in(view, "position_error", estimate.position_error, 0.0, false, kInfinity, true);
  estimate.size_error = number_in(view, "size_error", estimate.size_error, 0.0, false, 1.0, true);
  const bool has_center = view.has("center");
  const bool has_size = view.has("size");
  if (has_center != has_size) view.fail("\"center\" and \"size\" must be given together");
  if (has_center) {
    estimate.has_explicit_box = true;
    estimate.center = view.at("center").vector3();
    estimate.size = number_in(view, "size", 0.0, 0.0, true, kInfinity, true);
  }
  return estimate;
}

SceneRobot read_robot(const std::optional<JsonView>& view, const std::string& base_folder,
                      const std::string& source) {
  SceneRobot robot;
  if (view) refuse_unknown_keys(*view, {"urdf", "hand_profile", "base_position", "base_yaw"});
  if (view && view->has("urdf")) {
    robot.urdf = resolved_path(view->at("urdf"), base_folder);
  } else {
    robot.urdf = default_path("robots/rm501_frh4.urdf", source, "/robot/urdf");
  }
  if (view && view->has("hand_profile")) {
    robot.hand_profile = resolved_path(view->at("hand_profile"), base_folder);
  } else {
    robot.hand_profile = default_path("hands/frh4.json", source, "/robot/hand_profile");
  }
  if (view) {
    robot.base_position = view->vector3_or("base_position", robot.base_position);
    robot.base_yaw = view->number_or("base_yaw", robot.base_yaw);
  }
  return robot;
}

ScenePhysics read_physics(const JsonView& view) {
  refuse_unknown_keys(view, {"gravity", "friction", "time_step", "steps_per_control_step"});
  ScenePhysics physics;
  physics.gravity = number_in(view, "gravity", physics.gravity, 0.0, false, kInfinity, true);
  physics.friction = number_in(view, "friction", physics.friction, 0.0, false, kInfinity, true);
  physics.time_step = number_in(view, "time_step", physics.time_step, 0.0, true, 0.1, false);
  if (view.has("steps_per_control_step")) {
    const JsonView steps = view.at("steps_per_control_step");
    const long long value = steps.integer();
    if (value < 1 || value > 1000) steps.fail("must be in [1, 1000], got " + std::to_string(value));
    physics.steps_per_control_step = static_cast<int>(value);
  }
  return physics;
}

}  // namespace

void TactileSensorModel::check(const std::string& source) const {
  const auto in = [&](double value, double low, double high, const char* name) {
    if (!(value >= low && value <= high)) {
      throw InputError(source + ": sensor model " + name + " must be in [" + number_text(low) + ", " +
                       number_text(high) + "], got " + number_text(value));
    }
  };
  in(position_noise, 0.0, 0.01, "position_noise");
  in(orientation_noise_deg, 0.0, 45.0, "orientation_noise_deg");
  in(taxel_pitch, 0.0, 0.05, "taxel_pitch");
  in(activation_force, 0.0, 100.0, "activation_force");
  in(dropout, 0.0, 1.0, "dropout");
}

Json TactileSensorModel::to_json() const {
  return Json{
      {"ideal", ideal},
      {"position_noise", position_noise},
      {"orientation_noise_deg", orientation_noise_deg},
      {"taxel_pitch", taxel_pitch},
      {"activation_force", activation_force},
      {"dropout", dropout},
  };
}

TactileSensorModel read_sensor_model(const JsonView& view, TactileSensorModel model) {
  refuse_unknown_keys(view, {"ideal", "position_noise", "orientation_noise_deg", "taxel_pitch", "activation_force",
                             "dropout"});
  model.ideal = view.boolean_or("ideal", model.ideal);
  model.position_noise = number_in(view, "position_noise", model.position_noise, 0.0, false, 0.01, false);
  model.orientation_noise_deg =
      number_in(view, "orientation_noise_deg", model.orientation_noise_deg, 0.0, false, 45.0, false);
  model.taxel_pitch = number_in(view, "taxel_pitch", model.taxel_pitch, 0.0, false, 0.05, false);
  model.activation_force = number_in(view, "activation_force", model.activation_force, 0.0, false, 100.0, false);
  model.dropout = number_in(view, "dropout", model.dropout, 0.0, false, 1.0, false);
  return model;
}

Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_folder) {
  const JsonDocument document = JsonDocument::parse(text, source, kFormat, kVersion);
  const JsonView root = document.root();
  refuse_unknown_keys(root, {"format", "version", "object", "estimate", "robot", "physics", "sensor_model", "seed"});
  Scene scene;
  scene.source = source;
  scene.object = read_object(root.at("object"), base_folder);
  if (const auto estimate = root.find("estimate")) scene.estimate = read_estimate(*estimate);
  scene.robot = read_robot(root.find("robot"), base_folder, source);
  if (const auto physics = root.find("physics")) scene.physics = read_physics(*physics);
  if (const auto model = root.find("sensor_model")) scene.sensor_model = read_sensor_model(*model, scene.sensor_model);
  if (root.has("seed")) {
    const JsonView seed = root.at("seed");
    const long long value = seed.integer();
    if (value < 0) seed.fail("must be >= 0");
    scene.seed = static_cast<std::uint64_t>(value);
  }
  return scene;
}

Scene read_scene(const std::string& path) {
  const std::string text = read_file(path, std::size_t(16) << 20);
  const std::string base_folder = path == "-" ? std::string() : std::filesystem::path(path).parent_path().string();
  return parse_scene(text, input_name(path), base_folder);
}

Json scene_to_json(const Scene& scene) {
  Json document = make_document(kFormat, kVersion);
  const Eigen::Quaterniond& q = scene.object.orientation;
  document["object"] = {
      {"mesh", scene.object.mesh},
      {"position", to_json(scene.object.position)},
      {"quaternion", {q.x(), q.y(), q.z(), q.w()}},
      {"scale", scene.object.scale},
      {"density", scene.object.density},
  };
  if (scene.object.mass) document["object"]["mass"] = *scene.object.mass;
  Json estimate = {
      {"position_error", scene.estimate.position_error},
      {"size_error", scene.estimate.size_error},
  };
  if (scene.estimate.has_explicit_box) {
    estimate["center"] = to_json(scene.estimate.center);
    estimate["size"] = scene.estimate.size;
  }
  document["estimate"] = estimate;
  document["robot"] = {
      {"urdf", scene.robot.urdf},
      {"hand_profile", scene.robot.hand_profile},
      {"base_position", to_json(scene.robot.base_position)},
      {"base_yaw", scene.robot.base_yaw},
  };
  document["physics"] = {
      {"gravity", scene.physics.gravity},
      {"friction", scene.physics.friction},
      {"time_step", scene.physics.time_step},
      {"steps_per_control_step", scene.physics.steps_per_control_step},
  };
  document["sensor_model"] = scene.sensor_model.to_json();
  document["seed"] = scene.seed;
  return document;
}

std::string data_directory() {
  const char* data_dir = std::getenv("TOUCHGRASP_DATA_DIR");
  if (data_dir != nullptr && *data_dir != '\0') return data_dir;
  return TOUCHGRASP_DEFAULT_DATA_DIR;
}

TriangleMesh posed_object_mesh(const TriangleMesh& mesh_M, const SceneObject& object) {
  TriangleMesh mesh_W = mesh_M;
  const Eigen::Matrix3d R_WM = object.orientation.normalized().toRotationMatrix();
  for (Eigen::Vector3d& v : mesh_W.vertices) v = R_WM * (object.scale * v) + object.position;
  return mesh_W;
}

OrientedCloud posed_object_cloud(const OrientedCloud& cloud_M, const SceneObject& object) {
  OrientedCloud cloud_W = cloud_M;
  const Eigen::Matrix3d R_WM = object.orientation.normalized().toRotationMatrix();
  for (Eigen::Vector3d& p : cloud_W.positions) p = R_WM * (object.scale * p) + object.position;
  for (Eigen::Vector3d& n : cloud_W.normals) n = R_WM * n;
  return cloud_W;
}

}  // namespace tg
