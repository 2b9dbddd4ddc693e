#include "explore/contact_recorder.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace tg {

void ContactRecorderOptions::check() const {
  if (!(min_spacing >= 0.0) || !std::isfinite(min_spacing)) {
    throw InputError("contact option min-spacing: must be a finite number >= 0, got " + std::to_string(min_spacing));
  }
  if (!(normal_radius > 0.0) || !std::isfinite(normal_radius)) {
    throw InputError("contact option normal-radius: must be a finite number > 0, got " +
                     std::to_string(normal_radius));
  }
}

namespace {
// The indices' cells: the query radius, but not so small that a cell holds
// a single point.
double cell_size_for(double radius) { return std::max(radius, 1e-3); }
}  // namespace

ContactRecorder::ContactRecorder(const ContactRecorderOptions& options)
    : options_(options),
      point_index_(cell_size_for(options.min_spacing)),
      observation_index_(cell_size_for(options.normal_radius)) {
  options_.check();
}

int ContactRecorder::record(const SensedContact& contact, std::uint32_t step) {
  TG_DEMAND(contact.p_W.allFinite() && contact.orientation_W.allFinite());
  observation_index_.insert(static_cast<int>(observations_.size()), contact.p_W);
  observations_.push_back(contact);
  if (options_.min_spacing > 0.0) {
    // Strictly closer than min_spacing is a duplicate.
    bool duplicate = false;
    point_index_.for_each_within(contact.p_W, options_.min_spacing, [&](int, const Eigen::Vector3d& q) {
      if ((q - contact.p_W).norm() < options_.min_spacing) duplicate = true;
    });
    if (duplicate) return -1;
  }
  const int index = static_cast<int>(positions_.size());
  point_index_.insert(index, contact.p_W);
  positions_.push_back(contact.p_W);
  sensors_.push_back(static_cast<std::uint8_t>(contact.sensor));
  steps_.push_back(step);
  return index;
}

std::size_t ContactRecorder::points_within(const Eigen::Vector3d& p_W, double radius, int except) const {
  std::size_t count = 0;
  point_index_.for_each_within(p_W, radius, [&](int id, const Eigen::Vector3d&) {
    if (id != except) ++count;
  });
  return count;
}

Eigen::Vector3d ContactRecorder::normal_at(const Eigen::Vector3d& p_W) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int nearest = -1;
  double nearest_squared = std::numeric_limits<double>::infinity();
  observation_index_.for_each_within(p_W, options_.normal_radius, [&](int id, const Eigen::Vector3d& q) {
    const SensedContact& o = observations_[static_cast<std::size_t>(id)];
    sum += o.orientation_W.normalized();
    const double d = (q - p_W).squaredNorm();
    if (d < nearest_squared) {
      nearest_squared = d;
      nearest = id;
    }
  });
  // The pad faces the object: the outward surface normal is its opposite.
  const double length = sum.norm();
  if (length > 1e-6) return -sum / length;
  // Pads of opposite orientations cancel (a thin part touched from both
  // sides): the nearest contact's own pad decides.
  if (nearest >= 0) return -observations_[static_cast<std::size_t>(nearest)].orientation_W.normalized();
  return Eigen::Vector3d::UnitZ();
}

OrientedCloud ContactRecorder::cloud() const {
  OrientedCloud cloud;
  cloud.positions = positions_;
  cloud.sensors = sensors_;
  cloud.steps = steps_;
  cloud.normals.reserve(positions_.size());
  for (const Eigen::Vector3d& p : positions_) cloud.normals.push_back(normal_at(p));
  return cloud;
}

}  // namespace tg
