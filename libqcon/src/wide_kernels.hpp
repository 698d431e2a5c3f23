#pragma once
// four doubles at a time for the nets' two hottest loops (a hidden layer's affine map and its tanh units), in AVX2
// where the CPU has it: the same operations on every lane in the same order as the two-at-a-time code of
// pair_math.hpp, so the same bits on every machine (no fused multiply-add: AVX2 alone does not enable it)

#include "pair_math.hpp"

#include <bit>
#include <cstddef>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define QCON_WIDE_KERNELS 1
#endif

namespace qcon::detail {

/// Whether the nets run the four-wide loops: true where the CPU has AVX2 and they are not switched off.
bool wide_kernels() noexcept;

/// Switches the four-wide loops on (where the CPU has AVX2) or off, for every thread; returns wide_kernels().
/// For tests and benchmarks that compare the two: the outputs are the same bits either way.
bool use_wide_kernels(bool on) noexcept;

#if defined(QCON_WIDE_KERNELS)

// four doubles in one AVX register (GCC vector extension); only for functions compiled for AVX2
using Quad = double __attribute__((vector_size(32)));
using QuadBits = long long __attribute__((vector_size(32)));

__attribute__((target("avx2"), always_inline)) inline Quad load_quad(const double* p) {
  Quad v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

__attribute__((target("avx2"), always_inline)) inline void store_quad(double* p, Quad v) {
  std::memcpy(p, &v, sizeof v);
}

__attribute__((target("avx2"), always_inline)) inline Quad splat(double x) { return Quad{x, x, x, x}; }

// the bits of four doubles and back (std::bit_cast is not compiled for AVX)
__attribute__((target("avx2"), always_inline)) inline QuadBits bits_of(Quad v) {
  QuadBits b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

__attribute__((target("avx2"), always_inline)) inline Quad doubles_of(QuadBits b) {
  Quad v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// exp_pair of pair_math.hpp on four lanes: the same clamp, reduction, table and series
__attribute__((target("avx2"), always_inline)) inline Quad exp_quad(Quad x) {
  x = _mm256_min_pd(splat(708.0), _mm256_max_pd(splat(-708.0), x));
  const Quad shifter = splat(0x1.8p52);
  const Quad t = x * (128.0 / 0.6931471805599453) + shifter;
  const Quad k = t - shifter;
  const Quad r = (x - k * (0.6931471803691238 / 128.0)) - k * (1.9082149292705877e-10 / 128.0);
  const QuadBits n = bits_of(t) - bits_of(shifter);
  const Quad table = {
      exp2_table[static_cast<std::size_t>(n[0] & 127)], exp2_table[static_cast<std::size_t>(n[1] & 127)],
      exp2_table[static_cast<std::size_t>(n[2] & 127)], exp2_table[static_cast<std::size_t>(n[3] & 127)]};
  const long long top = static_cast<long long>(0xFFF0000000000000ull);
  const QuadBits m_exponent = (n << 45) & QuadBits{top, top, top, top};
  const Quad scale = doubles_of(bits_of(table) + m_exponent);
  const Quad p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0)))));
  return scale * p;
}

// tanh_pair of net.cpp on four lanes: sign(x) (1 - e) / (1 + e) with e = e^(-2 c |x|)
__attribute__((target("avx2"), always_inline)) inline Quad tanh_quad(Quad x, double c) {
  const long long s = static_cast<long long>(0x8000000000000000ull);
  const QuadBits sign = {s, s, s, s};
  const QuadBits bits = bits_of(x);
  const Quad e = exp_quad(doubles_of(bits & ~sign) * splat(-2.0 * c));
  return doubles_of(bits_of((1.0 - e) / (1.0 + e)) | (bits & sign));
}

#endif

}  // namespace qcon::detail
