#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "approach/approach_planner.h"
#include "approach_fixtures.h"

namespace tg {
namespace {

const Eigen::Vector3d kBoxCentre(0.4, 0.0, 0.2);
const Eigen::Vector3d kBoxHalf(0.035, 0.025, 0.075);

// The independent check of a path state: every shape against every cloud
// point by a plain loop, every shape origin outside the true box, every shape
// above the ground. Shares no code with CloudCollisionChecker.
bool independently_valid(const OrientedCloud& cloud, const HandCollisionModel& hand, const Eigen::Isometry3d& X_WH,
                         double margin) {
  for (const CollisionShape& shape : hand.shapes) {
    const Eigen::Isometry3d X_WS = X_WH * shape.X_HS;
    const Eigen::Vector3d origin = X_WS.translation();
    const Eigen::Vector3d local = (origin - kBoxCentre).cwiseAbs();
    if ((local.array() < kBoxHalf.array()).all()) return false;
    for (const Eigen::Vector3d& p_W : cloud.positions) {
      // The shape's nearest distance written out per kind, in the world frame.
      double d = 0.0;
      if (shape.kind == ShapeKind::sphere) {
        d = (p_W - origin).norm() - shape.radius;
      } else if (shape.kind == ShapeKind::capsule) {
        const Eigen::Vector3d axis = X_WS.linear().col(2);
        const Eigen::Vector3d a = origin - shape.half_length * axis, b = origin + shape.half_length * axis;
        const double t = std::clamp((p_W - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        d = (p_W - (a + t * (b - a))).norm() - shape.radius;
      } else {
        Eigen::Vector3d q = X_WS.linear().transpose() * (p_W - origin);
        for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i], -shape.half_extents[i], shape.half_extents[i]);
        d = (X_WS * q - p_W).norm();  // zero inside, which is a collision either way
      }
      if (d <= margin) return false;
    }
    // Lowest point of the shape above the ground z = 0.
    double lowest = origin.z();
    if (shape.kind == ShapeKind::sphere) {
      lowest -= shape.radius;
    } else if (shape.kind == ShapeKind::capsule) {
      lowest -= shape.radius + shape.half_length * std::abs(X_WS.linear()(2, 2));
    } else {
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d c((corner & 1 ? 1 : -1) * shape.half_extents.x(),
                                (corner & 2 ? 1 : -1) * shape.half_extents.y(),
                                (corner & 4 ? 1 : -1) * shape.half_extents.z());
        lowest = std::min(lowest, (X_WS * c).z());
      }
    }
    if (lowest <= margin) return false;
  }
  return true;
}

struct Problem {
  OrientedCloud cloud = test::box_cloud(kBoxCentre, kBoxHalf, 0.01);
  HandCollisionModel hand = test::test_hand();
  // Start: beside and above the box, palm facing +x.
  Eigen::Isometry3d start = test::pose_from_axes({0.15, -0.2, 0.45}, {1, 0, 0}, {0, 1, 0});
  // Goal: the pre-grasp of the 5 cm face pair from the top, palm facing down,
  // thumb and fingers on either side of the box along y.
  Eigen::Isometry3d goal = test::pose_from_axes(kBoxCentre + Eigen::Vector3d(0, 0, 0.09), {0, 0, -1}, {0, 1, 0});
};

void expect_path_valid(const Problem& problem, const PlanResult& result, const PlannerOptions& options,
                       double margin) {
  ASSERT_EQ(result.status, PlanStatus::solved) << result.statistics.ompl_status;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_TRUE(result.path.front().isApprox(problem.start));
  EXPECT_TRUE(result.path.back().isApprox(problem.goal));
  const auto states = interpolate_path(result.path, 0.001, options.rotation_weight);
  EXPECT_GT(states.size(), 100u);
  for (std::size_t i = 0; i < states.size(); ++i)
    ASSERT_TRUE(independently_valid(problem.cloud, problem.hand, states[i], margin)) << "state " << i;
}

TEST(ApproachPlanner, EveryStateOfTheReturnedPathIsCollisionFree) {
  seed_planner(11);
  const Problem problem;
  const CloudCollisionChecker checker(problem.cloud, problem.hand, CollisionCheckOptions{});
  ASSERT_TRUE(checker.is_valid(problem.start));
  ASSERT_TRUE(checker.is_valid(problem.goal));
  // The straight motion would run through the box: the planner has work to do.
  bool straight_valid = true;
  for (const auto& X : interpolate_path({problem.start, problem.goal}, 0.002, 0.1))
    straight_valid = straight_valid && checker.is_valid(X);
  EXPECT_FALSE(straight_valid);

  PlannerOptions options;
  options.time_limit = 5.0;
  const PlanResult result = plan_approach(checker, problem.start, problem.goal, options);
  expect_path_valid(problem, result, options, checker.options().safety_margin);
  const PlannerStatistics& s = result.statistics;
  EXPECT_EQ(s.planner, "rrtconnect");
  EXPECT_GT(s.planner_states, 2u);
  EXPECT_LE(s.path_states, s.raw_path_states);
  EXPECT_LE(s.path_length, s.raw_path_length + 1e-9);
  EXPECT_GE(s.translation_length, (problem.goal.translation() - problem.start.translation()).norm() - 1e-9);
  EXPECT_GT(s.min_clearance, checker.options().safety_margin);
}

class EachPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EachPlanner, FindsAValidPath) {
  seed_planner(5);
  const Problem problem;
  const CloudCollisionChecker checker(problem.cloud, problem.hand, CollisionCheckOptions{});
  PlannerOptions options;
  options.planner = GetParam();
  // A bound, not a budget: every planner returns at its first solution (under
  // a second in a Release build; RRT* needs over 10 s under AddressSanitizer).
  options.time_limit = 60.0;
  const PlanResult result = plan_approach(checker, problem.start, problem.goal, options);
  expect_path_valid(problem, result, options, checker.options().safety_margin);
  EXPECT_EQ(result.statistics.planner, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Planners, EachPlanner, ::testing::Values("rrtconnect", "rrtstar", "prm", "bitstar"));

TEST(ApproachPlanner, GoalInsideTheCloudIsRefused) {
  seed_planner(2);
  const Problem problem;
  const CloudCollisionChecker checker(problem.cloud, problem.hand, CollisionCheckOptions{});
  // The TCP at the box centre, palm down.
  const Eigen::Isometry3d inside = test::pose_from_axes(kBoxCentre, {0, 0, -1}, {0, 1, 0});
  const PlanResult result = plan_approach(checker, problem.start, inside, PlannerOptions{});
  EXPECT_EQ(result.status, PlanStatus::goal_invalid);
  EXPECT_TRUE(result.path.empty());
  EXPECT_STREQ(plan_status_name(result.status), "goal_invalid");
}

TEST(ApproachPlanner, GoalInsideASparseCloudIsRefusedByTheNormals) {
  seed_planner(2);
  // A 20 cm box sampled every 6 cm and a single small sphere as the hand: no
  // point is near the centre, only the outward normals say it is inside.
  const Eigen::Vector3d centre(0.4, 0.0, 0.3);
  const OrientedCloud cloud = test::box_cloud(centre, {0.1, 0.1, 0.1}, 0.066);
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.01));
  const CloudCollisionChecker checker(cloud, hand, CollisionCheckOptions{});
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity(), goal = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0.1, 0.0, 0.5);
  goal.translation() = centre;
  EXPECT_EQ(plan_approach(checker, start, goal, PlannerOptions{}).status, PlanStatus::goal_invalid);
}

TEST(ApproachPlanner, StartInCollisionIsRefused) {
  const Problem problem;
  const CloudCollisionChecker checker(problem.cloud, problem.hand, CollisionCheckOptions{});
  const Eigen::Isometry3d start = test::pose_from_axes(kBoxCentre + Eigen::Vector3d(0.05, 0, 0), {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(plan_approach(checker, start, problem.goal, PlannerOptions{}).status, PlanStatus::start_invalid);
}

TEST(ApproachPlanner, EnclosedGoalHasNoPath) {
  seed_planner(3);
  // The goal in a closed spherical cavity (normals pointing into the cavity,
  // so the goal is not inside the object), the start outside.
  OrientedCloud cloud;
  const Eigen::Vector3d centre(0.4, 0.0, 0.3);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 80; ++j) {
      const double theta = M_PI * (i + 0.5) / 40, phi = 2 * M_PI * j / 80;
      const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      cloud.positions.push_back(centre + 0.1 * u);
      cloud.normals.push_back(-u);
    }
  HandCollisionModel hand;
  hand.shapes.push_back(make_sphere(Eigen::Vector3d::Zero(), 0.02));
  CollisionCheckOptions collision;
  collision.inside_test = false;
  const CloudCollisionChecker checker(cloud, hand, collision);
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity(), goal = Eigen::Isometry3d::Identity();
  start.translation() = centre + Eigen::Vector3d(0, 0, 0.25);
  goal.translation() = centre;
  PlannerOptions options;
  options.time_limit = 0.3;
  const PlanResult result = plan_approach(checker, start, goal, options);
  EXPECT_EQ(result.status, PlanStatus::no_path);
  EXPECT_TRUE(result.path.empty());
}

TEST(PlannerOptions, UnknownPlannerIsRefusedWithTheList) {
  PlannerOptions options;
  options.planner = "astar";
  try {
    options.check();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("astar"), std::string::npos);
    EXPECT_NE(message.find("rrtconnect"), std::string::npos);
  }
}

TEST(InterpolatePath, StepsAreBoundedAndEndsKept) {
  const Eigen::Isometry3d a = test::pose_from_axes({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
  const Eigen::Isometry3d b = test::pose_from_axes({0.1, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const auto poses = interpolate_path({a, b}, 0.01, 0.1);
  ASSERT_GE(poses.size(), 3u);
  EXPECT_TRUE(poses.front().isApprox(a));
  EXPECT_TRUE(poses.back().isApprox(b));
  for (std::size_t i = 1; i < poses.size(); ++i) EXPECT_LE(pose_distance(poses[i - 1], poses[i], 0.1), 0.01 + 1e-9);
  // 0.1 m + 0.1 m/rad * pi/2 rad: 0.257 in the metric.
  EXPECT_NEAR(pose_distance(a, b, 0.1), 0.1 + 0.1 * M_PI / 2, 1e-9);
}

}  // namespace
}  // namespace tg
