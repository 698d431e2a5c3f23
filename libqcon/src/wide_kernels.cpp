#include "wide_kernels.hpp"

#include <atomic>

namespace qcon::detail {

namespace {

bool cpu_has_avx2() noexcept {
#if defined(QCON_WIDE_KERNELS)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

std::atomic<bool>& wide_switch() noexcept {
  static std::atomic<bool> on{cpu_has_avx2()};
  return on;
}

}  // namespace

bool wide_kernels() noexcept { return wide_switch().load(std::memory_order_relaxed); }

bool use_wide_kernels(bool on) noexcept {
  wide_switch().store(on && cpu_has_avx2(), std::memory_order_relaxed);
  return wide_kernels();
}

}  // namespace qcon::detail
