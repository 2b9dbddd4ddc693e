#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.h"

namespace tg {
namespace {

TEST(CoreRandom, SameSeedSameSequence) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs = differs || x != c.uniform();
    EXPECT_EQ(a.normal(), b.normal());
    EXPECT_EQ(a.index(7), b.index(7));
    EXPECT_EQ(a.unit_vector(), b.unit_vector());
  }
  EXPECT_TRUE(differs);
}

// Pinned values: our distributions are our own code, so these hold with any
// standard library (they depend only on std::mt19937_64, which is specified).
TEST(CoreRandom, ValuesDoNotDependOnTheStandardLibrary) {
  // The C++ standard fixes the 10000th draw of mt19937_64 seeded with 5489.
  Random random(5489);
  random.engine().discard(9999);
  EXPECT_EQ(random.uniform(), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST(CoreRandom, UniformAndIndexStayInRange) {
  Random random(7);
  std::vector<int> histogram(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = random.uniform(-2.0, 3.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 3.0);
    const std::uint64_t k = random.index(5);
    ASSERT_LT(k, 5u);
    ++histogram[k];
  }
  for (const int count : histogram) EXPECT_NEAR(count, 10000, 500);  // > 10 sigma away would be a bug
  EXPECT_EQ(random.index(1), 0u);
  // A range that is not a power of two near 2^64 is still accepted.
  EXPECT_LT(random.index((std::uint64_t(1) << 63) + 1), (std::uint64_t(1) << 63) + 1);
}

TEST(CoreRandom, NormalHasUnitVarianceAndUnitVectorsUnitLength) {
  Random random(3);
  const int n = 200000;
  double sum = 0, sum_squares = 0;
  for (int i = 0; i < n; ++i) {
    const double x = random.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_squares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum_squares / n, 1.0, 0.02);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = random.unit_vector();
    ASSERT_NEAR(u.norm(), 1.0, 1e-12);
    mean += u;
  }
  EXPECT_LT((mean / n).norm(), 0.01);
}

}  // namespace
}  // namespace tg
