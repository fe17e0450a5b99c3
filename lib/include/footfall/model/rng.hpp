#pragma once
/// @file
/// A small, fully specified random generator, so that the same seed gives the
/// same numbers on every platform and standard library (std's distributions
/// are implementation-defined).

#include <cstdint>

namespace footfall {

/// xoshiro256** seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform integer in [0, n), unbiased; n > 0.
  std::uint32_t uniform_int(std::uint32_t n);

 private:
  std::uint64_t s_[4];
};

/// Mixes two values into one seed (e.g. a run seed and an episode index).
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

}  // namespace footfall
