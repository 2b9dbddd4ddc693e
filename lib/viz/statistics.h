#pragma once
// The statistics every experiment table reports (docs/evaluation.md): a
// success rate with its n and Wilson 95 % score interval, a mean with its
// sample standard deviation and n. The one place they are computed.

#include <cstddef>
#include <vector>

namespace tg {

struct Proportion {
  std::size_t successes = 0;
  std::size_t n = 0;
  double rate = 0.0;     // successes / n (0 for n = 0)
  double low = 0.0;      // Wilson score interval at `z`
  double high = 1.0;     // (0 and 1 for n = 0: nothing is known)
};

// z of a two-sided 95 % interval of the normal distribution.
constexpr double kZ95 = 1.959963984540054;

// Wilson score interval (Wilson 1927; Brown, Cai & DasGupta 2001 recommend
// it over the normal approximation for small n and rates near 0 or 1):
//   centre = (p + z²/2n) / (1 + z²/n),  half = z / (1 + z²/n) · sqrt(p(1-p)/n + z²/4n²).
// Requires successes <= n.
Proportion wilson_interval(std::size_t successes, std::size_t n, double z = kZ95);

struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;       // sample standard deviation (n - 1); 0 for n < 2
};

Summary summarise_values(const std::vector<double>& values);

}  // namespace tg
