#pragma once
// splitmix64: the small seeded generator of the tasks' per-episode draws (random starts, realism draws)

#include <cstdint>

namespace brio::detail {

// the next uniform number in [0, 1) of the sequence whose state is state (advanced)
inline double splitmix_uniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace brio::detail
