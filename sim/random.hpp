// SPDX-License-Identifier: Apache-2.0
// Deterministic random numbers for the simulator. std::mt19937_64 is fully specified by the
// standard; its distributions are not, so uniform and normal deviates are implemented here
// (53-bit uniform; Marsaglia polar method for the normal), which makes every simulated data set
// identical across standard libraries for a given seed.
#pragma once
#include <cstdint>
#include <random>
#include <string_view>

namespace sim {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a good 64-bit mixer for seed derivation.
std::uint64_t mix64(std::uint64_t x);

/// Seed of an independent stream named `name` derived from the master seed, so that switching
/// one sensor on or off does not change the noise of another.
std::uint64_t stream_seed(std::uint64_t master_seed, std::string_view name);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal deviate (polar method; the second deviate is cached).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  double cached_ = 0.0;
  bool has_cached_ = false;
};

}  // namespace sim
