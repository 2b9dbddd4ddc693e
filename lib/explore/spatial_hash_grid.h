#pragma once
// A uniform hash grid over points in 3D with insertion and removal, for
// neighbourhood queries whose cost depends on the points near the query, not
// on how many points there are: the repulsive sources of the potential field
// (thousands after a long exploration), the attractive sources reached by an
// RCP, and the contacts of the recorder (minimum spacing, normal
// neighbourhood).
//
// Points live in cubical cells of edge `cell_size`; a cell is found through a
// hash map keyed by its integer coordinates. A radius query visits the
// ceil(radius / cell_size) rings of cells around the query point (or every
// occupied cell, when there are fewer). Results come in a fixed order (cells
// in x-y-z loop order, points of a cell in insertion order), so the same
// sequence of operations gives the same sums bit for bit.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace tg {

class SpatialHashGrid {
 public:
  // cell_size > 0 (metres); a good choice is the typical query radius.
  explicit SpatialHashGrid(double cell_size);

  double cell_size() const { return cell_size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  // Adds point `id` at p. An id is any non-negative integer the caller owns;
  // it must not be in the grid already.
  void insert(int id, const Eigen::Vector3d& p);
  // Removes point `id` that was inserted at p (the same p). Returns false
  // when it is not there.
  bool remove(int id, const Eigen::Vector3d& p);
  void clear();

  // Calls visit(id, position) for every point within `radius` of p
  // (distance <= radius).
  template <typename Visit>
  void for_each_within(const Eigen::Vector3d& p, double radius, Visit&& visit) const;

  // Ids within radius of p, in the grid's fixed order.
  std::vector<int> within(const Eigen::Vector3d& p, double radius) const;
  // True when some point lies within radius of p.
  bool any_within(const Eigen::Vector3d& p, double radius) const;
  // The id of the point nearest to p among those within radius, or -1.
  int nearest_within(const Eigen::Vector3d& p, double radius) const;

 private:
  struct Entry {
    int id;
    Eigen::Vector3d position;
  };
  using CellKey = std::uint64_t;

  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;
  static CellKey key_of(const Eigen::Vector3i& cell);

  double cell_size_;
  double inverse_cell_size_;
  std::size_t size_ = 0;
  std::unordered_map<CellKey, std::vector<Entry>> cells_;
};

template <typename Visit>
void SpatialHashGrid::for_each_within(const Eigen::Vector3d& p, double radius, Visit&& visit) const {
  if (size_ == 0 || !(radius >= 0.0)) return;
  const Eigen::Vector3i low = cell_of(p - Eigen::Vector3d::Constant(radius));
  const Eigen::Vector3i high = cell_of(p + Eigen::Vector3d::Constant(radius));
  const double radius_squared = radius * radius;
  const Eigen::Vector3d span = (high - low).cast<double>() + Eigen::Vector3d::Ones();
  if (span.prod() > static_cast<double>(cells_.size())) {
    // A query larger than the occupied grid: visiting every occupied cell is cheaper.
    for (const auto& [key, entries] : cells_) {
      for (const Entry& entry : entries) {
        if ((entry.position - p).squaredNorm() <= radius_squared) visit(entry.id, entry.position);
      }
    }
    return;
  }
  for (int x = low.x(); x <= high.x(); ++x) {
    for (int y = low.y(); y <= high.y(); ++y) {
      for (int z = low.z(); z <= high.z(); ++z) {
        const auto found = cells_.find(key_of(Eigen::Vector3i(x, y, z)));
        if (found == cells_.end()) continue;
        for (const Entry& entry : found->second) {
          if ((entry.position - p).squaredNorm() <= radius_squared) visit(entry.id, entry.position);
        }
      }
    }
  }
}

}  // namespace tg
