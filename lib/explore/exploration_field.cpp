#include "explore/exploration_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

void SourcePlacementOptions::check() const { check_declared(*this, "source placement options"); }

Json SourcePlacementOptions::to_json() const { return declared_to_json(*this); }

ExplorationField::ExplorationField(const PotentialFieldOptions& field_options,
                                   const SourcePlacementOptions& placement,
                                   const TriangulationOptions& triangulation)
    : placement_(placement), triangulation_(triangulation), field_(field_options),
      estimate_reach_(placement.reach_radius), contacts_(field_options.attractive_cell_size),
      free_passed_(field_options.attractive_cell_size) {
  placement_.check();
  triangulation_.check();
}

ExplorationField::Grid ExplorationField::grid_over(const ObjectEstimate& estimate) const {
  TG_DEMAND(estimate.center_W.allFinite() && estimate.size > 0.0);
  const double span = estimate.size * placement_.estimate_grid_scale;
  const int n = placement_.estimate_grid;
  return {estimate.center_W - Eigen::Vector3d::Constant(0.5 * span), span / (n - 1), n};
}

std::vector<Eigen::Vector3d> ExplorationField::Grid::places(bool centres) const {
  const int n = centres ? nodes_per_axis - 1 : nodes_per_axis;
  const Eigen::Vector3d first = low + Eigen::Vector3d::Constant(centres ? 0.5 * spacing : 0.0);
  std::vector<Eigen::Vector3d> result;
  result.reserve(static_cast<std::size_t>(n * n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) result.push_back(first + spacing * Eigen::Vector3d(i, j, k));
    }
  }
  return result;
}

void ExplorationField::seed_estimate(const ObjectEstimate& estimate) {
  field_.remove_all_attractive();
  const Grid grid = grid_over(estimate);
  estimate_reach_ = std::max(placement_.reach_radius, placement_.estimate_reach_fraction * grid.spacing);
  for (const Eigen::Vector3d& p_W : grid.places(false)) field_.add(SourceOrigin::estimate, p_W);
}

RefillUpdate ExplorationField::refill(const ObjectEstimate& estimate, int round, std::uint32_t step) {
  TG_DEMAND(round >= 1);
  RefillUpdate update;
  update.step = step;
  update.round = round;
  const Grid grid = grid_over(estimate);
  // The cell centres lie half a spacing from every node, where no source has
  // been yet; the nodes again hold goals the robot has neither touched nor
  // passed near (trap deletions remove goals it could not reach from where
  // it stalled, not goals it explored). Odd rounds start with the centres,
  // even rounds with the nodes; a kind with no place left gives way to the
  // other.
  auto place = [&](bool centres) {
    for (const Eigen::Vector3d& p_W : grid.places(centres)) {
      if (contacts_.any_within(p_W, estimate_reach_) || free_passed_.any_within(p_W, estimate_reach_)) {
        ++update.places_left_out;
        continue;
      }
      field_.add(SourceOrigin::estimate, p_W);
      ++update.sources_added;
    }
    update.grid = centres ? "centres" : "nodes";
  };
  const bool centres_first = round % 2 == 1;
  place(centres_first);
  if (update.sources_added == 0) place(!centres_first);
  if (update.sources_added == 0) update.grid = "none";
  return update;
}

void ExplorationField::on_contact(const Eigen::Vector3d& p_W, std::size_t others_nearby) {
  field_.add(SourceOrigin::contact, p_W);
  if (placement_.refill_sources) contacts_.insert(static_cast<int>(contacts_.size()), p_W);
  if (placement_.delete_on_contact) remove_reached(p_W);
  if (placement_.isolated_charges_until_neighbour && others_nearby > 0) {
    const double r = placement_.isolation_radius;
    auto neighbour = [&](const ChargedContact& c) { return (c.p_W - p_W).norm() <= r; };
    for (const ChargedContact& c : charged_) {
      if (!neighbour(c)) continue;
      for (const int id : c.charge_ids) field_.remove(id);
    }
    charged_.erase(std::remove_if(charged_.begin(), charged_.end(), neighbour), charged_.end());
  }
  if (placement_.isolated_charges && others_nearby == 0) {
    const double a = placement_.isolated_charge_offset;
    ChargedContact charged{p_W, {}};
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset((corner & 1) ? a : -a, (corner & 2) ? a : -a, (corner & 4) ? a : -a);
      charged.charge_ids[static_cast<std::size_t>(corner)] = field_.add(SourceOrigin::isolated, p_W + offset);
    }
    if (placement_.isolated_charges_until_neighbour) charged_.push_back(charged);
  }
}

std::size_t ExplorationField::on_rcp(const Eigen::Vector3d& p_W, bool in_contact) {
  if (in_contact) return 0;
  if (placement_.refill_sources && !free_passed_.any_within(p_W, 0.5 * placement_.reach_radius)) {
    free_passed_.insert(static_cast<int>(free_passed_.size()), p_W);
  }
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

std::size_t ExplorationField::remove_nearest_attractive(const Eigen::Vector3d& p_W, int count) {
  if (count <= 0) return 0;
  std::vector<std::pair<double, int>> by_distance;
  for (const int id : field_.attractive_ids()) by_distance.emplace_back((field_.source(id).p_W - p_W).norm(), id);
  const std::size_t n = std::min(by_distance.size(), static_cast<std::size_t>(count));
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(n), by_distance.end());
  std::size_t removed = 0;
  for (std::size_t i = 0; i < n; ++i) removed += field_.remove(by_distance[i].second) ? 1 : 0;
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
  if (placement_.gap_replace) {
    for (const int id : gap_ids_) field_.remove(id);
    gap_ids_.clear();
  }
  TriangulationInfo info;
  const TriangleMesh mesh = triangulate_cloud(cloud, triangulation_, &info);
  update.method = info.method;
  update.triangles = mesh.triangle_count();
  // The mesh's vertices are the cloud's distinct points, first occurrences
  // in input order: their normals are the cloud's normals at those points.
  std::map<std::array<double, 3>, std::size_t> cloud_index;
  for (std::size_t i = cloud.size(); i-- > 0;) {
    const Eigen::Vector3d& p = cloud.positions[i];
    cloud_index[{p.x(), p.y(), p.z()}] = i;
  }
  const double min_cosine = std::cos(placement_.gap_max_normal_angle);
  auto normals_agree = [&](const std::array<int, 3>& corners, const Eigen::Vector3d& n_t) {
    if (!cloud.has_normals() || placement_.gap_max_normal_angle >= 3.141592653589793) return true;
    for (const int v : corners) {
      const Eigen::Vector3d& p = mesh.vertices[static_cast<std::size_t>(v)];
      const auto it = cloud_index.find({p.x(), p.y(), p.z()});
      if (it == cloud_index.end() || cloud.normals[it->second].dot(n_t) < min_cosine) return false;
    }
    return true;
  };
  const std::vector<TriangleCentre> largest = largest_triangles(mesh, mesh.triangle_count());
  if (!largest.empty()) update.largest_area = largest.front().area;
  for (const TriangleCentre& t : largest) {
    if (update.sources_added >= static_cast<std::size_t>(placement_.gap_count) || t.area < placement_.gap_min_area) {
      break;
    }
    // triangulate_cloud orients each triangle by its corners' normals.
    const auto& corners = mesh.triangles[t.triangle];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(corners[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(corners[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(corners[2])];
    const Eigen::Vector3d outward = (b - a).cross(c - a).normalized();
    if (!normals_agree(corners, outward)) continue;
    gap_ids_.push_back(field_.add(SourceOrigin::gap, t.centre + placement_.gap_offset * outward));
    ++update.sources_added;
  }
  return update;
}

}  // namespace tg
