#include "explore/exploration_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace tg {

namespace {
void require(bool condition, const char* name, const std::string& what) {
  if (!condition) throw InputError(std::string("option --") + name + ": " + what);
}
bool positive(double v) { return v > 0.0 && std::isfinite(v); }
}  // namespace

void SourcePlacementOptions::check() const {
  require(estimate_grid >= 2 && estimate_grid <= 20, "estimate-grid", "must be in [2, 20]");
  require(positive(estimate_grid_scale), "estimate-grid-scale", "must be > 0");
  require(positive(reach_radius), "reach-radius", "must be > 0 (m)");
  require(estimate_reach_fraction >= 0.0 && estimate_reach_fraction <= 1.0, "estimate-reach-fraction",
          "must be in [0, 1]");
  require(positive(isolation_radius), "isolation-radius", "must be > 0 (m)");
  require(positive(isolated_charge_offset), "isolated-charge-offset", "must be > 0 (m)");
  require(gap_interval >= 1, "gap-interval", "must be >= 1");
  require(gap_count >= 0, "gap-count", "must be >= 0");
  require(gap_min_area >= 0.0 && std::isfinite(gap_min_area), "gap-min-area", "must be >= 0 (m^2)");
  require(gap_min_contacts >= 4, "gap-min-contacts", "must be >= 4 (a triangulation needs 4 points)");
}

Json SourcePlacementOptions::to_json() const {
  return Json{{"estimate_grid", estimate_grid},
              {"estimate_grid_scale", estimate_grid_scale},
              {"reach_radius", reach_radius},
              {"estimate_reach_fraction", estimate_reach_fraction},
              {"delete_on_contact", delete_on_contact},
              {"isolated_charges", isolated_charges},
              {"isolation_radius", isolation_radius},
              {"isolated_charge_offset", isolated_charge_offset},
              {"gap_sources", gap_sources},
              {"gap_interval", gap_interval},
              {"gap_count", gap_count},
              {"gap_min_area", gap_min_area},
              {"gap_min_contacts", gap_min_contacts}};
}

ExplorationField::ExplorationField(const PotentialFieldOptions& field_options,
                                   const SourcePlacementOptions& placement,
                                   const TriangulationOptions& triangulation)
    : placement_(placement), triangulation_(triangulation), field_(field_options),
      estimate_reach_(placement.reach_radius) {
  placement_.check();
  triangulation_.check();
}

void ExplorationField::seed_estimate(const ObjectEstimate& estimate) {
  TG_DEMAND(estimate.center_W.allFinite() && estimate.size > 0.0);
  field_.remove_all_attractive();
  const int n = placement_.estimate_grid;
  const double span = estimate.size * placement_.estimate_grid_scale;
  const Eigen::Vector3d low = estimate.center_W - Eigen::Vector3d::Constant(0.5 * span);
  const double spacing = span / (n - 1);
  estimate_reach_ = std::max(placement_.reach_radius, placement_.estimate_reach_fraction * spacing);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        field_.add(SourceOrigin::estimate, low + spacing * Eigen::Vector3d(i, j, k));
      }
    }
  }
}

void ExplorationField::on_contact(const Eigen::Vector3d& p_W, std::size_t others_nearby) {
  field_.add(SourceOrigin::contact, p_W);
  if (placement_.delete_on_contact) remove_reached(p_W);
  if (placement_.isolated_charges && others_nearby == 0) {
    const double a = placement_.isolated_charge_offset;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset((corner & 1) ? a : -a, (corner & 2) ? a : -a, (corner & 4) ? a : -a);
      field_.add(SourceOrigin::isolated, p_W + offset);
    }
  }
}

std::size_t ExplorationField::on_rcp(const Eigen::Vector3d& p_W, bool in_contact) {
  if (in_contact) return 0;
  return remove_reached(p_W);
}

std::size_t ExplorationField::remove_reached(const Eigen::Vector3d& p_W) {
  std::size_t removed = 0;
  for (const int id : field_.attractive_within(p_W, std::max(placement_.reach_radius, estimate_reach_))) {
    const PotentialSource& source = field_.source(id);
    const double reach = source.origin == SourceOrigin::estimate ? estimate_reach_ : placement_.reach_radius;
    if ((source.p_W - p_W).norm() <= reach) removed += field_.remove(id) ? 1 : 0;
  }
  return removed;
}

GapUpdate ExplorationField::update_gaps(const OrientedCloud& cloud, std::uint32_t step) {
  GapUpdate update;
  update.step = step;
  update.contacts = cloud.size();
  update.method = "none";
  if (!placement_.gap_sources || cloud.size() < static_cast<std::size_t>(placement_.gap_min_contacts)) {
    return update;
  }
  TriangulationInfo info;
  const TriangleMesh mesh = triangulate_cloud(cloud, triangulation_, &info);
  update.method = info.method;
  update.triangles = mesh.triangle_count();
  const std::vector<TriangleCentre> largest =
      largest_triangles(mesh, static_cast<std::size_t>(placement_.gap_count));
  if (!largest.empty()) update.largest_area = largest.front().area;
  for (const TriangleCentre& t : largest) {
    if (t.area < placement_.gap_min_area) break;
    field_.add(SourceOrigin::gap, t.centre);
    ++update.sources_added;
  }
  return update;
}

}  // namespace tg
