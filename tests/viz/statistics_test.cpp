// lib/viz statistics: the Wilson 95 % interval against values computed by
// hand from centre = (p + z²/2n) / (1 + z²/n), half = z / (1 + z²/n) ·
// sqrt(p(1-p)/n + z²/4n²) with z = 1.959964, and the sample mean and s.d.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "viz/statistics.h"

namespace tg {
namespace {

// An interval computed by hand (the derivation beside each case).
struct WilsonCase {
  std::size_t successes, n;
  double rate, low, high;
};

TEST(WilsonInterval, MatchesTheValuesComputedByHand) {
  const WilsonCase cases[] = {
      // z²/n = 0.384146: high = 0.384146 / 1.384146.
      {0, 10, 0.0, 0.0, 0.277533},
      // Centre 0.5, half = 1.959964 / 1.384146 · sqrt(0.025 + 0.009604) = 0.263407.
      {5, 10, 0.5, 0.236593, 0.763407},
      // Ten of ten mirrors none of ten.
      {10, 10, 1.0, 1.0 - 0.277533, 1.0},
      // p = 0.4, z²/n = 0.192073: centre 0.496036 / 1.192073 = 0.416114,
      // half = 1.644163 · sqrt(0.012 + 0.002401) = 0.197306.
      {8, 20, 0.4, 0.218807, 0.613418},
  };
  for (const WilsonCase& c : cases) {
    SCOPED_TRACE(std::to_string(c.successes) + " of " + std::to_string(c.n));
    const Proportion p = wilson_interval(c.successes, c.n);
    EXPECT_EQ(p.successes, c.successes);
    EXPECT_EQ(p.n, c.n);
    EXPECT_DOUBLE_EQ(p.rate, c.rate);
    EXPECT_NEAR(p.low, c.low, 1e-6);
    EXPECT_NEAR(p.high, c.high, 1e-6);
  }
}

TEST(WilsonInterval, EndsExactlyAtZeroAndOne) {
  EXPECT_DOUBLE_EQ(wilson_interval(0, 10).low, 0.0);
  EXPECT_DOUBLE_EQ(wilson_interval(10, 10).high, 1.0);
}

TEST(WilsonInterval, IsNarrowerWithMoreTrialsAndContainsTheRate) {
  const Proportion small = wilson_interval(4, 10);
  const Proportion large = wilson_interval(40, 100);
  EXPECT_LT(large.high - large.low, small.high - small.low);
  EXPECT_LT(large.low, 0.4);
  EXPECT_GT(large.high, 0.4);
}

TEST(WilsonInterval, NoTrialsKnowsNothing) {
  const Proportion p = wilson_interval(0, 0);
  EXPECT_EQ(p.n, 0u);
  EXPECT_DOUBLE_EQ(p.low, 0.0);
  EXPECT_DOUBLE_EQ(p.high, 1.0);
}

TEST(SummariseValues, MeanSampleDeviationAndCount) {
  const Summary s = summarise_values({2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  const Summary one = summarise_values({3.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.sd, 0.0);
  EXPECT_EQ(summarise_values({}).n, 0u);
}

}  // namespace
}  // namespace tg
