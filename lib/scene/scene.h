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

struct Scene {
  std::string source;                    // the file it was read from
  SceneObject object;
  SceneEstimate estimate;
  SceneRobot robot;
  ScenePhysics physics;
  std::uint64_t seed = 1;

  // Seconds per control step (time_step * steps_per_control_step).
  double control_period() const { return physics.time_step * physics.steps_per_control_step; }
};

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
