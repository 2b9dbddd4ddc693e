#pragma once
// The one random engine of touchgrasp: every stochastic step takes a seeded
// engine explicitly, so a run with the same inputs and --seed is identical.
// std::mt19937_64 with our own distributions (the std:: distributions are not
// specified bit for bit across standard libraries).

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace tg {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1).
  double uniform();
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t index(std::uint64_t n);
  // Standard normal (Box-Muller).
  double normal();
  // Uniform direction on the unit sphere.
  Eigen::Vector3d unit_vector();
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace tg
