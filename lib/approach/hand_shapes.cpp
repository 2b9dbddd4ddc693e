#include "approach/hand_shapes.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"

namespace tg {

double CollisionShape::bounding_radius() const {
  switch (kind) {
    case ShapeKind::sphere: return radius;
    case ShapeKind::capsule: return half_length + radius;
    case ShapeKind::box: return half_extents.norm();
  }
  return 0.0;
}

double CollisionShape::signed_distance(const Eigen::Vector3d& p_S) const {
  switch (kind) {
    case ShapeKind::sphere: return p_S.norm() - radius;
    case ShapeKind::capsule: {
      const double z = std::clamp(p_S.z(), -half_length, half_length);
      return (p_S - Eigen::Vector3d(0.0, 0.0, z)).norm() - radius;
    }
    case ShapeKind::box: {
      const Eigen::Vector3d q = p_S.cwiseAbs() - half_extents;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(q.maxCoeff(), 0.0);
      return outside + inside;
    }
  }
  return 0.0;
}

CollisionShape make_sphere(const Eigen::Vector3d& p_H, double radius, std::string link) {
  CollisionShape shape;
  shape.kind = ShapeKind::sphere;
  shape.link = std::move(link);
  shape.X_HS.translation() = p_H;
  shape.radius = radius;
  return shape;
}

CollisionShape make_capsule(const Eigen::Vector3d& a_H, const Eigen::Vector3d& b_H, double radius,
                            std::string link) {
  CollisionShape shape;
  shape.kind = ShapeKind::capsule;
  shape.link = std::move(link);
  shape.radius = radius;
  const Eigen::Vector3d axis = b_H - a_H;
  shape.half_length = 0.5 * axis.norm();
  shape.X_HS.translation() = 0.5 * (a_H + b_H);
  if (shape.half_length > 0.0)
    shape.X_HS.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  return shape;
}

CollisionShape make_box(const Eigen::Isometry3d& X_HS, const Eigen::Vector3d& half_extents, std::string link) {
  TG_DEMAND((half_extents.array() >= 0.0).all());
  CollisionShape shape;
  shape.kind = ShapeKind::box;
  shape.link = std::move(link);
  shape.X_HS = X_HS;
  shape.half_extents = half_extents;
  return shape;
}

}  // namespace tg
