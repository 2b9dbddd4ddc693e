#include "core/random.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace tg {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

double Random::uniform() {
  // The top 53 bits of one draw, scaled: every double in [0, 1) on a 2^-53 grid.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

std::uint64_t Random::index(std::uint64_t n) {
  TG_DEMAND(n > 0);
  // Rejection of the incomplete last block keeps every index equally likely.
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % n + 1) % n;
  std::uint64_t draw = engine_();
  while (draw > limit) draw = engine_();
  return draw % n;
}

double Random::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 1 - uniform() lies in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double angle = kTwoPi * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

Eigen::Vector3d Random::unit_vector() {
  // Archimedes: z uniform in [-1, 1] and a uniform azimuth are uniform on the sphere.
  const double z = uniform(-1.0, 1.0);
  const double azimuth = kTwoPi * uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Eigen::Vector3d(r * std::cos(azimuth), r * std::sin(azimuth), z);
}

}  // namespace tg
