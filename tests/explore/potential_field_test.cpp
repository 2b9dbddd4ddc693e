#include "explore/potential_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/random.h"
#include "explore/spatial_hash_grid.h"
#include "support/check_refuses.h"

namespace tg {
namespace {

FieldQuery fingertip_query() {
  FieldQuery q;
  q.repulsive_gain = 2e-4;
  q.repulsive_range = 0.015;
  return q;
}

Eigen::Vector3d random_point(Random& random, double half_extent) {
  return Eigen::Vector3d(random.uniform(-half_extent, half_extent), random.uniform(-half_extent, half_extent),
                         random.uniform(-half_extent, half_extent));
}

TEST(SpatialHashGrid, RadiusQueriesMatchBruteForce) {
  Random random(7);
  SpatialHashGrid grid(0.01);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3000; ++i) {
    points.push_back(random_point(random, 0.1));
    grid.insert(i, points.back());
  }
  // Remove every third point.
  std::set<int> removed;
  for (int i = 0; i < 3000; i += 3) {
    ASSERT_TRUE(grid.remove(i, points[static_cast<std::size_t>(i)]));
    removed.insert(i);
  }
  EXPECT_FALSE(grid.remove(0, points[0]));
  EXPECT_EQ(grid.size(), 2000u);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p = random_point(random, 0.12);
    const double radius = random.uniform(0.0, 0.04);
    std::vector<int> expected;
    for (int i = 0; i < 3000; ++i) {
      if (!removed.count(i) && (points[static_cast<std::size_t>(i)] - p).norm() <= radius) expected.push_back(i);
    }
    std::vector<int> found = grid.within(p, radius);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << "query " << q;
    EXPECT_EQ(grid.any_within(p, radius), !expected.empty());
    const int nearest = grid.nearest_within(p, radius);
    if (expected.empty()) {
      EXPECT_EQ(nearest, -1);
    } else {
      double best = 1e9;
      for (const int i : expected) best = std::min(best, (points[static_cast<std::size_t>(i)] - p).norm());
      EXPECT_DOUBLE_EQ((points[static_cast<std::size_t>(nearest)] - p).norm(), best);
    }
  }
}

TEST(SpatialHashGrid, LargeQueryVisitsOccupiedCellsOnly) {
  SpatialHashGrid grid(0.001);
  grid.insert(0, Eigen::Vector3d(0.0, 0.0, 0.0));
  grid.insert(1, Eigen::Vector3d(0.5, 0.0, 0.0));
  // A query of radius 1 m over millimetre cells would visit 8e9 cells.
  EXPECT_EQ(grid.within(Eigen::Vector3d::Zero(), 1.0).size(), 2u);
  EXPECT_EQ(grid.within(Eigen::Vector3d::Zero(), 0.4).size(), 1u);
}

TEST(PotentialField, IndexedForceMatchesBruteForceWithThousandsOfSources) {
  PotentialFieldOptions options;
  PotentialField field(options);
  Random random(11);
  for (int i = 0; i < 5000; ++i) field.add(SourceOrigin::contact, random_point(random, 0.08));
  for (int i = 0; i < 200; ++i) field.add(SourceOrigin::estimate, random_point(random, 0.1));
  // Delete some of each kind, so the index has seen removals.
  for (int id = 0; id < 5200; id += 7) field.remove(id);
  EXPECT_GT(field.live_count(SourceKind::repulsive), 4000u);
  for (const double range : {0.005, 0.015, 0.02, 0.08}) {
    FieldQuery query = fingertip_query();
    query.repulsive_range = range;
    for (int q = 0; q < 300; ++q) {
      const Eigen::Vector3d p = random_point(random, 0.1);
      const Eigen::Vector3d indexed = field.force(p, query);
      const Eigen::Vector3d brute = field.force_brute_force(p, query);
      ASSERT_LE((indexed - brute).norm(), 1e-9 * std::max(1.0, brute.norm())) << "range " << range << " query " << q;
    }
  }
}

TEST(PotentialField, ForceIsMinusTheGradientOfThePotential) {
  PotentialField field(PotentialFieldOptions{});
  field.add(SourceOrigin::estimate, Eigen::Vector3d(0.05, 0.0, 0.0));
  field.add(SourceOrigin::gap, Eigen::Vector3d(-0.03, 0.02, 0.01));
  field.add(SourceOrigin::contact, Eigen::Vector3d(0.0, 0.0, 0.0));
  field.add(SourceOrigin::contact, Eigen::Vector3d(0.004, 0.003, 0.0));
  const FieldQuery query = fingertip_query();
  const double h = 1e-7;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.006, 0.0, 0.002), Eigen::Vector3d(-0.01, 0.004, 0.003),
                                   Eigen::Vector3d(0.02, -0.01, 0.0)}) {
    Eigen::Vector3d numeric;
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[axis] = h;
      numeric[axis] = -(field.potential(p + d, query) - field.potential(p - d, query)) / (2 * h);
    }
    const Eigen::Vector3d analytic = field.force(p, query);
    EXPECT_LE((numeric - analytic).norm(), 1e-5 * analytic.norm()) << p.transpose();
  }
}

TEST(PotentialField, AttractionPointsToTheNearerSourceAndIsBounded) {
  PotentialFieldOptions options;
  PotentialField field(options);
  field.add(SourceOrigin::estimate, Eigen::Vector3d(0.02, 0.0, 0.0));
  field.add(SourceOrigin::estimate, Eigen::Vector3d(-0.10, 0.0, 0.0));
  // Between the two, nearer the first: the pull goes to the first.
  const Eigen::Vector3d f = field.force(Eigen::Vector3d(0.0, 0.0, 0.0), FieldQuery{});
  EXPECT_GT(f.x(), 0.0);
  // The softened potential bounds the gradient by 2 k / (3 sqrt(3) eps^2) per source.
  const double bound = 2.0 * options.attractive_gain /
                       (3.0 * std::sqrt(3.0) * options.attractive_softening * options.attractive_softening);
  Random random(3);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(0.02, 0.0, 0.0) + random_point(random, 0.02);
    EXPECT_LE(field.force(p, FieldQuery{}).norm(), 2.0 * bound);
  }
  // Inverted (small reconfiguration): the same force, the other way.
  FieldQuery inverted;
  inverted.invert_attractive = true;
  EXPECT_TRUE(field.force(Eigen::Vector3d::Zero(), inverted).isApprox(-f));
}

TEST(PotentialField, RepulsionHasFiniteRangeAndPushesAway) {
  PotentialField field(PotentialFieldOptions{});
  field.add(SourceOrigin::contact, Eigen::Vector3d::Zero());
  const FieldQuery query = fingertip_query();
  EXPECT_EQ(field.force(Eigen::Vector3d(0.0151, 0.0, 0.0), query), Eigen::Vector3d::Zero());
  const Eigen::Vector3d near = field.force(Eigen::Vector3d(0.005, 0.0, 0.0), query);
  const Eigen::Vector3d nearer = field.force(Eigen::Vector3d(0.003, 0.0, 0.0), query);
  EXPECT_GT(near.x(), 0.0);
  EXPECT_GT(nearer.x(), near.x());
  EXPECT_NEAR(near.y(), 0.0, 1e-12);
}

TEST(PotentialField, BookkeepingCountsByOriginAndNeverReusesIds) {
  PotentialField field(PotentialFieldOptions{});
  const int a = field.add(SourceOrigin::estimate, Eigen::Vector3d::Zero());
  const int b = field.add(SourceOrigin::gap, Eigen::Vector3d(0.01, 0.0, 0.0));
  const int c = field.add(SourceOrigin::contact, Eigen::Vector3d(0.02, 0.0, 0.0));
  EXPECT_EQ(field.live_count(SourceKind::attractive), 2u);
  EXPECT_EQ(field.live_count(SourceKind::repulsive), 1u);
  EXPECT_TRUE(field.remove(a));
  EXPECT_FALSE(field.remove(a));
  EXPECT_EQ(field.live_count(SourceOrigin::estimate), 0u);
  EXPECT_EQ(field.deleted_count(SourceOrigin::estimate), 1u);
  EXPECT_EQ(field.attractive_ids(), std::vector<int>{b});
  const int d = field.add(SourceOrigin::isolated, Eigen::Vector3d::Zero());
  EXPECT_EQ(d, 3);
  EXPECT_EQ(field.attractive_within(Eigen::Vector3d::Zero(), 0.005), std::vector<int>{d});
  EXPECT_EQ(field.source(c).origin, SourceOrigin::contact);
  field.remove_all_attractive();
  EXPECT_EQ(field.live_count(SourceKind::attractive), 0u);
  EXPECT_EQ(field.live_count(SourceKind::repulsive), 1u);
}

TEST(PotentialField, OptionsAreChecked) {
  EXPECT_TRUE(testing::check_refuses<PotentialFieldOptions>([](auto& o) { o.attractive_softening = 0.0; },
                                                           "attractive-softening"));
}

TEST(Velocity, SpeedIsBoundedAndContinuous) {
  const Eigen::Vector3d big(300.0, 400.0, 0.0);
  EXPECT_NEAR(bounded_velocity(big, 0.05, 1.0).norm(), 0.05, 1e-15);
  EXPECT_TRUE(bounded_velocity(big, 0.05, 1.0).normalized().isApprox(big.normalized()));
  EXPECT_NEAR(bounded_velocity(Eigen::Vector3d(0.5, 0.0, 0.0), 0.05, 1.0).norm(), 0.025, 1e-15);
  EXPECT_EQ(bounded_velocity(Eigen::Vector3d::Zero(), 0.05, 1.0), Eigen::Vector3d::Zero());
}

TEST(Velocity, TangentialMotionDropsOnlyTheComponentIntoTheSurface) {
  const Eigen::Vector3d n(0.0, 0.0, 1.0);
  EXPECT_TRUE(tangential_velocity(Eigen::Vector3d(0.01, 0.02, -0.03), n).isApprox(Eigen::Vector3d(0.01, 0.02, 0.0)));
  EXPECT_TRUE(tangential_velocity(Eigen::Vector3d(0.01, 0.0, 0.03), n).isApprox(Eigen::Vector3d(0.01, 0.0, 0.03)));
}

TEST(Velocity, ASlidingRcpMovesAlongTheSurfaceAtFullSpeed) {
  // Pulled almost straight into a floor (the hand on its thumb, pulled down):
  // bound first, the tangential rest is 1 % of the bound; sliding, all of it.
  const Eigen::Vector3d force(40.0, 0.0, -4000.0);
  const std::vector<Eigen::Vector3d> floor{Eigen::Vector3d(0.0, 0.0, 1.0)};
  const Eigen::Vector3d creep = constrained_velocity(force, floor, 0.04, 10.0, false);
  const Eigen::Vector3d slide = constrained_velocity(force, floor, 0.04, 10.0, true);
  EXPECT_NEAR(creep.norm(), 0.04 * 40.0 / force.norm(), 1e-12);
  EXPECT_NEAR(slide.norm(), 0.04, 1e-12);
  EXPECT_TRUE(slide.normalized().isApprox(Eigen::Vector3d::UnitX()));
  // A weak tangential part slows it down as near any equilibrium.
  EXPECT_NEAR(constrained_velocity(Eigen::Vector3d(5.0, 0.0, -4000.0), floor, 0.04, 10.0, true).norm(), 0.02, 1e-12);
  // Two constraints: the motion is along their common edge only.
  const std::vector<Eigen::Vector3d> corner{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(1.0, 0.0, 0.0)};
  const Eigen::Vector3d edge = constrained_velocity(Eigen::Vector3d(-100.0, 30.0, -100.0), corner, 0.04, 10.0, true);
  EXPECT_TRUE(edge.isApprox(Eigen::Vector3d(0.0, 0.04, 0.0)));
  // Without contacts both are the bounded velocity.
  EXPECT_TRUE(constrained_velocity(force, {}, 0.04, 10.0, true).isApprox(bounded_velocity(force, 0.04, 10.0)));
  EXPECT_TRUE(constrained_velocity(force, {}, 0.04, 10.0, false).isApprox(bounded_velocity(force, 0.04, 10.0)));
}

}  // namespace
}  // namespace tg
