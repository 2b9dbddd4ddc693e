#pragma once
// The hand's collision model as the approach planner sees it: primitive
// shapes (spheres, capsules, boxes) fixed in the hand frame H, which is the
// TCP frame of the hand profile, for one finger configuration (open fingers
// during the approach). Built from the URDF's collision geometry
// (execute/hand_model.h) or written inline in tests.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace tg {

enum class ShapeKind { sphere, capsule, box };

struct CollisionShape {
  ShapeKind kind = ShapeKind::sphere;
  std::string link;                                   // robot link it came from (for messages)
  Eigen::Isometry3d X_HS = Eigen::Isometry3d::Identity();  // shape frame in the hand frame
  double radius = 0.0;                                // sphere and capsule (m)
  double half_length = 0.0;                           // capsule: half the axis segment, along the shape's z (m)
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box (m)

  // Radius of a ball about the shape origin that holds the whole shape.
  double bounding_radius() const;
  // Signed distance from the shape to a point given in the shape frame:
  // positive outside, negative inside.
  double signed_distance(const Eigen::Vector3d& p_S) const;
};

struct HandCollisionModel {
  std::vector<CollisionShape> shapes;
};

// Convenience constructors (shape frames in the hand frame H).
CollisionShape make_sphere(const Eigen::Vector3d& p_H, double radius, std::string link = "");
// A capsule whose axis runs from a_H to b_H.
CollisionShape make_capsule(const Eigen::Vector3d& a_H, const Eigen::Vector3d& b_H, double radius,
                            std::string link = "");
CollisionShape make_box(const Eigen::Isometry3d& X_HS, const Eigen::Vector3d& half_extents,
                        std::string link = "");

}  // namespace tg
