#pragma once
// Collision checking of the hand against the object as the explorer knows it:
// the contact cloud (optionally densified by its triangulated surface), never
// the true mesh. Const and thread safe after construction, so the planner can
// query it from any thread (OMPL's StateValidityChecker contract).
//
// A hand pose X_WH (hand frame H = TCP frame, in the world W) is valid when
//   - every hand shape keeps at least `safety_margin` from every cloud point
//     (and surface sample),
//   - no shape origin lies inside the object, judged from the cloud's outward
//     normals (a sparse cloud has gaps the hand could otherwise slip through
//     into the object: this is what refuses a target inside the cloud), and
//     only within the cloud's extent: where nothing was explored the cloud
//     says nothing, so a point beyond it is not called inside,
//   - every shape keeps `safety_margin` above the ground plane.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <memory>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"
#include "cloud_geometry/pca.h"
#include "approach/hand_shapes.h"
#include "approach/point_index.h"

namespace tg {

struct CollisionCheckOptions {
  // Smallest admitted distance between any hand shape and any cloud point (m).
  double safety_margin = 0.01;
  // Refuse poses with a shape origin behind the cloud's outward normals and
  // inside the cloud's extent (its bounding box in its principal axes).
  // Needs a cloud with normals; ignored (and recorded as such) without.
  bool inside_test = true;
  // Neighbours whose normals vote in the inside test.
  int inside_neighbours = 8;
  // Points farther than this from the nearest cloud point are outside (m);
  // every point inside an object of up to 20 cm is nearer to its surface.
  double inside_range = 0.1;
  // Keep the hand above the ground plane z = ground_height (m).
  bool check_ground = true;
  double ground_height = 0.0;
  // Sample spacing of the triangulated surface when one is given (m).
  double surface_spacing = 0.004;

  void check() const;  // InputError with a message on a bad value
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (approach_options.cpp).
void declare_options(OptionList& list, CollisionCheckOptions& options);

// Why a pose is (in)valid: the nearest obstacle.
struct ClearanceReport {
  double clearance = std::numeric_limits<double>::infinity();  // m, negative when in collision / inside
  int shape = -1;              // index of the hand shape that is nearest, -1 when none
  bool inside = false;         // a shape origin is inside the cloud
  bool ground = false;         // the nearest obstacle is the ground
};

class CloudCollisionChecker {
 public:
  // Inputs:
  //   cloud    contact cloud, world frame (normals used by the inside test)
  //   hand     collision shapes in the hand frame (open fingers)
  //   surface  optional triangulated surface of the cloud; its triangles are
  //            sampled at options.surface_spacing and checked like cloud points
  CloudCollisionChecker(const OrientedCloud& cloud, HandCollisionModel hand, CollisionCheckOptions options,
                        const TriangleMesh* surface = nullptr);

  // clearance(X_WH) > safety_margin, with early exits.
  bool is_valid(const Eigen::Isometry3d& X_WH) const;
  // Signed distance of the hand to the nearest obstacle point (m): exact for
  // the shapes, negative when a shape origin is inside the cloud. With
  // `below`, exact only where it is less than `below`; otherwise some value
  // at least `below` (and the report's shape and flags may be others): the
  // least clearance along a path needs each pose's value only where it is
  // less than the least so far, and the points farther from a shape than
  // that need not be visited.
  double clearance(const Eigen::Isometry3d& X_WH,
                   double below = std::numeric_limits<double>::infinity()) const {
    return report(X_WH, below).clearance;
  }
  ClearanceReport report(const Eigen::Isometry3d& X_WH, double below = std::numeric_limits<double>::infinity()) const;

  // Inside test of one point (see CollisionCheckOptions::inside_test).
  bool inside_cloud(const Eigen::Vector3d& p_W) const;

  const HandCollisionModel& hand() const { return hand_; }
  const CollisionCheckOptions& options() const { return options_; }
  bool inside_test_active() const { return options_.inside_test && !normals_.empty(); }
  std::size_t obstacle_point_count() const { return obstacles_.size(); }

 private:
  // Exact where less than `below` (clearance() above).
  double shape_clearance(const CollisionShape& shape, const Eigen::Isometry3d& X_WS, double below) const;
  double ground_clearance(const CollisionShape& shape, const Eigen::Isometry3d& X_WS) const;

  HandCollisionModel hand_;
  CollisionCheckOptions options_;
  PointIndex cloud_;          // cloud points only (inside test)
  std::vector<Eigen::Vector3d> normals_;
  PointIndex obstacles_;      // cloud points plus surface samples (distances)
  // The cloud's extent: bounding box of the points in their principal axes.
  PrincipalAxes extent_axes_;
  Eigen::Vector3d extent_min_ = Eigen::Vector3d::Zero(), extent_max_ = Eigen::Vector3d::Zero();
};

}  // namespace tg
