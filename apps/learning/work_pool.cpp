#include "work_pool.hpp"

#include <algorithm>
#include <atomic>

namespace brio::learning {

WorkPool::WorkPool(int threads) {
  for (int t = 0; t < std::max(1, threads); ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkPool::~WorkPool() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkPool::submit(Task task) {
  {
    std::lock_guard lock(mutex_);
    if (failure_) return;
    queue_.push_back(std::move(task));
  }
  wake_.notify_one();
}

void WorkPool::wait() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return idle(); });
  rethrow_failure();
}

bool WorkPool::wait_for(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!done_.wait_for(lock, timeout, [this] { return idle(); })) return false;
  rethrow_failure();
  return true;
}

void WorkPool::rethrow_failure() {
  if (!failure_) return;
  std::exception_ptr failure = failure_;
  failure_ = nullptr;
  std::rethrow_exception(failure);
}

void WorkPool::work(int worker) {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return closed_ || !queue_.empty(); });
    if (queue_.empty()) return;
    Task task = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    std::exception_ptr failed;
    try {
      task(worker);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    --running_;
    if (failed && !failure_) {
      // the first failure stops the work not yet started
      failure_ = failed;
      queue_.clear();
    }
    if (idle()) done_.notify_all();
  }
}

int threads_for(int jobs) noexcept {
  return jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work) {
  std::atomic<std::size_t> next{0};
  auto items = [&](int thread) {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i, thread);
      } catch (...) {
        next = count;
        throw;
      }
    }
  };
  const int used =
      static_cast<int>(std::max<std::size_t>(1, std::min(static_cast<std::size_t>(std::max(jobs, 1)), count)));
  if (used == 1) {
    items(0);
    return;
  }
  WorkPool pool(used);
  for (int t = 0; t < used; ++t) pool.submit(items);
  pool.wait();
}

}  // namespace brio::learning
