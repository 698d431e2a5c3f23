#pragma once
// the project's one thread pool: a fixed set of worker threads that run tasks in the order they are submitted;
// every parallel job (areas and their seeds, whole-board episodes, sweep runs, an MPI rank's threads) runs on one

#include <chrono>
#include <cstddef>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace brio::learning {

class WorkPool {
public:
  // a piece of work; worker is the index (0 to threads - 1) of the thread that runs it, for state kept per thread
  using Task = std::function<void(int worker)>;

  // starts threads workers (at least one)
  explicit WorkPool(int threads);
  // drops the tasks not started, waits for the running ones
  ~WorkPool();
  WorkPool(const WorkPool&) = delete;
  WorkPool& operator=(const WorkPool&) = delete;

  // queues task behind those submitted before; once a task has thrown, new tasks are dropped
  void submit(Task task);
  // blocks until every submitted task has finished, then rethrows the first exception a task threw (the tasks not
  // started by then were dropped); the pool takes new tasks afterwards
  void wait();
  // as wait(), but returns false when tasks are still queued or running after timeout
  bool wait_for(std::chrono::milliseconds timeout);

private:
  void work(int worker);
  bool idle() const noexcept { return queue_.empty() && running_ == 0; }
  void rethrow_failure();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::deque<Task> queue_;
  int running_ = 0;
  bool closed_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> workers_;
};

// the number of threads a job asks for: jobs when positive, else every core
int threads_for(int jobs) noexcept;

// runs work(i, thread) for every i in [0, count) on up to jobs threads of a WorkPool (thread: 0 to the threads used
// - 1, for state a thread keeps between its items; one thread: the calling one), each i once, taken in order as
// threads come free; the first exception stops the items not yet taken and is rethrown once every thread has
// finished
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t i, int thread)>& work);

}  // namespace brio::learning
