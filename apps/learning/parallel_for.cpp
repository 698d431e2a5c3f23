#include "parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace brio::learning {

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&](int thread) {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i, thread);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  const int used =
      static_cast<int>(std::max<std::size_t>(1, std::min(static_cast<std::size_t>(std::max(jobs, 1)), count)));
  if (used == 1) {
    worker(0);
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < used; ++t) threads.emplace_back(worker, t);
    for (auto& t : threads) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace brio::learning
