#pragma once
// two doubles at a time for the nets' small loops: an SSE2-sized vector type (GCC vector extension) with
// unaligned loads and stores, and a table-driven e^x on it

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace qcon::detail {

// two doubles in one SSE2 register (GCC vector extension); loads and stores go through memcpy, so no alignment
// is assumed
using Pair = double __attribute__((vector_size(16)));

inline Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store_pair(double* p, Pair v) { std::memcpy(p, &v, sizeof v); }

// 2^(j/128) for j = 0..127: the table of exp_pair
inline constexpr std::array<double, 128> exp2_table = [] {
  std::array<double, 128> t{};
  for (std::size_t j = 0; j < t.size(); ++j) t[j] = std::exp2(static_cast<double>(j) / 128.0);
  return t;
}();

using Bits = long long __attribute__((vector_size(16)));

// e^x of two doubles, table-driven as libm does it: x = (128 m + j) ln2/128 + r with |r| <= ln2/256, so
// e^x = 2^m 2^(j/128) e^r and e^r needs its series only to r^5 (truncation below 1e-18 relative); x is clamped to
// [-708, 708] so the result stays a normal number. Within a few ulp of std::exp.
inline Pair exp_pair(Pair x) {
  const Pair lo = {-708.0, -708.0}, hi = {708.0, 708.0};
#if defined(__SSE2__)
  x = _mm_min_pd(hi, _mm_max_pd(lo, x));  // one instruction each (x second, so a NaN passes through)
#else
  x = x < lo ? lo : x;
  x = x > hi ? hi : x;
#endif
  const Pair shifter = {0x1.8p52, 0x1.8p52};  // adding it rounds to an integer held in the low mantissa bits
  const Pair t = x * (128.0 / 0.6931471805599453) + shifter;
  const Pair k = t - shifter;
  const Pair r = (x - k * (0.6931471803691238 / 128.0)) - k * (1.9082149292705877e-10 / 128.0);
  const Bits n = std::bit_cast<Bits>(t) - std::bit_cast<Bits>(shifter);
  const Pair table = {exp2_table[static_cast<std::size_t>(n[0] & 127)],
                      exp2_table[static_cast<std::size_t>(n[1] & 127)]};
  // m << 52 for m = n >> 7, as the top twelve bits of n << 45: SSE2 has no 64-bit arithmetic shift
  const Bits top_bits = {static_cast<long long>(0xFFF0000000000000ull), static_cast<long long>(0xFFF0000000000000ull)};
  const Bits m_exponent = (n << 45) & top_bits;
  const Pair scale = std::bit_cast<Pair>(std::bit_cast<Bits>(table) + m_exponent);
  const Pair p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0)))));
  return scale * p;
}

}  // namespace qcon::detail
