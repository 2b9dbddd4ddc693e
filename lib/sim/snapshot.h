#pragma once
// Pictures of a simulation state: the robot's collision shapes (as simulated:
// capsules, boxes, spheres) and the object as one coloured triangle mesh, to
// write as PLY and open in MeshLab.

#include <vector>

#include "core/mesh.h"
#include "core/ply_io.h"
#include "robot/robot_model.h"
#include "sim/simulation.h"

namespace tg {

struct ColoredMesh {
  TriangleMesh mesh;
  VertexColors colors;   // one colour per vertex
};

struct SnapshotOptions {
  int capsule_segments = 16;     // around a capsule / sphere
  bool include_object = true;
  void check() const;
};

class OptionList;
// The one declaration of the options above (snapshot.cpp).
void declare_options(OptionList& list, SnapshotOptions& options);

// Robot collision shapes at the given link poses (grey arm, light hand,
// sensor geometries orange).
ColoredMesh robot_mesh(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL,
                       const SnapshotOptions& options = {});
// One link's collision shapes in the link's own frame (colours as above):
// what a viewer moves by the link's recorded pose.
ColoredMesh link_mesh(const RobotModel& robot, int link, const SnapshotOptions& options = {});
// The robot in the simulation's current state, plus the object (blue).
ColoredMesh robot_mesh(const Simulation& simulation, const SnapshotOptions& options = {});
// Appends b to a.
void append(ColoredMesh& a, const ColoredMesh& b);

}  // namespace tg
