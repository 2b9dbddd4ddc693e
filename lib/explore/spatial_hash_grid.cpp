#include "explore/spatial_hash_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace tg {

namespace {
// Cell coordinates are packed into 21 bits each; with the smallest sensible
// cells (a millimetre) that spans two kilometres, far beyond the workspace.
constexpr int kCellBits = 21;
constexpr int kCellOffset = 1 << (kCellBits - 1);
constexpr int kCellLimit = kCellOffset - 1;
}  // namespace

SpatialHashGrid::SpatialHashGrid(double cell_size) : cell_size_(cell_size), inverse_cell_size_(1.0 / cell_size) {
  TG_DEMAND(cell_size > 0.0 && std::isfinite(cell_size));
}

Eigen::Vector3i SpatialHashGrid::cell_of(const Eigen::Vector3d& p) const {
  Eigen::Vector3i cell;
  for (int axis = 0; axis < 3; ++axis) {
    const double c = std::floor(p[axis] * inverse_cell_size_);
    cell[axis] = static_cast<int>(std::clamp(c, -static_cast<double>(kCellLimit), static_cast<double>(kCellLimit)));
  }
  return cell;
}

SpatialHashGrid::CellKey SpatialHashGrid::key_of(const Eigen::Vector3i& cell) {
  const auto pack = [](int c) { return static_cast<CellKey>(c + kCellOffset) & ((CellKey(1) << kCellBits) - 1); };
  return pack(cell.x()) | (pack(cell.y()) << kCellBits) | (pack(cell.z()) << (2 * kCellBits));
}

void SpatialHashGrid::insert(int id, const Eigen::Vector3d& p) {
  TG_DEMAND(id >= 0 && p.allFinite());
  cells_[key_of(cell_of(p))].push_back(Entry{id, p});
  ++size_;
}

bool SpatialHashGrid::remove(int id, const Eigen::Vector3d& p) {
  const auto found = cells_.find(key_of(cell_of(p)));
  if (found == cells_.end()) return false;
  std::vector<Entry>& entries = found->second;
  const auto entry = std::find_if(entries.begin(), entries.end(), [id](const Entry& e) { return e.id == id; });
  if (entry == entries.end()) return false;
  // Keep insertion order of the others (not swap-and-pop) so a cell's order
  // does not depend on which of its points went first.
  entries.erase(entry);
  if (entries.empty()) cells_.erase(found);
  --size_;
  return true;
}

void SpatialHashGrid::clear() {
  cells_.clear();
  size_ = 0;
}

std::vector<int> SpatialHashGrid::within(const Eigen::Vector3d& p, double radius) const {
  std::vector<int> ids;
  for_each_within(p, radius, [&ids](int id, const Eigen::Vector3d&) { ids.push_back(id); });
  return ids;
}

bool SpatialHashGrid::any_within(const Eigen::Vector3d& p, double radius) const {
  bool found = false;
  for_each_within(p, radius, [&found](int, const Eigen::Vector3d&) { found = true; });
  return found;
}

int SpatialHashGrid::nearest_within(const Eigen::Vector3d& p, double radius) const {
  int best = -1;
  double best_squared = std::numeric_limits<double>::infinity();
  for_each_within(p, radius, [&](int id, const Eigen::Vector3d& q) {
    const double d = (q - p).squaredNorm();
    if (d < best_squared || (d == best_squared && id < best)) {
      best_squared = d;
      best = id;
    }
  });
  return best;
}

}  // namespace tg
