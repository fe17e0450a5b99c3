#pragma once
/// @file
/// A small, fully specified random generator, so that the same seed gives the
/// same numbers on every platform and standard library (std's distributions
/// are implementation-defined).

#include <array>
#include <cstdint>

namespace footfall {

/// xoshiro256** seeded through splitmix64.
class Rng {
 public:
  /// Expands `seed` into the four state words with splitmix64; any seed, 0
  /// included, gives a valid state.
  explicit Rng(std::uint64_t seed);

  /// The next 64 random bits, and the generator moves on.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform integer in [0, n), unbiased; n > 0.
  std::uint32_t uniform_int(std::uint32_t n);

  /// The whole generator state, to save and restore a stream exactly.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  /// @throws Error for the all-zero state (xoshiro's one invalid state).
  static Rng from_state(const std::array<std::uint64_t, 4>& state);

 private:
  std::uint64_t s_[4];
};

/// Mixes two values into one seed (e.g. a run seed and an episode index).
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

}  // namespace footfall
