#pragma once
// ODE's process-wide set-up (once per process, its per-thread data once per thread) and its message counter.

#include <cstdint>

namespace brio::detail {

// initialises ODE once per process and its per-thread data once per thread
void ensure_ode_ready();

// ODE messages raised on this thread so far
std::uint64_t ode_message_count() noexcept;

}  // namespace brio::detail
