// Planning beyond the paper: antipodal pairs, quality filter, ranking; see grasp/planner.h.
#include "grasp/planner.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/option_list.h"
#include "grasp/mass_centre.h"

namespace tg {
namespace {

void add_target(const OrientedCloud& cloud, const Eigen::Vector3d& target, double radius,
                std::vector<GraspContact>& contacts) {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if ((cloud.positions[i] - target).squaredNorm() > radius * radius) continue;
    position += cloud.positions[i];
    normal += cloud.normals[i].normalized();
    ++count;
  }
  if (count == 0 || normal.norm() < 1e-9) return;
  contacts.push_back(GraspContact{position / count, normal.normalized()});
}

double bounding_radius(const OrientedCloud& cloud, const Eigen::Vector3d& centroid) {
  double radius = 0.0;
  for (const Eigen::Vector3d& p : cloud.positions) radius = std::max(radius, (p - centroid).norm());
  return radius;
}

Eigen::Vector3d centroid_of(const OrientedCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : cloud.positions) sum += p;
  return cloud.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(cloud.size()));
}

}  // namespace

GraspPlanningOptions GraspPlanningOptions::paper() {
  GraspPlanningOptions options;
  options.antipodal = false;
  options.quality = false;
  options.rank_by = "score";
  return options;
}

void GraspPlanningOptions::check(const std::string& source) const {
  check_declared(*this, source);
  if (rank_by == "quality" && !quality) {
    throw InputError("option --rank-by: quality needs the quality filter (--quality on)");
  }
}

Json GraspPlanningOptions::to_json() const { return declared_to_json(*this); }

double quality_filter(const GraspQuality& quality, double k_epsilon) {
  if (!quality.force_closure) return 0.0;
  return 1.0 + std::min(quality.epsilon / k_epsilon, 0.1);
}

std::vector<GraspContact> contacts_at_targets(const OrientedCloud& cloud, const Grasp& grasp, double contact_radius) {
  std::vector<GraspContact> contacts;
  add_target(cloud, grasp.thumb, contact_radius, contacts);
  add_target(cloud, grasp.index, contact_radius, contacts);
  add_target(cloud, grasp.middle, contact_radius, contacts);
  if (grasp.ring) add_target(cloud, *grasp.ring, contact_radius, contacts);
  if (grasp.pinkie) add_target(cloud, *grasp.pinkie, contact_radius, contacts);
  return contacts;
}

GraspSet plan_grasps_on_cloud(const FaceSet& faces, const OrientedCloud& cloud, const GraspFilterParameters& filters,
                              const GraspGeometryParameters& geometry, const GraspPlanningOptions& options) {
  TG_DEMAND(cloud.has_normals() || cloud.empty());
  GraspSet set = plan_grasps(faces, filters, geometry, options.threads);
  if (!options.beyond_paper()) return set;
  set.planning = options.to_json();
  // The lever arm of the object's weight about each planned grasp (grasp/mass_centre.h).
  set.mass_centre_estimate = hull_centroid(cloud.positions);
  if (!set.mass_centre_estimate && !cloud.empty()) set.mass_centre_estimate = centroid_of(cloud);
  if (options.antipodal && !cloud.empty()) {
    std::vector<Affordance> antipodal = antipodal_affordances(
        cloud, faces.principal_component, filters, geometry, options.quality_options.friction,
        options.antipodal_options,
        options.rank_by == "mass_centre" ? set.mass_centre_estimate : std::optional<Eigen::Vector3d>());
    set.affordances.insert(set.affordances.end(), std::make_move_iterator(antipodal.begin()),
                           std::make_move_iterator(antipodal.end()));
  }
  if (options.quality) {
    const Eigen::Vector3d centroid = centroid_of(cloud);
    const double torque_length = bounding_radius(cloud, centroid);
    for (Affordance& a : set.affordances) {
      if (!a.grasp) continue;  // the fifth filter only where a grasp is planned: the four already rejected the rest
      a.quality = torque_length > 0.0
                      ? grasp_quality(contacts_at_targets(cloud, *a.grasp, options.quality_options.contact_radius),
                                      centroid, torque_length, options.quality_options)
                      : GraspQuality{};
      a.quality_filter = quality_filter(*a.quality, options.k_epsilon);
      a.filters.score += a.quality_filter;
      a.filters.valid = a.filters.valid && a.quality_filter > 0.0;
      if (!a.filters.valid) a.grasp.reset();
    }
  }
  if (set.mass_centre_estimate) {
    for (Affordance& a : set.affordances) {
      if (!a.grasp) continue;
      a.mass_centre_offset = pinch_axis_lever(a.grasp->centre, a.grasp->plane_normal, *set.mass_centre_estimate);
    }
  }
  const auto epsilon = [](const Affordance& a) { return a.quality ? a.quality->epsilon : 0.0; };
  const auto offset = [](const Affordance& a) { return a.mass_centre_offset.value_or(0.0); };
  std::stable_sort(set.affordances.begin(), set.affordances.end(), [&](const Affordance& x, const Affordance& y) {
    if (x.filters.valid != y.filters.valid) return x.filters.valid;
    if (options.rank_by == "quality" && epsilon(x) != epsilon(y)) return epsilon(x) > epsilon(y);
    if (options.rank_by == "mass_centre" && offset(x) != offset(y)) return offset(x) < offset(y);
    return x.filters.score > y.filters.score;
  });
  return set;
}

GraspSet plan_grasps_from_cloud(const OrientedCloud& cloud, const HandProfile& hand,
                                const FaceExtractionOptions& faces, const GraspPlanningOptions& options) {
  require_input(cloud.has_normals(), "cloud", "planning needs a cloud with normals");
  return plan_grasps_on_cloud(extract_faces(cloud, faces), cloud, hand.filters, hand.geometry, options);
}

}  // namespace tg
