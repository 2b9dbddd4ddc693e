#include <gtest/gtest.h>

#include <algorithm>

#include "core/random.h"
#include "approach/point_index.h"

namespace tg {
namespace {

std::vector<Eigen::Vector3d> random_points(Random& random, int n) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    points.emplace_back(random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-0.05, 0.05));
  return points;
}

TEST(PointIndex, QueriesMatchBruteForce) {
  Random random(7);
  const std::vector<Eigen::Vector3d> points = random_points(random, 500);
  const PointIndex index(points);
  ASSERT_EQ(index.size(), 500u);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d query(random.uniform(-0.15, 0.15), random.uniform(-0.15, 0.15), random.uniform(-0.1, 0.1));
    std::vector<std::pair<double, std::size_t>> all;
    for (std::size_t i = 0; i < points.size(); ++i) all.emplace_back((points[i] - query).squaredNorm(), i);
    std::sort(all.begin(), all.end());

    std::size_t nearest = 0;
    double distance = 0.0;
    ASSERT_TRUE(index.nearest(query, nearest, distance));
    EXPECT_EQ(nearest, all[0].second);
    EXPECT_NEAR(distance, std::sqrt(all[0].first), 1e-12);

    const std::vector<std::size_t> k = index.k_nearest(query, 9);
    ASSERT_EQ(k.size(), 9u);
    for (std::size_t j = 0; j < 9; ++j) EXPECT_EQ(k[j], all[j].second);

    const double radius = 0.03;
    std::vector<std::size_t> expected;
    for (const auto& [d2, i] : all)
      if (d2 <= radius * radius) expected.push_back(i);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(index.within(query, radius), expected);
    EXPECT_EQ(index.any_within(query, radius), !expected.empty());
    std::vector<std::size_t> visited;
    index.visit_within(query, radius, [&visited](std::size_t i) {
      visited.push_back(i);
      return true;
    });
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, expected);
    std::size_t calls = 0;
    index.visit_within(query, radius, [&calls](std::size_t) { return ++calls < 2; });
    EXPECT_EQ(calls, std::min<std::size_t>(expected.size(), 2));  // stops when told
  }
}

TEST(PointIndex, EmptyAndTinyIndexes) {
  const PointIndex empty(std::vector<Eigen::Vector3d>{});
  std::size_t i = 0;
  double d = 0.0;
  EXPECT_FALSE(empty.nearest(Eigen::Vector3d::Zero(), i, d));
  EXPECT_TRUE(empty.k_nearest(Eigen::Vector3d::Zero(), 3).empty());
  EXPECT_FALSE(empty.any_within(Eigen::Vector3d::Zero(), 1.0));

  const PointIndex one({Eigen::Vector3d(1, 2, 3)});
  ASSERT_TRUE(one.nearest(Eigen::Vector3d::Zero(), i, d));
  EXPECT_EQ(i, 0u);
  EXPECT_NEAR(d, std::sqrt(14.0), 1e-12);
  EXPECT_EQ(one.k_nearest(Eigen::Vector3d::Zero(), 5).size(), 1u);
}

TEST(PointIndex, DuplicatePointsBreakTiesByIndex) {
  std::vector<Eigen::Vector3d> points(40, Eigen::Vector3d(0.01, 0.0, 0.0));
  const PointIndex index(points);
  const std::vector<std::size_t> k = index.k_nearest(Eigen::Vector3d::Zero(), 4);
  EXPECT_EQ(k, (std::vector<std::size_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace tg
