#include "explore/contact_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

void ContactRecorderOptions::check() const { check_declared(*this, "contact options"); }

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
  struct Observed {
    Eigen::Vector3d orientation;
    double distance_squared;
  };
  std::vector<Observed> around;
  observation_index_.for_each_within(p_W, options_.normal_radius, [&](int id, const Eigen::Vector3d& q) {
    around.push_back({observations_[static_cast<std::size_t>(id)].orientation_W.normalized(), (q - p_W).squaredNorm()});
  });
  if (around.empty()) return Eigen::Vector3d::UnitZ();
  const double min_cosine = std::cos(options_.normal_outlier_angle);
  const auto sum_within = [&](const Eigen::Vector3d& direction, std::size_t* count) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    *count = 0;
    for (const Observed& o : around) {
      if (o.orientation.dot(direction) >= min_cosine) {
        sum += o.orientation;
        ++*count;
      }
    }
    return sum;
  };
  // Start from the direction that most orientations lie within the outlier
  // angle of: the plain mean, or one of the sensed orientations when more
  // agree with it (a resting sensor that reports a rim orientation every
  // control step can drag the plain mean away from all the others). Ties go
  // to the plain mean, then to the nearest contact; opposite pads (a thin
  // part touched from both sides) cancel in the mean and tie, and the
  // nearest contact's side decides. At most 32 sampled orientations keep
  // this linear in the neighbourhood's size.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  std::size_t best_count = 0;
  double best_distance_squared = std::numeric_limits<double>::infinity();
  Eigen::Vector3d plain_sum = Eigen::Vector3d::Zero();
  for (const Observed& o : around) plain_sum += o.orientation;
  if (plain_sum.norm() > 1e-6) {
    direction = plain_sum.normalized();
    sum_within(direction, &best_count);
    best_distance_squared = -1.0;  // the plain mean wins ties
  }
  const std::size_t stride = std::max<std::size_t>(1, around.size() / 32);
  for (std::size_t i = 0; i < around.size(); i += stride) {
    std::size_t count = 0;
    sum_within(around[i].orientation, &count);
    if (count > best_count || (count == best_count && around[i].distance_squared < best_distance_squared)) {
      direction = around[i].orientation;
      best_count = count;
      best_distance_squared = around[i].distance_squared;
    }
  }
  // Then the mean of the orientations within the outlier angle of the
  // direction, taken again until the set kept stops changing; the bound
  // only guards against cycling between two sets.
  std::size_t kept_before = 0;
  for (int pass = 0; pass < 10; ++pass) {
    std::size_t kept = 0;
    const Eigen::Vector3d sum = sum_within(direction, &kept);
    if (!(sum.norm() > 1e-6)) break;
    direction = sum.normalized();
    if (kept == kept_before) break;
    kept_before = kept;
  }
  // The pad faces the object: the outward surface normal is its opposite.
  return -direction;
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
