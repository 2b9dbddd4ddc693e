#pragma once
// Mass, centre of mass and inertia of a closed triangle mesh of uniform
// density (the object during grasp execution), by the divergence theorem
// over signed tetrahedra from the origin (Mirtich 1996; Eberly's form).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/mesh.h"
#include "scene/scene.h"

namespace tg {

struct MassProperties {
  double volume = 0.0;                                   // m^3; <= 0 for an open or inside-out mesh
  double mass = 0.0;                                     // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         // mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     // about the COM, mesh axes
};

MassProperties mass_properties(const TriangleMesh& mesh, double density);

// The object's mass for the simulation, from the mesh as the scene scales it:
// a closed outward mesh gives its own volume; any other (an open or
// non-manifold scan) its convex hull's, with a warning. The scene's "mass",
// when given, wins over its density (same centre of mass, inertia scaled).
struct ObjectMass {
  MassProperties properties;
  std::string basis;                  // "mesh" or "convex hull"
  std::vector<std::string> warnings;  // what was assumed, one sentence each
};
// Throws InputError naming object.mesh when not even the hull has a volume.
ObjectMass object_mass(const TriangleMesh& scaled_mesh, const SceneObject& object);

}  // namespace tg
