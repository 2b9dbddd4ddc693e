#pragma once
// A scene built around any mesh file (make-scene --mesh): the mesh centred
// on its bounding box or its surface centroid, scaled, placed at a position
// with a yaw, and what a user should know before exploring it: whether any
// extent fits the hand's span, whether the arm reaches it (docs/robot.md,
// "Reach").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "scene/scene.h"

namespace tg {

enum class MeshCentre { bounding_box, centroid };

struct MeshPlacement {
  // The mesh point put at `position`: the centre of its bounding box, or
  // the area-weighted centroid of its surface (defined for open scans too).
  MeshCentre centre = MeshCentre::bounding_box;
  // Scale applied to the mesh (a file in millimetres: 0.001); ignored when
  // longest_side > 0, which scales the bounding box's longest side to it (m).
  double scale = 1.0;
  double longest_side = 0.0;
  // Where the centre goes (world, m): by default where the paper's objects are (data/scenes/sphere.json).
  Eigen::Vector3d position = Eigen::Vector3d(0.40, 0.0, 0.20);
  double yaw = 0.0;  // rad, about the vertical axis through the centre

  // Throws InputError for a scale or side that is not positive and finite.
  void check() const;
};

// The arm's reach for an object centre's horizontal distance from the arm
// base (docs/robot.md, "Reach", the 20 cm object): grasps from above, and
// exploration from all sides.
constexpr double kReachFromAboveMin = 0.30, kReachFromAboveMax = 0.80;
constexpr double kReachAllSidesMin = 0.35, kReachAllSidesMax = 0.50;

struct MeshScene {
  Scene scene;                          // object placed, every other field at its default
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  // scaled bounding-box edges, mesh axes (m)
  std::vector<std::string> warnings;    // one sentence each; empty when nothing stands out
};

// `mesh_path` is written into the scene as given (resolve it before).
// hand_span is the hand's d_max (data/hands/frh4.json: 0.10 m).
MeshScene scene_from_mesh(const TriangleMesh& mesh_M, const std::string& mesh_path, const MeshPlacement& placement,
                          double hand_span);

}  // namespace tg
