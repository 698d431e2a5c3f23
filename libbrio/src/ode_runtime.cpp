#include "ode_runtime.hpp"

#include <cstdarg>
#include <mutex>
#include <ode/ode.h>

namespace brio::detail {
namespace {

thread_local std::uint64_t ode_messages = 0;

// ODE's non-fatal messages (such as a degenerate contact LCP it recovers from) are counted, not printed
void count_message(int, const char*, va_list) { ++ode_messages; }

}  // namespace

std::uint64_t ode_message_count() noexcept { return ode_messages; }

void ensure_ode_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&count_message);
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(static_cast<unsigned>(dAllocateMaskAll));
    thread_ready = true;
  }
}

}  // namespace brio::detail
