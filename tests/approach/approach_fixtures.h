#pragma once
// Inline fixtures of the plan tests: a contact cloud sampled from a box and a
// small hand made of a palm box and five finger capsules.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/cloud.h"
#include "approach/hand_shapes.h"

namespace tg::test {

// Points on a regular grid over the faces of an axis-aligned box with centre
// c and half extents e, spacing about `spacing`, outward normals.
inline OrientedCloud box_cloud(const Eigen::Vector3d& c, const Eigen::Vector3d& e, double spacing) {
  OrientedCloud cloud;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, int(std::ceil(2 * e[u] / spacing)));
    const int nv = std::max(1, int(std::ceil(2 * e[v] / spacing)));
    for (int side = -1; side <= 1; side += 2)
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          Eigen::Vector3d p = c;
          p[axis] += side * e[axis];
          p[u] += -e[u] + 2 * e[u] * i / nu;
          p[v] += -e[v] + 2 * e[v] * j / nv;
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          n[axis] = side;
          cloud.positions.push_back(p);
          cloud.normals.push_back(n);
        }
  }
  return cloud;
}

// A hand in its own frame H: palm normal +z, fingers open along +z in front
// of the palm, the thumb at -y opposing four fingers at +y (about the size of
// the FRH-4: palm 9 x 9 x 3 cm, fingers 9 cm long, radius 1 cm).
inline HandCollisionModel test_hand() {
  HandCollisionModel hand;
  Eigen::Isometry3d X_HP = Eigen::Isometry3d::Identity();
  X_HP.translation() = Eigen::Vector3d(0, 0, -0.015);
  hand.shapes.push_back(make_box(X_HP, Eigen::Vector3d(0.045, 0.045, 0.015), "palm"));
  hand.shapes.push_back(make_capsule({0.0, -0.05, 0.0}, {0.0, -0.06, 0.09}, 0.01, "thumb"));
  for (int f = 0; f < 4; ++f) {
    const double x = -0.033 + 0.022 * f;
    hand.shapes.push_back(make_capsule({x, 0.05, 0.0}, {x, 0.06, 0.09}, 0.01, "finger"));
  }
  return hand;
}

// A pose with origin p whose z axis is `z` and whose y axis is as close to
// `y` as it can be.
inline Eigen::Isometry3d pose_from_axes(const Eigen::Vector3d& p, const Eigen::Vector3d& z, const Eigen::Vector3d& y) {
  const Eigen::Vector3d zz = z.normalized();
  const Eigen::Vector3d xx = y.cross(zz).normalized();
  const Eigen::Vector3d yy = zz.cross(xx);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = xx;
  X.linear().col(1) = yy;
  X.linear().col(2) = zz;
  X.translation() = p;
  return X;
}

}  // namespace tg::test
