#include "approach/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"

namespace tg {
namespace {

// Points on a regular barycentric grid over each triangle, no two
// neighbours farther apart than `spacing`.
std::vector<Eigen::Vector3d> sample_surface(const TriangleMesh& surface, double spacing) {
  std::vector<Eigen::Vector3d> samples;
  for (const auto& t : surface.triangles) {
    const Eigen::Vector3d& a = surface.vertices[t[0]];
    const Eigen::Vector3d& b = surface.vertices[t[1]];
    const Eigen::Vector3d& c = surface.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        samples.push_back(a + u * (b - a) + v * (c - a));
      }
  }
  return samples;
}

std::vector<Eigen::Vector3d> obstacle_points(const OrientedCloud& cloud, const TriangleMesh* surface,
                                             double spacing) {
  std::vector<Eigen::Vector3d> points = cloud.positions;
  if (surface != nullptr) {
    const std::vector<Eigen::Vector3d> samples = sample_surface(*surface, spacing);
    points.insert(points.end(), samples.begin(), samples.end());
  }
  return points;
}

const CollisionCheckOptions& checked(const CollisionCheckOptions& options) {
  options.check();
  return options;
}

}  // namespace

CloudCollisionChecker::CloudCollisionChecker(const OrientedCloud& cloud, HandCollisionModel hand,
                                             CollisionCheckOptions options, const TriangleMesh* surface)
    : hand_(std::move(hand)),
      options_(checked(options)),
      cloud_(cloud.positions),
      normals_(cloud.normals),
      obstacles_(obstacle_points(cloud, surface, options.surface_spacing)),
      extent_axes_(principal_axes(cloud.positions)) {
  TG_DEMAND(cloud.consistent());
  extent_min_.setConstant(std::numeric_limits<double>::infinity());
  extent_max_.setConstant(-std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3d& p_W : cloud.positions) {
    const Eigen::Vector3d p_A = extent_axes_.axes.transpose() * (p_W - extent_axes_.centroid);
    extent_min_ = extent_min_.cwiseMin(p_A);
    extent_max_ = extent_max_.cwiseMax(p_A);
  }
}

double CloudCollisionChecker::ground_clearance(const CollisionShape& shape, const Eigen::Isometry3d& X_WS) const {
  const double centre_z = X_WS.translation().z();
  double reach = 0.0;  // how far the shape extends below its origin
  switch (shape.kind) {
    case ShapeKind::sphere: reach = shape.radius; break;
    case ShapeKind::capsule: reach = shape.radius + shape.half_length * std::abs(X_WS.linear()(2, 2)); break;
    case ShapeKind::box: reach = X_WS.linear().row(2).cwiseAbs().dot(shape.half_extents); break;
  }
  return centre_z - reach - options_.ground_height;
}

double CloudCollisionChecker::shape_clearance(const CollisionShape& shape, const Eigen::Isometry3d& X_WS,
                                             double below) const {
  // The point nearest the shape origin bounds the answer from above (the
  // origin lies in the shape); every point nearer the shape than that bound
  // (or than `below`, when less) lies within bound + bounding_radius of the
  // origin, since the shape lies within bounding_radius of it.
  const Eigen::Vector3d origin = X_WS.translation();
  std::size_t nearest = 0;
  double nearest_distance = 0.0;
  if (!obstacles_.nearest(origin, nearest, nearest_distance)) return std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_SW = X_WS.inverse();
  double best = shape.signed_distance(X_SW * obstacles_.point(nearest));
  // A minimum does not depend on the order of the points.
  obstacles_.visit_within(origin, std::max(std::min(best, below), 0.0) + shape.bounding_radius(), [&](std::size_t i) {
    best = std::min(best, shape.signed_distance(X_SW * obstacles_.point(i)));
    return true;
  });
  return best;
}

bool CloudCollisionChecker::is_valid(const Eigen::Isometry3d& X_WH) const {
  const double margin = options_.safety_margin;
  for (const CollisionShape& shape : hand_.shapes) {
    const Eigen::Isometry3d X_WS = X_WH * shape.X_HS;
    if (options_.check_ground && ground_clearance(shape, X_WS) <= margin) return false;
    const Eigen::Isometry3d X_SW = X_WS.inverse();
    bool colliding = false;  // some point within the margin; found in any order
    obstacles_.visit_within(X_WS.translation(), shape.bounding_radius() + margin, [&](std::size_t i) {
      colliding = shape.signed_distance(X_SW * obstacles_.point(i)) <= margin;
      return !colliding;
    });
    if (colliding) return false;
  }
  if (inside_test_active())
    for (const CollisionShape& shape : hand_.shapes)
      if (inside_cloud(X_WH * shape.X_HS.translation())) return false;
  return true;
}

ClearanceReport CloudCollisionChecker::report(const Eigen::Isometry3d& X_WH, double below) const {
  ClearanceReport report;
  for (std::size_t s = 0; s < hand_.shapes.size(); ++s) {
    const CollisionShape& shape = hand_.shapes[s];
    const Eigen::Isometry3d X_WS = X_WH * shape.X_HS;
    // A shape replaces the nearest so far only when strictly nearer, so the
    // nearest so far bounds what needs to be exact as `below` does.
    const double to_points = shape_clearance(shape, X_WS, std::min(report.clearance, below));
    if (to_points < report.clearance) {
      report = ClearanceReport{to_points, static_cast<int>(s), false, false};
    }
    if (options_.check_ground) {
      const double to_ground = ground_clearance(shape, X_WS);
      if (to_ground < report.clearance) report = ClearanceReport{to_ground, static_cast<int>(s), false, true};
    }
  }
  if (inside_test_active()) {
    for (std::size_t s = 0; s < hand_.shapes.size(); ++s) {
      const Eigen::Vector3d origin = X_WH * hand_.shapes[s].X_HS.translation();
      if (!inside_cloud(origin)) continue;
      std::size_t nearest = 0;
      double distance = 0.0;
      cloud_.nearest(origin, nearest, distance);
      // Inside: the distance to the surface, counted negative.
      const double depth = -distance;
      if (depth < report.clearance) report = ClearanceReport{depth, static_cast<int>(s), true, false};
    }
  }
  return report;
}

bool CloudCollisionChecker::inside_cloud(const Eigen::Vector3d& p_W) const {
  if (normals_.empty()) return false;
  // The cheap refusals first: each is decided without the k neighbours.
  // Beyond the explored extent the normals of the nearest points are those
  // of the neighbouring explored faces, behind whose planes every point of an
  // unexplored side lies: there the cloud cannot tell inside from outside.
  const Eigen::Vector3d p_A = extent_axes_.axes.transpose() * (p_W - extent_axes_.centroid);
  if ((p_A.array() < extent_min_.array()).any() || (p_A.array() > extent_max_.array()).any()) return false;
  std::size_t nearest = 0;
  double nearest_distance = 0.0;
  if (!cloud_.nearest(p_W, nearest, nearest_distance) || nearest_distance > options_.inside_range) return false;
  const std::vector<std::size_t> neighbours =
      cloud_.k_nearest(p_W, static_cast<std::size_t>(options_.inside_neighbours));
  // Each neighbour votes with the cosine between its outward normal and the
  // direction from it to the point: behind the surface is negative.
  double vote = 0.0;
  for (std::size_t i : neighbours) {
    const Eigen::Vector3d from_surface = p_W - cloud_.point(i);
    const double length = from_surface.norm();
    if (length <= 0.0) continue;
    vote += normals_[i].dot(from_surface) / length;
  }
  return vote < 0.0;
}

}  // namespace tg
