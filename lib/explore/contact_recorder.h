#pragma once
// Contact recording (paper Sec. III and IV-A): the sensors report only where
// they touch; the recorder turns that into the oriented point set.
//
// - The caller hands in at most one sensed contact per sensor per control
//   step (a pad resting on the surface is sensed every physics step; the
//   explorer keeps the last one of the control step).
// - A sensed contact closer than min_spacing to a contact already in the
//   cloud is not added as a point (the cloud would otherwise fill with
//   duplicates of a resting pad), but its pad orientation still counts for
//   the normals around it.
// - The normal of a cloud point is the average of the sensor orientations
//   of every sensed contact within normal_radius of it (a spherical
//   neighbourhood), turned to point out of the object: the sensor's outward
//   normal faces the object, so the surface normal is its opposite. The
//   orientation of a sensed contact is the pad normal or the normal of the
//   touched part of the sensor (explore/sensor_normal.h), as the explorer
//   is told.
// - The average is robust: it starts from the sensed orientation most
//   others in the neighbourhood lie within normal_outlier_angle of, and
//   averages only those within that angle of the mean, until the set kept no
//   longer changes. A sensor
//   that touches with an edge of its shape (the palm box's rim, a capsule
//   end) reports an orientation tens of degrees off the surface, and a
//   resting sensor reports it every control step: on the sphere such
//   outliers, averaged into every point within normal_radius, doubled the
//   mean normal error (5.5 to 9.8 degrees, seed 1).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/cloud.h"
#include "explore/spatial_hash_grid.h"

namespace tg {

struct ContactRecorderOptions {
  // A sensed contact nearer than this to a point of the cloud adds no point (m).
  double min_spacing = 0.002;
  // Radius of the spherical neighbourhood whose pad orientations are
  // averaged into a point's normal (m).
  double normal_radius = 0.01;
  // Sensed orientations farther than this from the neighbourhood's mean
  // direction do not count for the normal (rad; pi: the plain mean).
  double normal_outlier_angle = 0.5;

  // Throws InputError naming the bad field.
  void check() const;
};

class OptionList;
// The one declaration of the options above (explorer_options.cpp).
void declare_options(OptionList& list, ContactRecorderOptions& options);

struct SensedContact {
  Sensor sensor = Sensor::thumb;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();           // contact location, world (m)
  // Outward normal of the sensor where it touched (or its pad normal), world, unit.
  Eigen::Vector3d orientation_W = Eigen::Vector3d::UnitZ();
};

class ContactRecorder {
 public:
  explicit ContactRecorder(const ContactRecorderOptions& options);

  const ContactRecorderOptions& options() const { return options_; }

  // Takes one sensed contact of control step `step`. Returns the index of the
  // new cloud point, or -1 when it lay within min_spacing of the cloud.
  int record(const SensedContact& contact, std::uint32_t step);

  // Points of the cloud so far.
  std::size_t size() const { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
  // Sensed contacts handed in (points plus those skipped for spacing).
  std::size_t sensed_count() const { return observations_.size(); }
  // Cloud points within radius of p_W other than `except` (an index or -1).
  std::size_t points_within(const Eigen::Vector3d& p_W, double radius, int except = -1) const;

  // The oriented cloud: positions, normals (see above), sensors, steps.
  OrientedCloud cloud() const;
  // The normal of a point at p_W from the pad orientations around it.
  Eigen::Vector3d normal_at(const Eigen::Vector3d& p_W) const;

 private:
  ContactRecorderOptions options_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<std::uint8_t> sensors_;
  std::vector<std::uint32_t> steps_;
  SpatialHashGrid point_index_;
  std::vector<SensedContact> observations_;
  SpatialHashGrid observation_index_;
};

}  // namespace tg
