#pragma once
// The `scene` document (docs/formats.md): the object, the rough estimate the
// explorer gets (Sec. IV-A), the robot, the physics and the seed. Every field
// but object.mesh and object.position has a default. Paths in a scene are
// relative to the scene file's folder.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

struct SceneObject {
  std::string mesh;                               // resolved path of the OFF/PLY/STL/OBJ model
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the mesh origin, world frame (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // from "rpy" or "quaternion"
  double scale = 1.0;                             // applied to the mesh before the pose
  double density = 500.0;                         // kg/m^3, for execution (dynamic body)
  // The object's mass (kg) when the scene gives it ("mass"): it wins over
  // the density, and is what an open scan (no enclosed volume) needs.
  std::optional<double> mass;
};

// The rough initial estimate of Sec. IV-A: the true bounding box of the
// object, disturbed by a seeded error of the given size, unless given
// explicitly.
struct SceneEstimate {
  double position_error = 0.01;   // m, magnitude of a random offset of the box centre
  double size_error = 0.1;        // relative, random scale of the box edge within [1-e, 1+e]
  bool has_explicit_box = false;  // "center"/"size" given in the file
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double size = 0.0;              // edge of the cubical box (m)
};

struct SceneRobot {
  std::string urdf;               // resolved; default data/robots/rm501_frh4.urdf
  std::string hand_profile;       // resolved; default data/hands/frh4.json
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // arm base in the world
  double base_yaw = 0.0;
};

struct ScenePhysics {
  double gravity = 9.81;                 // m/s^2 along -Z
  double friction = 0.5;                 // Coulomb mu
  double time_step = 0.004;              // s per simulation step
  int steps_per_control_step = 10;       // the paper's 10 (a control step of 40 ms)
};

// The tactile sensors' model (docs/robot.md, "Tactile sensor model"): how a
// pressed sensor reports a contact. A contact's position is the pressed point
// of the sensor's own collision shape, never a point of the object; its
// orientation is that shape's outward normal there. The defaults and where
// they come from:
// - taxel_pitch 3.4 mm: the taxel pitch of the Weiss Robotics DSA 9205
//   fingertip array (6 x 14 taxels at 3.4 mm; datasheet), the kind of pad the
//   FRH-4 hand carries. Positions snap to the centre of their taxel on the
//   sensor's surface (0: continuous).
// - activation_force 0.05 N: an assumption, not a datasheet figure: a
//   resistive pad's threshold of a few kPa over one 3.4 mm taxel (11.6 mm^2)
//   is 0.03-0.06 N. The paper names contact force thresholding as a sensor
//   characteristic it did not model (Sec. III).
// - position_noise 0.5 mm (sd per axis): an assumption for the error of the
//   fingertip's pose from the joint encoders and the pad's mounting, the same
//   order as the repeatability of small arms; within a taxel's size.
// - orientation_noise_deg 2 (sd per tangent axis): an assumption of the same
//   origin (about 1 degree of joint-angle error per distal joint).
// - dropout 0.01: an assumption: the share of readings lost (a dead taxel,
//   a missed frame).
// The noise and dropout draws come from an engine seeded from the scene's
// seed only (its own stream).
struct TactileSensorModel {
  // True: the old exact contacts (the nearest point of the touched object
  // triangle, every contact sensed), for ablation; the other fields are unused.
  bool ideal = false;
  double position_noise = 0.0005;        // m, sd of a Gaussian offset per axis
  double orientation_noise_deg = 2.0;    // degrees, sd of a tilt per tangent axis
  double taxel_pitch = 0.0034;           // m, 0: no quantisation
  double activation_force = 0.05;        // N: lower normal force of a contact point is not sensed
  double dropout = 0.01;                 // probability that a contact point is not reported

  // Throws InputError naming the field.
  void check(const std::string& source) const;
  Json to_json() const;
};

struct Scene {
  std::string source;                    // the file it was read from
  SceneObject object;
  SceneEstimate estimate;
  SceneRobot robot;
  ScenePhysics physics;
  TactileSensorModel sensor_model;       // "sensor_model"; tools may override it
  std::uint64_t seed = 1;

  // Seconds per control step (time_step * steps_per_control_step).
  double control_period() const { return physics.time_step * physics.steps_per_control_step; }
};

// Reads a "sensor_model" object over `model` (unknown keys refused).
TactileSensorModel read_sensor_model(const JsonView& view, TactileSensorModel model);

// Reads and checks a scene; InputError names the file and field.
Scene read_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_folder);
// The scene as JSON, with every default filled in (written into logs and results).
Json scene_to_json(const Scene& scene);

// The object's mesh as the scene places it: scaled about its origin, then
// rotated and moved to the scene's pose (p_W = R (s p_M) + t).
TriangleMesh posed_object_mesh(const TriangleMesh& mesh_M, const SceneObject& object);
// A cloud in the object's mesh frame (e.g. sample-surface's) moved the same
// way: points as the mesh, normals rotated.
OrientedCloud posed_object_cloud(const OrientedCloud& cloud_M, const SceneObject& object);

// Folder that holds the bundled data (objects, robots, hands, scenes): the
// TOUCHGRASP_DATA_DIR environment variable, or the source tree's data/.
std::string data_directory();

}  // namespace tg
