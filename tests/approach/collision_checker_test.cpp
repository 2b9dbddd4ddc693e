#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "core/random.h"
#include "approach/collision_checker.h"
#include "approach_fixtures.h"

namespace tg {
namespace {

TEST(CollisionShape, SignedDistances) {
  const CollisionShape sphere = make_sphere(Eigen::Vector3d::Zero(), 0.02);
  EXPECT_NEAR(sphere.signed_distance({0.05, 0, 0}), 0.03, 1e-12);
  EXPECT_NEAR(sphere.signed_distance({0.0, 0, 0}), -0.02, 1e-12);

  const CollisionShape capsule = make_capsule({0, 0, -0.03}, {0, 0, 0.03}, 0.01);
  EXPECT_NEAR(capsule.half_length, 0.03, 1e-12);
  EXPECT_NEAR(capsule.signed_distance({0.05, 0, 0.02}), 0.04, 1e-12);  // beside the segment
  EXPECT_NEAR(capsule.signed_distance({0, 0, 0.06}), 0.02, 1e-12);     // beyond an end
  EXPECT_NEAR(capsule.bounding_radius(), 0.04, 1e-12);

  const CollisionShape box = make_box(Eigen::Isometry3d::Identity(), {0.01, 0.02, 0.03});
  EXPECT_NEAR(box.signed_distance({0.04, 0, 0}), 0.03, 1e-12);
  EXPECT_NEAR(box.signed_distance({0.04, 0.06, 0}), 0.05, 1e-12);  // off a corner edge: sqrt(0.03^2 + 0.04^2)
  EXPECT_NEAR(box.signed_distance({0.0, 0.0, 0.0}), -0.01, 1e-12);
}

TEST(CollisionShape, CapsuleBetweenTwoPoints) {
  const CollisionShape c = make_capsule({0.1, 0.0, 0.0}, {0.1, 0.0, 0.1}, 0.01);
  // The segment's points are at distance -radius, a point 3 cm off its middle at 2 cm.
  EXPECT_NEAR(c.signed_distance(c.X_HS.inverse() * Eigen::Vector3d(0.1, 0.0, 0.1)), -0.01, 1e-12);
  EXPECT_NEAR(c.signed_distance(c.X_HS.inverse() * Eigen::Vector3d(0.13, 0.0, 0.05)), 0.02, 1e-12);
}

// Clearance by a loop over every point and shape: no index involved.
double brute_force_clearance(const OrientedCloud& cloud, const HandCollisionModel& hand, const Eigen::Isometry3d& X_WH) {
  double best = std::numeric_limits<double>::infinity();
  for (const CollisionShape& shape : hand.shapes) {
    const Eigen::Isometry3d X_SW = (X_WH * shape.X_HS).inverse();
    for (const Eigen::Vector3d& p : cloud.positions) best = std::min(best, shape.signed_distance(X_SW * p));
  }
  return best;
}

// A hand pose of random orientation within 20 cm (per axis) of `centre`.
Eigen::Isometry3d random_pose_near(const Eigen::Vector3d& centre, Random& random) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(random.uniform(0, 6.28), random.unit_vector()).toRotationMatrix();
  X.translation() = centre + 0.2 * Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  return X;
}

TEST(CloudCollisionChecker, ClearanceMatchesBruteForceAndValidityAgrees) {
  const Eigen::Vector3d centre(0.4, 0.0, 0.2);
  const OrientedCloud cloud = test::box_cloud(centre, {0.035, 0.025, 0.075}, 0.01);
  const HandCollisionModel hand = test::test_hand();
  CollisionCheckOptions options;
  options.check_ground = false;
  options.inside_test = false;
  const CloudCollisionChecker checker(cloud, hand, options);
  Random random(3);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Isometry3d X = random_pose_near(centre, random);
    const double expected = brute_force_clearance(cloud, hand, X);
    EXPECT_NEAR(checker.clearance(X), expected, 1e-12);
    EXPECT_EQ(checker.is_valid(X), expected > options.safety_margin);
    (expected > options.safety_margin ? valid : invalid)++;
  }
  // The sample covers both answers, or it tests nothing.
  EXPECT_GT(valid, 30);
  EXPECT_GT(invalid, 30);
}

// The bounded clearance (what the least clearance along a path needs): bit
// for bit the exact value where that is below the bound, at least the bound
// elsewhere; the report's nearest shape is the exact report's below the bound.
TEST(CloudCollisionChecker, ClearanceBelowABoundIsExactUnderItAndAtLeastItOtherwise) {
  const Eigen::Vector3d centre(0.4, 0.0, 0.2);
  const OrientedCloud cloud = test::box_cloud(centre, {0.035, 0.025, 0.075}, 0.01);
  CollisionCheckOptions options;
  options.ground_height = 0.15;  // the ground nearest for some poses
  const CloudCollisionChecker checker(cloud, test::test_hand(), options);
  Random random(8);
  int under = 0, over = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Isometry3d X = random_pose_near(centre, random);
    const ClearanceReport exact = checker.report(X);
    const double below = random.uniform(-0.02, 0.1);
    const ClearanceReport bounded = checker.report(X, below);
    if (exact.clearance < below) {
      ++under;
      EXPECT_EQ(bounded.clearance, exact.clearance);
      EXPECT_EQ(bounded.shape, exact.shape);
      EXPECT_EQ(bounded.inside, exact.inside);
      EXPECT_EQ(bounded.ground, exact.ground);
    } else {
      ++over;
      EXPECT_GE(bounded.clearance, below);
    }
  }
  EXPECT_GT(under, 50);
  EXPECT_GT(over, 50);
}

TEST(CloudCollisionChecker, MarginIsTheThreshold) {
  OrientedCloud cloud;
  cloud.positions.push_back({0.0, 0.0, 0.5});
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.02));
  CollisionCheckOptions options;
  options.safety_margin = 0.01;
  const CloudCollisionChecker checker(cloud, hand, options);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 - 0.031);
  EXPECT_TRUE(checker.is_valid(X));
  EXPECT_NEAR(checker.clearance(X), 0.011, 1e-12);
  X.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 - 0.029);
  EXPECT_FALSE(checker.is_valid(X));
}

TEST(CloudCollisionChecker, InsideTestRefusesAPoseInsideASparseCloud) {
  // A 20 cm box sampled every 5 cm: the hand fits between the points when
  // placed at the centre, but it is inside the object.
  const Eigen::Vector3d centre(0.4, 0.0, 0.3);
  const OrientedCloud cloud = test::box_cloud(centre, {0.1, 0.1, 0.1}, 0.05);
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.02));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = centre;

  CollisionCheckOptions options;
  const CloudCollisionChecker checker(cloud, hand, options);
  EXPECT_TRUE(checker.inside_test_active());
  EXPECT_TRUE(checker.inside_cloud(centre));
  EXPECT_FALSE(checker.inside_cloud(centre + Eigen::Vector3d(0, 0, 0.15)));
  EXPECT_FALSE(checker.is_valid(X));
  const ClearanceReport report = checker.report(X);
  EXPECT_TRUE(report.inside);
  EXPECT_LT(report.clearance, 0.0);

  options.inside_test = false;
  const CloudCollisionChecker without(cloud, hand, options);
  EXPECT_TRUE(without.is_valid(X));  // why the inside test exists
}

TEST(CloudCollisionChecker, BeyondTheExploredExtentNothingIsInside) {
  // An explored cloud: a 5 x 7 x 15 cm box touched on its top and on its
  // +x, -x and +y sides, never on -y. A point 2 cm beyond the last -y
  // contacts, below the top, is behind the planes of every explored face, yet
  // the cloud says nothing about it; the box's middle is still inside.
  const Eigen::Vector3d centre(0.4, 0.0, 0.2), half(0.025, 0.035, 0.075);
  const OrientedCloud box = test::box_cloud(centre, half, 0.005);
  OrientedCloud explored;
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    const bool minus_y_side = box.normals[i].y() < -0.5;
    const bool upper_part = box.positions[i].z() > centre.z();
    if (minus_y_side || !upper_part || box.positions[i].y() < centre.y() - 0.03) continue;
    explored.positions.push_back(box.positions[i]);
    explored.normals.push_back(box.normals[i]);
  }
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.005));
  const CloudCollisionChecker checker(explored, hand, CollisionCheckOptions{});
  EXPECT_TRUE(checker.inside_cloud(centre + Eigen::Vector3d(0.0, 0.0, 0.04)));
  EXPECT_FALSE(checker.inside_cloud(Eigen::Vector3d(0.4, -0.05, 0.25)));
  EXPECT_FALSE(checker.inside_cloud(centre + Eigen::Vector3d(0.0, 0.0, 0.1)));
}

TEST(CloudCollisionChecker, GroundIsAnObstacle) {
  OrientedCloud cloud;
  cloud.positions.push_back({1.0, 1.0, 1.0});
  HandCollisionModel hand;
  hand.shapes.push_back(make_capsule({0, 0, 0}, {0, 0, 0.1}, 0.01));
  const CloudCollisionChecker checker(cloud, hand, CollisionCheckOptions{});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.05);
  // Capsule from z 0.05 to 0.15, radius 1 cm: 4 cm above the ground.
  EXPECT_NEAR(checker.clearance(X), 0.04, 1e-12);
  EXPECT_TRUE(checker.report(X).ground);
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // pointing down
  EXPECT_FALSE(checker.is_valid(X));
}

TEST(CloudCollisionChecker, SurfaceSamplesCloseGapsBetweenPoints) {
  OrientedCloud cloud;
  cloud.positions = {{0, 0, 0.5}, {0.3, 0, 0.5}, {0, 0.3, 0.5}};
  TriangleMesh surface;
  surface.vertices = cloud.positions;
  surface.triangles = {{0, 1, 2}};
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.02));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.1, 0.1, 0.5);
  CollisionCheckOptions options;
  options.inside_test = false;
  EXPECT_TRUE(CloudCollisionChecker(cloud, hand, options).is_valid(X));
  const CloudCollisionChecker with_surface(cloud, hand, options, &surface);
  EXPECT_GT(with_surface.obstacle_point_count(), 100u);
  EXPECT_FALSE(with_surface.is_valid(X));
}

TEST(CollisionCheckOptions, CheckNamesTheBadField) {
  CollisionCheckOptions options;
  options.safety_margin = -1.0;
  try {
    options.check();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("option --safety-margin: must be >= 0, got -1"), std::string::npos);
  }
}

}  // namespace
}  // namespace tg
