// Faces of clouds sampled from the bundled objects (data/objects), clean and
// with the noise of a real tactile sensor (1 mm along the normal, 5 degrees
// normal tilt), checked against the objects' true geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "faces/faces.h"
#include "support/sampled_object.h"

namespace tg {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::sample_object;

double degrees_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / kPi;
}

// box.off: 5 x 7 x 15 cm along x, y, z.
void expect_box_faces(const FaceSet& set) {
  const struct {
    Eigen::Vector3d normal;
    double area;
  } truth[] = {{Eigen::Vector3d::UnitX(), 0.07 * 0.15},  {-Eigen::Vector3d::UnitX(), 0.07 * 0.15},
               {Eigen::Vector3d::UnitY(), 0.05 * 0.15},  {-Eigen::Vector3d::UnitY(), 0.05 * 0.15},
               {Eigen::Vector3d::UnitZ(), 0.05 * 0.07},  {-Eigen::Vector3d::UnitZ(), 0.05 * 0.07}};
  ASSERT_EQ(set.faces.size(), 6u);
  for (const auto& t : truth) {
    int matches = 0;
    for (const Face& face : set.faces) {
      const double error_deg = degrees_between(face.normal, t.normal);
      if (error_deg > 2.0) continue;
      ++matches;
      EXPECT_NEAR(face.area, t.area, 0.10 * t.area) << "normal " << t.normal.transpose();
    }
    EXPECT_EQ(matches, 1) << "normal " << t.normal.transpose();
  }
}

TEST(ObjectFaces, BoxGivesExactlyItsSixFaces) {
  expect_box_faces(extract_faces(sample_object("box.off", 4000, 1, 0.0, 0.0), FaceExtractionOptions{}));
}

TEST(ObjectFaces, NoisyBoxStillGivesItsSixFaces) {
  for (std::uint64_t seed : {2, 3, 4}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_box_faces(extract_faces(sample_object("box.off", 4000, seed, 0.001, 5.0), FaceExtractionOptions{}));
  }
}

void expect_cylinder(const OrientedCloud& cloud, const FaceExtractionOptions& options) {
  const FaceSet set = extract_faces(cloud, options);
  ASSERT_GE(set.faces.size(), 2u);
  // cylinder.off: r 3 cm, h 12 cm along z; the caps are the two largest faces.
  const double cap = kPi * 0.03 * 0.03;
  EXPECT_LT(std::min(degrees_between(set.faces[0].normal, Eigen::Vector3d::UnitZ()),
                     degrees_between(set.faces[0].normal, -Eigen::Vector3d::UnitZ())), 2.0);
  EXPECT_LT(degrees_between(set.faces[0].normal, -set.faces[1].normal), 4.0);
  EXPECT_NEAR(set.faces[0].area, cap, 0.10 * cap);
  EXPECT_NEAR(set.faces[1].area, cap, 0.10 * cap);
  for (std::size_t f = 2; f < set.faces.size(); ++f) {
    const Face& face = set.faces[f];
    double widest = 0.0;
    for (int m : face.members) {
      widest = std::max(widest, std::acos(std::clamp(cloud.normals[static_cast<std::size_t>(m)].dot(face.normal), -1.0, 1.0)));
    }
    EXPECT_LE(widest, options.angle_threshold + 1e-9) << "face " << face.id;
    EXPECT_LT(std::abs(face.normal.z()), 0.2) << "side face " << face.id << " is not on the side";
    // A region wrapping the side would hold most of its points; a planar
    // face covers at most 2 thresholds (30 degrees) of the 360.
    EXPECT_LT(face.members.size(), cloud.size() / 8) << "face " << face.id;
  }
}

TEST(ObjectFaces, CylinderCapsFirstAndPlanarSideFaces) {
  expect_cylinder(sample_object("cylinder.off", 5000, 3, 0.0, 0.0), FaceExtractionOptions{});
}

TEST(ObjectFaces, NoisyCylinderCapsFirstAndPlanarSideFaces) {
  expect_cylinder(sample_object("cylinder.off", 5000, 4, 0.001, 5.0), FaceExtractionOptions{});
}

TEST(ObjectFaces, EveryMemberWithinTheThresholdOnEveryObject) {
  const FaceExtractionOptions options;
  for (const char* name : {"sphere.off", "receiver.off", "bunny.ply"}) {
    SCOPED_TRACE(name);
    const OrientedCloud cloud = sample_object(name, 3000, 5, 0.001, 5.0);
    const FaceSet set = extract_faces(cloud, options);
    std::size_t members = 0;
    for (const Face& face : set.faces) {
      members += face.members.size();
      EXPECT_LE(face.max_normal_deviation, options.angle_threshold + 1e-9);
      EXPECT_GE(face.members.size(), static_cast<std::size_t>(options.min_points));
      EXPECT_NEAR(face.normal.norm(), 1.0, 1e-12);
    }
    EXPECT_EQ(members + set.unassigned_count, cloud.size());
  }
}

}  // namespace
}  // namespace tg
