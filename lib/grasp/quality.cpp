// Force closure and the Ferrari-Canny L1 epsilon; see grasp/quality.h.
#include "grasp/quality.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/error.h"
#include "core/option_list.h"
#include "core/qhull_hull.h"


namespace tg {
namespace {

// Singular values below this fraction of the largest count as zero: the
// wrenches then span fewer than 6 dimensions.
constexpr double kRankTolerance = 1e-9;
// The origin counts as inside only when farther than this from every facet.
constexpr double kInsideMargin = 1e-12;

// Rank of the wrenches minus `offset` (zero: the linear span; the first
// wrench: the dimension of their affine hull).
int rank_about(const std::vector<Wrench>& wrenches, const Wrench& offset) {
  if (wrenches.empty()) return 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> matrix(6, static_cast<Eigen::Index>(wrenches.size()));
  for (std::size_t i = 0; i < wrenches.size(); ++i) matrix.col(static_cast<Eigen::Index>(i)) = wrenches[i] - offset;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(matrix);
  const Eigen::VectorXd& values = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (values(0) > 0.0 && values(i) > kRankTolerance * values(0)) ++rank;
  return rank;
}

// Smallest distance from the origin to a facet of the convex hull of
// `wrenches` (which span 6D): positive when the origin is strictly inside,
// otherwise <= 0. qhull's facet hyperplanes are normal . x + offset = 0 with
// unit outward normals, so the origin's signed distance is -offset.
double origin_clearance(const std::vector<Wrench>& wrenches) {
  std::vector<coordT> points;
  points.reserve(wrenches.size() * 6);
  for (const Wrench& w : wrenches)
    for (int k = 0; k < 6; ++k) points.push_back(w(k));
  double clearance = std::numeric_limits<double>::infinity();
  if (!for_each_hull_facet(6, points, [&](const facetT& facet) { clearance = std::min(clearance, -facet.offset); })) {
    clearance = -1.0;
  }
  // A failure (wrenches nearly in a hyperplane, beyond what the affine rank
  // test caught) leaves clearance -1: no force closure is claimed.
  return clearance;
}

}  // namespace

void GraspQualityOptions::check(const std::string& source) const { check_declared(*this, source); }

void tangent_frame(const Eigen::Vector3d& d, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d(k)) < std::abs(d(least))) least = k;
  t1 = d.cross(Eigen::Vector3d::Unit(least)).normalized();
  t2 = d.cross(t1);
}

std::vector<Wrench> primitive_wrenches(const std::vector<GraspContact>& contacts, const Eigen::Vector3d& torque_origin,
                                       double torque_length, const GraspQualityOptions& options) {
  TG_DEMAND(torque_length > 0.0);
  std::vector<Wrench> wrenches;
  const auto add = [&](const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
    Wrench w;
    w << force, torque / torque_length;
    wrenches.push_back(w);
  };
  for (const GraspContact& contact : contacts) {
    const Eigen::Vector3d d = -contact.normal.normalized();
    Eigen::Vector3d t1, t2;
    tangent_frame(d, t1, t2);
    const Eigen::Vector3d arm = contact.position - torque_origin;
    for (int k = 0; k < options.cone_edges; ++k) {
      const double angle = 2.0 * kPi * k / options.cone_edges;
      const Eigen::Vector3d f = d + options.friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
      add(f, arm.cross(f));
    }
    if (options.torsional_friction > 0.0) {
      add(d, arm.cross(d) + options.torsional_friction * d);
      add(d, arm.cross(d) - options.torsional_friction * d);
    }
  }
  return wrenches;
}

GraspQuality wrench_space_quality(const std::vector<Wrench>& wrenches) {
  GraspQuality quality;
  quality.wrench_rank = rank_about(wrenches, Wrench::Zero());
  if (quality.wrench_rank < 6) return quality;
  // Wrenches spanning 6D may still lie in a hyperplane that misses the origin
  // (all from one side): their hull is flat, the origin outside it.
  if (rank_about(wrenches, wrenches.front()) < 6) return quality;
  const double clearance = origin_clearance(wrenches);
  if (clearance > kInsideMargin) {
    quality.force_closure = true;
    quality.epsilon = clearance;
  }
  return quality;
}

GraspQuality grasp_quality(const std::vector<GraspContact>& contacts, const Eigen::Vector3d& torque_origin,
                           double torque_length, const GraspQualityOptions& options) {
  GraspQuality quality = wrench_space_quality(primitive_wrenches(contacts, torque_origin, torque_length, options));
  quality.contact_count = static_cast<int>(contacts.size());
  return quality;
}

}  // namespace tg
