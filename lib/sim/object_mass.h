#pragma once
// Mass, centre of mass and inertia of a closed triangle mesh of uniform
// density (the object during grasp execution), by the divergence theorem
// over signed tetrahedra from the origin (Mirtich 1996; Eberly's form).

#include <Eigen/Core>

#include "core/mesh.h"

namespace tg {

struct MassProperties {
  double volume = 0.0;                                   // m^3; <= 0 for an open or inside-out mesh
  double mass = 0.0;                                     // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         // mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     // about the COM, mesh axes
};

MassProperties mass_properties(const TriangleMesh& mesh, double density);

}  // namespace tg
