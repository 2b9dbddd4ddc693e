// Antipodal patch pairs (grasp/antipodal.h) and the planning beyond the
// paper (grasp/planner.h) on sampled clouds, exact and noisy.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "faces/faces.h"
#include "grasp/antipodal.h"
#include "grasp/planner.h"

namespace tg {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kCentre(0.4, 0.0, 0.2);

// Turns v by a normally distributed angle of sd `degrees` about a random
// axis perpendicular to it (the sensor's orientation noise).
Eigen::Vector3d tilted(const Eigen::Vector3d& v, double degrees, Random& random) {
  Eigen::Vector3d axis = v.cross(Eigen::Vector3d(random.normal(), random.normal(), random.normal()));
  if (axis.norm() < 1e-9) return v;
  return Eigen::AngleAxisd(random.normal() * degrees * kPi / 180.0, axis.normalized()) * v;
}

// n points of a sphere of radius R about kCentre (Fibonacci spiral), with
// position noise (sd, m) and normal noise (sd, degrees).
OrientedCloud sphere_cloud(double radius, int n, double position_noise, double normal_noise, std::uint64_t seed) {
  Random random(seed);
  OrientedCloud cloud;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d normal(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const Eigen::Vector3d noise(random.normal(), random.normal(), random.normal());
    cloud.positions.push_back(kCentre + radius * normal + position_noise * noise);
    cloud.normals.push_back(tilted(normal, normal_noise, random));
  }
  return cloud;
}

// A closed box of half extents h about kCentre, a grid of `step` on each face.
OrientedCloud box_cloud(const Eigen::Vector3d& h, double step) {
  OrientedCloud cloud;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (double sign : {-1.0, 1.0}) {
      for (double a = -h(u) + step / 2; a < h(u); a += step) {
        for (double b = -h(v) + step / 2; b < h(v); b += step) {
          Eigen::Vector3d p = Eigen::Vector3d::Zero();
          p(axis) = sign * h(axis);
          p(u) = a;
          p(v) = b;
          cloud.positions.push_back(kCentre + p);
          cloud.normals.push_back(sign * Eigen::Vector3d::Unit(axis));
        }
      }
    }
  }
  return cloud;
}

void expect_antipodal_on_sphere(const OrientedCloud& cloud, double radius, double centre_tolerance) {
  const std::vector<Affordance> affordances = antipodal_affordances(
      cloud, Eigen::Vector3d::UnitZ(), GraspFilterParameters{}, GraspGeometryParameters{}, 0.5, AntipodalOptions{});
  ASSERT_GE(affordances.size(), 5u);
  for (const Affordance& a : affordances) {
    EXPECT_EQ(a.source, AffordanceSource::antipodal);
    EXPECT_EQ(a.face_1, -1);
    EXPECT_TRUE(a.filters.valid);
    ASSERT_TRUE(a.grasp.has_value());
    // Antipodal points of a sphere are diametrically opposite: the grasp
    // centre is the sphere's centre, the contacts about 2R apart (patch
    // centroids lie a little inside the surface: rho^2 / 4R = 0.8 mm).
    EXPECT_LT((a.grasp->centre - kCentre).norm(), centre_tolerance);
    EXPECT_NEAR(a.filters.distance, 2.0 * radius, 0.004);
    EXPECT_LE(a.filters.phi, GraspFilterParameters{}.phi_max);
    // The thumb target lies on the sphere (within the patch's sag).
    EXPECT_NEAR((a.grasp->thumb - kCentre).norm(), radius, 0.003);
  }
}

TEST(Antipodal, PairsOnASphereAreDiametricallyOpposite) {
  expect_antipodal_on_sphere(sphere_cloud(0.04, 3000, 0.0, 0.0, 1), 0.04, 0.004);
}

TEST(Antipodal, PairsOnANoisySphereAreDiametricallyOpposite) {
  // The tactile sensor's noise: 1 mm position, 5 degrees orientation.
  expect_antipodal_on_sphere(sphere_cloud(0.04, 3000, 0.001, 5.0, 2), 0.04, 0.006);
}

TEST(Antipodal, PatchNormalsOnANoisySphereAreRadial) {
  const OrientedCloud cloud = sphere_cloud(0.04, 3000, 0.001, 5.0, 3);
  const std::vector<Face> patches = antipodal_patches(cloud, AntipodalOptions{});
  ASSERT_GT(patches.size(), 100u);
  for (const Face& patch : patches) {
    const Eigen::Vector3d radial = (patch.centroid - kCentre).normalized();
    // Means of ~60 normals of 5 degrees noise: well within 3 degrees.
    EXPECT_LT(std::acos(std::clamp(patch.normal.dot(radial), -1.0, 1.0)), 3.0 * kPi / 180.0);
    EXPECT_GE(static_cast<int>(patch.members.size()), AntipodalOptions{}.min_points);
    EXPECT_GT(patch.area, 0.0);
  }
}

TEST(Antipodal, PatchesOnASphereRecoverItsCurvature) {
  // kappa = 1 / R: 25 / m for R = 4 cm, exact and with 1 mm / 5 degrees noise.
  for (const double noise : {0.0, 1.0}) {
    const OrientedCloud cloud = sphere_cloud(0.04, 3000, 0.001 * noise, 5.0 * noise, 6);
    const std::vector<Face> patches = antipodal_patches(cloud, AntipodalOptions{});
    ASSERT_GT(patches.size(), 100u);
    double sum = 0.0;
    for (const Face& patch : patches) {
      const double kappa = patch_curvature(cloud, patch);
      EXPECT_NEAR(kappa, 25.0, noise > 0.0 ? 6.0 : 0.5);
      sum += kappa;
    }
    EXPECT_NEAR(sum / static_cast<double>(patches.size()), 25.0, noise > 0.0 ? 1.5 : 0.3);
  }
  // A plane: no curvature.
  const OrientedCloud box = box_cloud(Eigen::Vector3d(0.03, 0.03, 0.03), 0.003);
  int flat = 0;
  for (const Face& patch : antipodal_patches(box, AntipodalOptions{})) {
    if (patch.max_normal_deviation > 1e-9) continue;  // none: box edges are 90 degrees, beyond the patch angle
    EXPECT_NEAR(patch_curvature(box, patch), 0.0, 1e-9);
    ++flat;
  }
  EXPECT_GT(flat, 50);
}

TEST(Antipodal, NoPairsBeyondTheHandsSpan) {
  // A sphere of 8 cm radius: opposite patches are 16 cm apart, d_max 10 cm.
  const std::vector<Affordance> affordances =
      antipodal_affordances(sphere_cloud(0.08, 3000, 0.0, 0.0, 4), Eigen::Vector3d::UnitZ(), GraspFilterParameters{},
                            GraspGeometryParameters{}, 0.5, AntipodalOptions{});
  EXPECT_TRUE(affordances.empty());
}

TEST(Antipodal, NoPairsWithoutOpposedNormals) {
  // One face of a box only: no normals oppose.
  OrientedCloud cloud = box_cloud(Eigen::Vector3d(0.03, 0.03, 0.03), 0.003);
  OrientedCloud top;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.normals[i].z() > 0.5) {
      top.positions.push_back(cloud.positions[i]);
      top.normals.push_back(cloud.normals[i]);
    }
  }
  EXPECT_TRUE(antipodal_affordances(top, Eigen::Vector3d::UnitX(), GraspFilterParameters{}, GraspGeometryParameters{},
                                    0.5, AntipodalOptions{})
                  .empty());
}

TEST(Antipodal, OptionsAreChecked) {
  AntipodalOptions options;
  EXPECT_NO_THROW(options.check("test"));
  options.patch_radius = 0.0;
  EXPECT_THROW(options.check("test"), InputError);
  options = AntipodalOptions{};
  options.normal_angle = 2.0;
  EXPECT_THROW(options.check("test"), InputError);
  options = AntipodalOptions{};
  options.min_points = 2;
  EXPECT_THROW(options.check("test"), InputError);
}

FaceSet box_faces(const OrientedCloud& cloud) { return extract_faces(cloud, FaceExtractionOptions{}); }

TEST(Planner, PaperOptionsGiveThePapersAffordances) {
  const OrientedCloud cloud = box_cloud(Eigen::Vector3d(0.03, 0.04, 0.05), 0.004);
  const FaceSet faces = box_faces(cloud);
  const GraspSet paper = plan_grasps(faces, GraspFilterParameters{}, GraspGeometryParameters{});
  const GraspSet planned = plan_grasps_on_cloud(faces, cloud, GraspFilterParameters{}, GraspGeometryParameters{},
                                                GraspPlanningOptions::paper());
  EXPECT_TRUE(planned.planning.is_null());
  EXPECT_EQ(grasps_to_json(planned), grasps_to_json(paper));
}

TEST(Planner, QualityIsTheFifthFilterOnABox) {
  const OrientedCloud cloud = box_cloud(Eigen::Vector3d(0.03, 0.04, 0.05), 0.004);
  const FaceSet faces = box_faces(cloud);
  GraspPlanningOptions options;
  options.antipodal = false;
  options.quality = true;
  const GraspSet set = plan_grasps_on_cloud(faces, cloud, GraspFilterParameters{}, GraspGeometryParameters{}, options);
  ASSERT_GT(set.valid_count(), 0u);
  EXPECT_FALSE(set.planning.is_null());
  for (const Affordance& a : set.affordances) {
    if (!a.filters.valid) continue;
    ASSERT_TRUE(a.quality.has_value());
    // Opposite box faces, thumb against index and middle: force closure.
    EXPECT_TRUE(a.quality->force_closure);
    EXPECT_GE(a.quality->contact_count, 3);
    EXPECT_GE(a.filters.score, 5.0);
    EXPECT_DOUBLE_EQ(a.quality_filter, 1.0 + std::min(a.quality->epsilon, 0.1));
  }
}

TEST(Planner, RankByQualityOrdersTheValidByEpsilon) {
  const OrientedCloud cloud = sphere_cloud(0.035, 2000, 0.001, 5.0, 5);
  const FaceSet faces = box_faces(cloud);
  GraspPlanningOptions options;
  options.quality = true;
  options.rank_by = "quality";
  const GraspSet set = plan_grasps_on_cloud(faces, cloud, GraspFilterParameters{}, GraspGeometryParameters{}, options);
  ASSERT_GE(set.valid_count(), 2u);
  bool seen_invalid = false;
  double previous = 1e9;
  for (const Affordance& a : set.affordances) {
    if (!a.filters.valid) {
      seen_invalid = true;
      continue;
    }
    EXPECT_FALSE(seen_invalid) << "valid affordances come first";
    EXPECT_LE(a.quality->epsilon, previous);
    previous = a.quality->epsilon;
  }
}

TEST(Planner, ContactsAtTargetsAverageTheCloudNearEachFinger) {
  const OrientedCloud cloud = box_cloud(Eigen::Vector3d(0.03, 0.04, 0.05), 0.004);
  Grasp grasp;
  grasp.thumb = kCentre + Eigen::Vector3d(0.03, 0.0, 0.0);
  grasp.index = kCentre + Eigen::Vector3d(-0.03, 0.011, 0.0);
  grasp.middle = kCentre + Eigen::Vector3d(-0.03, -0.011, 0.0);
  grasp.ring = kCentre + Eigen::Vector3d(-0.5, 0.0, 0.0);  // far from the cloud: no contact
  const std::vector<GraspContact> contacts = contacts_at_targets(cloud, grasp, 0.006);
  ASSERT_EQ(contacts.size(), 3u);
  EXPECT_TRUE(contacts[0].normal.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(contacts[0].position.x(), kCentre.x() + 0.03, 1e-12);
  EXPECT_TRUE(contacts[1].normal.isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_NEAR((contacts[1].position - grasp.index).norm(), 0.0, 0.002);
}

TEST(Planner, OptionsAreChecked) {
  GraspPlanningOptions options;
  EXPECT_NO_THROW(options.check("test"));
  options.rank_by = "luck";
  EXPECT_THROW(options.check("test"), InputError);
  options.rank_by = "quality";
  options.quality = false;
  EXPECT_THROW(options.check("test"), InputError);
}

}  // namespace
}  // namespace tg
