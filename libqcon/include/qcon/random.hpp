#pragma once
/// @file random.hpp  The seeded random generator every draw in libqcon goes through (xoshiro256**).

#include <array>
#include <cstdint>

namespace qcon {

/// A small, fast, portable generator (xoshiro256** seeded by splitmix64): the same seed gives the same draws on
/// every platform and build, unlike the std distributions.
class Rng {
public:
  /// Seeds the four state words from seed through splitmix64.
  explicit Rng(std::uint64_t seed = 0);
  /// The next 64 random bits.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n) without modulo bias; n > 0.
  std::uint64_t below(std::uint64_t n);
  /// The complete state, for saving and restoring.
  std::array<std::uint64_t, 4> state() const noexcept { return s_; }
  /// Restores a state from state(); an all-zero state is refused with qcon::Error.
  void set_state(const std::array<std::uint64_t, 4>& s);

private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace qcon
