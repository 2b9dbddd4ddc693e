#include "viz/statistics.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tg {

Proportion wilson_interval(std::size_t successes, std::size_t n, double z) {
  TG_DEMAND(successes <= n);
  Proportion p;
  p.successes = successes;
  p.n = n;
  if (n == 0) return p;
  const double trials = static_cast<double>(n);
  p.rate = successes / trials;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / trials;
  const double centre = (p.rate + z2 / (2.0 * trials)) / denominator;
  const double half = z / denominator * std::sqrt(p.rate * (1.0 - p.rate) / trials + z2 / (4.0 * trials * trials));
  // The bounds are exact at 0 and n successes; clamp rounding only.
  p.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  p.high = successes == n ? 1.0 : std::min(1.0, centre + half);
  return p;
}

Summary summarise_values(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(s.n);
  if (s.n < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  return s;
}

}  // namespace tg
