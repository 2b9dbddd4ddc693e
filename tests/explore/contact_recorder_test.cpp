#include "explore/contact_recorder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/random.h"

namespace tg {
namespace {

SensedContact contact(Sensor sensor, const Eigen::Vector3d& p, const Eigen::Vector3d& pad_normal) {
  SensedContact c;
  c.sensor = sensor;
  c.p_W = p;
  c.orientation_W = pad_normal;
  return c;
}

// Recording contacts at least `min_spacing` apart, normals from the pads
// within `normal_radius` (m); the other options at their defaults.
ContactRecorderOptions recording(double min_spacing, double normal_radius = ContactRecorderOptions{}.normal_radius) {
  ContactRecorderOptions options;
  options.min_spacing = min_spacing;
  options.normal_radius = normal_radius;
  return options;
}

// A pad pressing down onto the plane z = 0, tilted by `degrees` about x.
Eigen::Vector3d pad_tilted_about_x(double degrees) {
  const double tilt = degrees * 3.14159265358979 / 180.0;
  return Eigen::Vector3d(0, std::sin(tilt), -std::cos(tilt));
}

TEST(ContactRecorder, SkipsContactsCloserThanTheMinimumSpacing) {
  ContactRecorder recorder(recording(0.002));
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  EXPECT_EQ(recorder.record(contact(Sensor::index, Eigen::Vector3d(0, 0, 0), down), 3), 0);
  // A resting pad: the same place again, and 1 mm away.
  EXPECT_EQ(recorder.record(contact(Sensor::index, Eigen::Vector3d(0, 0, 0), down), 4), -1);
  EXPECT_EQ(recorder.record(contact(Sensor::middle, Eigen::Vector3d(0.001, 0, 0), down), 4), -1);
  EXPECT_EQ(recorder.record(contact(Sensor::thumb, Eigen::Vector3d(0.0025, 0, 0), down), 5), 1);
  EXPECT_EQ(recorder.size(), 2u);
  EXPECT_EQ(recorder.sensed_count(), 4u);
  const OrientedCloud cloud = recorder.cloud();
  ASSERT_TRUE(cloud.consistent());
  EXPECT_EQ(cloud.sensors, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(cloud.steps, (std::vector<std::uint32_t>{3, 5}));
  EXPECT_EQ(recorder.points_within(Eigen::Vector3d::Zero(), 0.003, 0), 1u);
  EXPECT_EQ(recorder.points_within(Eigen::Vector3d::Zero(), 0.003), 2u);
}

TEST(ContactRecorder, NormalIsTheOppositeOfTheMeanPadOrientationInTheNeighbourhood) {
  ContactRecorder recorder(recording(0.0, 0.01));
  // Pads pressing down onto a plane z = 0, tilted by +-20 degrees about x.
  recorder.record(contact(Sensor::index, Eigen::Vector3d(0, 0, 0), pad_tilted_about_x(20.0)), 1);
  recorder.record(contact(Sensor::middle, Eigen::Vector3d(0.005, 0, 0), pad_tilted_about_x(-20.0)), 1);
  // Far away, facing +x: must not count for the first two.
  recorder.record(contact(Sensor::thumb, Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(1, 0, 0)), 2);
  const OrientedCloud cloud = recorder.cloud();
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_TRUE(cloud.normals[0].isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_TRUE(cloud.normals[1].isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_TRUE(cloud.normals[2].isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
}

TEST(ContactRecorder, SkippedContactsStillCountForNormals) {
  ContactRecorder recorder(recording(0.002, 0.01));
  // Pads tilted by +-15 degrees about x (within the outlier angle of each other).
  recorder.record(contact(Sensor::index, Eigen::Vector3d(0, 0, 0), pad_tilted_about_x(15.0)), 1);
  // Skipped for spacing, but its pad orientation averages in.
  EXPECT_EQ(recorder.record(contact(Sensor::index, Eigen::Vector3d(0.0005, 0, 0), pad_tilted_about_x(-15.0)), 2), -1);
  const OrientedCloud cloud = recorder.cloud();
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_TRUE(cloud.normals[0].isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
}

TEST(ContactRecorder, OppositePadsFallBackToTheNearestContact) {
  ContactRecorder recorder(recording(0.0));
  recorder.record(contact(Sensor::thumb, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -1)), 1);
  recorder.record(contact(Sensor::index, Eigen::Vector3d(0, 0, 0.004), Eigen::Vector3d(0, 0, 1)), 1);
  const OrientedCloud cloud = recorder.cloud();
  EXPECT_TRUE(cloud.normals[0].isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(cloud.normals[1].isApprox(Eigen::Vector3d(0, 0, -1)));
}

TEST(ContactRecorder, AnOrientationFarFromTheOthersDoesNotCountForTheNormal) {
  ContactRecorderOptions options = recording(0.0, 0.01);
  options.normal_outlier_angle = 0.5;
  ContactRecorder recorder(options);
  // Four pads press down onto the plane z = 0, a fifth touches with its
  // rim and reports an orientation 70 degrees off; resting, it is sensed
  // in three control steps.
  const double rim = 70.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d rim_orientation(std::sin(rim), 0, -std::cos(rim));
  for (int i = 0; i < 4; ++i) recorder.record(contact(Sensor::index, Eigen::Vector3d(0.002 * i, 0, 0), down), 1);
  for (int step = 2; step <= 4; ++step) recorder.record(contact(Sensor::palm, Eigen::Vector3d(0.003, 0.001, 0), rim_orientation), step);
  const OrientedCloud cloud = recorder.cloud();
  for (const Eigen::Vector3d& n : cloud.normals) EXPECT_TRUE(n.isApprox(Eigen::Vector3d(0, 0, 1), 1e-12)) << n.transpose();

  // With the plain mean (outlier angle pi), the rim pulls every normal over.
  options.normal_outlier_angle = 3.14159265358979324;
  ContactRecorder plain(options);
  for (int i = 0; i < 4; ++i) plain.record(contact(Sensor::index, Eigen::Vector3d(0.002 * i, 0, 0), down), 1);
  for (int step = 2; step <= 4; ++step) plain.record(contact(Sensor::palm, Eigen::Vector3d(0.003, 0.001, 0), rim_orientation), step);
  EXPECT_GT(std::acos(plain.cloud().normals[0].z()), 20.0 * 3.14159265358979 / 180.0);
}

TEST(ContactRecorder, OptionsAreChecked) {
  ContactRecorderOptions options;
  options.normal_radius = -1.0;
  EXPECT_THROW(options.check(), InputError);
  options.normal_radius = 0.01;
  options.min_spacing = std::nan("");
  EXPECT_THROW(options.check(), InputError);
  options.min_spacing = 0.002;
  options.normal_outlier_angle = 0.0;
  EXPECT_THROW(options.check(), InputError);
  options.normal_outlier_angle = 4.0;
  EXPECT_THROW(options.check(), InputError);
}

}  // namespace
}  // namespace tg
