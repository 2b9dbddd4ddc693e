// Grasp affordances of clouds sampled from the bundled objects.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "faces/faces.h"
#include "grasp/grasp.h"
#include "hand/hand_profile.h"
#include "support/sampled_object.h"

namespace tg {
namespace {

GraspSet grasps_of(const std::string& name, std::size_t count, std::uint64_t seed, double position_noise,
                   double normal_noise_deg) {
  const OrientedCloud cloud = testing::sample_object(name, count, seed, position_noise, normal_noise_deg);
  const HandProfile hand = read_hand_profile(testing::data_path("hands/frh4.json"));
  return plan_grasps(extract_faces(cloud, FaceExtractionOptions{}), hand.filters, hand.geometry);
}

// Of the box's three opposing pairs (5, 7 and 15 cm apart) the FRH-4's
// 10 cm span admits the first two.
void expect_box_pairs(const GraspSet& grasps) {
  ASSERT_EQ(grasps.face_count, 6u);
  ASSERT_EQ(grasps.affordances.size(), 15u);
  int opposing = 0;
  for (const Affordance& a : grasps.affordances) {
    if (a.filters.parallelism == 0.0) continue;  // adjacent faces are perpendicular
    ++opposing;
    EXPECT_GT(a.filters.face_size, 0.0);
    EXPECT_GT(a.filters.mutual_visibility, 0.0);
    const double d = a.filters.distance;
    if (d < 0.10) {
      EXPECT_TRUE(a.filters.valid) << "pair at " << d;
      EXPECT_TRUE(a.grasp.has_value());
      EXPECT_TRUE(std::abs(d - 0.05) < 0.002 || std::abs(d - 0.07) < 0.002) << d;
    } else {
      EXPECT_NEAR(d, 0.15, 0.002);
      EXPECT_EQ(a.filters.face_distance, 0.0);
      EXPECT_FALSE(a.filters.valid);
    }
  }
  EXPECT_EQ(opposing, 3);
  EXPECT_EQ(grasps.valid_count(), 2u);
  EXPECT_TRUE(grasps.affordances[0].filters.valid);
  EXPECT_TRUE(grasps.affordances[1].filters.valid);
}

TEST(ObjectGrasps, BoxPairsAsTheHandSpanDecides) { expect_box_pairs(grasps_of("box.off", 4000, 1, 0.0, 0.0)); }

TEST(ObjectGrasps, NoisyBoxPairsAsTheHandSpanDecides) {
  expect_box_pairs(grasps_of("box.off", 4000, 2, 0.001, 5.0));
}

TEST(ObjectGrasps, ReceiverHasSeveralValidAffordances) {
  EXPECT_GE(grasps_of("receiver.off", 5000, 4, 0.0, 0.0).valid_count(), 3u);
  EXPECT_GE(grasps_of("receiver.off", 5000, 6, 0.001, 5.0).valid_count(), 3u);
}

// A sphere has no planar faces, only caps within the face angle bound; the
// pairs that pass all four filters must be pinches across a diameter: face
// centres nearly antipodal (the pair's distance close to the 8 cm diameter,
// the grasp centre near the sphere's centre: normals phi apart from
// antipodal put the midpoint of their cap centres R sin(phi / 2) off it, plus
// 2 mm for sampling and noise). The 1 cm^2 a_min of the FRH-4
// profile admits such caps (a cap within 15 degrees of a 4 cm sphere has at
// most 3.4 cm^2), so some exist.
void expect_diametral_pinches(const GraspSet& grasps) {
  constexpr double kRadius = 0.04;
  EXPECT_GE(grasps.valid_count(), 1u);
  for (const Affordance& a : grasps.affordances) {
    if (!a.filters.valid) continue;
    EXPECT_GT(a.filters.distance, 2.0 * kRadius * 0.9);
    EXPECT_LE(a.filters.distance, 2.0 * kRadius + 0.002);
    ASSERT_TRUE(a.grasp.has_value());
    EXPECT_LT(a.grasp->centre.norm(), kRadius * std::sin(grasps.filters.phi_max / 2.0) + 0.002)
        << "grasp centre off the sphere's centre";
  }
}

TEST(ObjectGrasps, SphereAffordancesArePinchesAcrossADiameter) {
  expect_diametral_pinches(grasps_of("sphere.off", 3000, 5, 0.0, 0.0));
  expect_diametral_pinches(grasps_of("sphere.off", 3000, 7, 0.001, 5.0));
}

TEST(ObjectGrasps, GraspsLieBetweenTheirFacesAndApproachFromAboveOrLevel) {
  const GraspSet grasps = grasps_of("receiver.off", 5000, 4, 0.0, 0.0);
  for (const Affordance& a : grasps.affordances) {
    if (!a.grasp) continue;
    const Grasp& g = *a.grasp;
    EXPECT_GE(g.tcp_target.z(), g.centre.z());
    EXPECT_NEAR(g.approach.norm(), 1.0, 1e-12);
    EXPECT_NEAR(g.approach.dot(g.plane_normal), 0.0, 1e-9);
    EXPECT_NEAR((g.tcp_target - g.centre).norm(), 0.09, 1e-12);
  }
}

}  // namespace
}  // namespace tg
