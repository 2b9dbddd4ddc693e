// Antipodal affordances on cloud patches; see grasp/antipodal.h.
#include "grasp/antipodal.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "core/option_list.h"
#include "cloud_geometry/polygon.h"
#include "grasp/mass_centre.h"

namespace tg {
namespace {

// Corners of the polygon that stands for a patch's disc.
constexpr int kDiscCorners = 16;

std::vector<int> points_within(const OrientedCloud& cloud, const Eigen::Vector3d& centre, double radius) {
  std::vector<int> found;
  const double squared = radius * radius;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if ((cloud.positions[i] - centre).squaredNorm() <= squared) found.push_back(static_cast<int>(i));
  return found;
}

Eigen::Vector3d mean_normal(const OrientedCloud& cloud, const std::vector<int>& members) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : members) sum += cloud.normals[i];
  return sum;
}

// The Face of a patch, or nothing when the members do not make one.
std::optional<Face> patch_face(const OrientedCloud& cloud, const std::vector<int>& members,
                               const AntipodalOptions& options) {
  if (static_cast<int>(members.size()) < options.min_points) return std::nullopt;
  const Eigen::Vector3d normal_sum = mean_normal(cloud, members);
  if (normal_sum.norm() < 1e-9) return std::nullopt;
  Face face;
  face.id = -1;
  face.members = members;
  face.normal = normal_sum.normalized();
  face.normal_method = "mean_normal";
  for (int i : members) face.centroid += cloud.positions[i];
  face.centroid /= static_cast<double>(members.size());
  const PlaneFrame frame = make_plane_frame(face.centroid, face.normal);
  double squared_residuals = 0.0;
  double extent = 0.0;
  for (int i : members) {
    extent = std::max(extent, frame.to_plane(cloud.positions[i]).norm());
    const double offset = (cloud.positions[i] - face.centroid).dot(face.normal);
    squared_residuals += offset * offset;
    face.max_normal_deviation = std::max(
        face.max_normal_deviation, std::acos(std::clamp(cloud.normals[i].normalized().dot(face.normal), -1.0, 1.0)));
  }
  face.rms_residual = std::sqrt(squared_residuals / static_cast<double>(members.size()));
  // The disc the members reach, as a regular polygon, counter-clockwise about the normal.
  Polygon2 disc;
  for (int k = 0; k < kDiscCorners; ++k) {
    const double angle = 2.0 * kPi * k / kDiscCorners;
    disc.emplace_back(extent * std::cos(angle), extent * std::sin(angle));
  }
  face.area = polygon_area(disc);
  for (const Eigen::Vector2d& q : disc) face.boundary.push_back(frame.to_world(q));
  return face;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  return (a - b).squaredNorm() <= radius * radius;
}

}  // namespace

void AntipodalOptions::check(const std::string& source) const { check_declared(*this, source); }

std::vector<Face> antipodal_patches(const OrientedCloud& cloud, const AntipodalOptions& options,
                                    std::vector<int>* seeds_out) {
  TG_DEMAND(cloud.has_normals());
  std::vector<int> seeds;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool spaced = std::none_of(seeds.begin(), seeds.end(), [&](int s) {
      return near(cloud.positions[s], cloud.positions[i], options.seed_spacing);
    });
    if (spaced) seeds.push_back(static_cast<int>(i));
  }
  std::vector<Face> patches;
  std::vector<int> kept_seeds;
  const double cos_normal = std::cos(options.normal_angle);
  for (int seed : seeds) {
    const std::vector<int> around = points_within(cloud, cloud.positions[seed], options.patch_radius);
    const Eigen::Vector3d smoothed = mean_normal(cloud, around);
    if (smoothed.norm() < 1e-9) continue;
    const Eigen::Vector3d direction = smoothed.normalized();
    std::vector<int> members;
    for (int i : around)
      if (cloud.normals[i].normalized().dot(direction) >= cos_normal) members.push_back(i);
    if (std::optional<Face> face = patch_face(cloud, members, options)) {
      patches.push_back(std::move(*face));
      kept_seeds.push_back(seed);
    }
  }
  if (seeds_out) *seeds_out = kept_seeds;
  return patches;
}

double patch_curvature(const OrientedCloud& cloud, const Face& patch) {
  const Eigen::Matrix3d tangential = Eigen::Matrix3d::Identity() - patch.normal * patch.normal.transpose();
  double numerator = 0.0, denominator = 0.0;
  for (int i : patch.members) {
    const Eigen::Vector3d dp = tangential * (cloud.positions[i] - patch.centroid);
    const Eigen::Vector3d dn = tangential * (cloud.normals[i].normalized() - patch.normal);
    numerator += dn.dot(dp);
    denominator += dp.dot(dp);
  }
  return denominator > 0.0 ? numerator / denominator : 0.0;
}

std::vector<Affordance> antipodal_affordances(const OrientedCloud& cloud, const Eigen::Vector3d& principal_component,
                                              const GraspFilterParameters& filters,
                                              const GraspGeometryParameters& geometry, double friction,
                                              const AntipodalOptions& options,
                                              const std::optional<Eigen::Vector3d>& prefer_near) {
  std::vector<int> seeds;
  const std::vector<Face> patches = antipodal_patches(cloud, options, &seeds);
  const double cos_cone = std::cos(std::atan(friction));
  GraspFilterParameters patch_filters = filters;
  patch_filters.a_min = options.a_min;  // the hand's by default
  struct Candidate {
    std::size_t i, j;
    FilterOutputs filters;
    double offset;  // horizontal distance of the grasp centre from prefer_near; 0 without
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    for (std::size_t j = i + 1; j < patches.size(); ++j) {
      const Eigen::Vector3d between = patches[j].centroid - patches[i].centroid;
      const double distance = between.norm();
      if (distance < filters.d_min || distance > filters.d_max || distance <= 0.0) continue;
      const Eigen::Vector3d l = between / distance;
      if (-patches[i].normal.dot(l) < cos_cone || patches[j].normal.dot(l) < cos_cone) continue;
      const FilterOutputs o = evaluate_pair(patches[i], patches[j], patch_filters);
      if (!o.valid) continue;
      // The lever of the grasp grasp_for_pair makes (centre and pinch axis as there).
      const double offset =
          prefer_near ? pinch_axis_lever(0.5 * (patches[i].centroid + patches[j].centroid),
                                         grasping_plane_normal(patches[i].normal, patches[j].normal), *prefer_near)
                      : 0.0;
      candidates.push_back(Candidate{i, j, o, offset});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& x, const Candidate& y) {
    if (x.offset != y.offset) return x.offset < y.offset;
    if (x.filters.score != y.filters.score) return x.filters.score > y.filters.score;
    if (seeds[x.i] != seeds[y.i]) return seeds[x.i] < seeds[y.i];
    return seeds[x.j] < seeds[y.j];
  });
  std::vector<Affordance> affordances;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(affordances.size()) >= options.max_affordances) break;
    const Eigen::Vector3d& a = cloud.positions[seeds[c.i]];
    const Eigen::Vector3d& b = cloud.positions[seeds[c.j]];
    const bool duplicate = std::any_of(affordances.begin(), affordances.end(), [&](const Affordance& kept) {
      const Eigen::Vector3d& p = cloud.positions[kept.point_1];
      const Eigen::Vector3d& q = cloud.positions[kept.point_2];
      const double r = options.patch_radius;
      return (near(a, p, r) && near(b, q, r)) || (near(a, q, r) && near(b, p, r));
    });
    if (duplicate) continue;
    Affordance affordance;
    affordance.source = AffordanceSource::antipodal;
    affordance.face_1 = -1;
    affordance.face_2 = -1;
    affordance.point_1 = seeds[c.i];
    affordance.point_2 = seeds[c.j];
    affordance.filters = c.filters;
    affordance.grasp = grasp_for_pair(patches[c.i], patches[c.j], principal_component, geometry);
    affordances.push_back(std::move(affordance));
  }
  return affordances;
}

}  // namespace tg
