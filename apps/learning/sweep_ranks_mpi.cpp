// SweepRanks over MPI: rank 0 keeps the queue of runs and answers each free thread of any rank with the next one;
// only the calling (main) thread of each rank talks MPI
#include "sweep_ranks.hpp"

#include "sweep_records.hpp"
#include "work_pool.hpp"

#include <brio/error.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mpi.h>
#include <mutex>
#include <thread>

namespace brio::learning {
namespace {

enum Tag : int {
  tag_hello = 1,   // a rank's thread count: that many requests for a run
  tag_result = 2,  // a finished run (or its failure): also a request for the next
  tag_assign = 3,  // rank 0's answer: a cell index, or -1 for "no more"
};

// how results travel: the records row with every field (the stable measure and the curve always included)
SweepIdentity transfer_identity(const SweepPlan& plan) {
  long long cap = 1;
  for (const RunSpec& s : plan.specs) cap = std::max(cap, s.max_trials);
  nlohmann::json j;
  j["param"] = plan.param;
  j["values"] = plan.values;
  j["runs"] = plan.runs;
  j["seed"] = plan.seed;
  j["trials"] = cap;
  j["measure"] = "stable";
  j["curves"] = true;
  return {j};
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

// one rank's worker threads (a WorkPool): cells go in, finished runs come out
class LocalPool {
public:
  struct Finished {
    std::size_t cell = 0;
    std::optional<RunResult> result;  // empty when the run failed
    RunFailure failure;
  };

  LocalPool(const SweepPlan& plan, unsigned threads) : plan_(plan), pool_(static_cast<int>(threads)) {}
  void give(std::size_t cell) {
    pool_.submit([this, cell](int) { run(cell); });
  }
  std::vector<Finished> take() {
    std::lock_guard lock(mutex_);
    std::vector<Finished> out;
    out.swap(outbox_);
    return out;
  }
  // blocks until at least one run has finished, then takes them all
  std::vector<Finished> wait_and_take() {
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [this] { return !outbox_.empty(); });
    std::vector<Finished> out;
    out.swap(outbox_);
    return out;
  }

private:
  void run(std::size_t k) {
    Finished f;
    f.cell = k;
    try {
      f.result = run_cell(plan_, k);
    } catch (const std::exception& e) {
      f.failure = run_failure(plan_, k, e);
    }
    {
      std::lock_guard lock(mutex_);
      outbox_.push_back(std::move(f));
    }
    finished_.notify_one();
  }

  const SweepPlan& plan_;
  std::mutex mutex_;
  std::condition_variable finished_;
  std::vector<Finished> outbox_;
  WorkPool pool_;  // last: its threads end before the members they use
};

// rank 0's wait between looks at its threads and its messages: short against any run (seconds)
void pause_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

// a rank other than 0: asks for runs for its threads, runs them, sends each result back, until told "no more"; it
// sleeps while its threads run (no polling), and rank 0 answers each request at once
void serve_as_worker(const SweepPlan& plan, unsigned jobs) {
  const SweepIdentity id = transfer_identity(plan);
  const auto threads = static_cast<unsigned>(threads_for(static_cast<int>(jobs)));
  LocalPool pool(plan, threads);
  const int hello = static_cast<int>(threads);
  MPI_Send(&hello, 1, MPI_INT, 0, tag_hello, MPI_COMM_WORLD);
  unsigned running = 0;  // each thread's request is answered by a run or "no more": running ends at 0
  const auto receive_assignment = [&] {
    long long k = -1;
    MPI_Recv(&k, 1, MPI_LONG_LONG, 0, tag_assign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k >= 0) {
      ++running;
      pool.give(static_cast<std::size_t>(k));
    }
  };
  for (unsigned t = 0; t < threads; ++t) receive_assignment();
  while (running > 0) {
    for (LocalPool::Finished& f : pool.wait_and_take()) {
      --running;
      std::string message;
      if (f.result) {
        SweepCell cell = plan_cell(plan, f.cell);
        cell.result = std::move(*f.result);
        message = "ok " + std::to_string(f.cell) + "\n" + record_row(id, cell);
      } else {
        message = "fail " + std::to_string(f.cell) + " " + (f.failure.unstable ? "1" : "0") + "\n" + f.failure.message;
      }
      send_text(message, 0, tag_result);
      receive_assignment();
    }
  }
}

// rank 0: hands out the runs of todo to its own threads and to every other rank's, gathers the results
std::optional<RunFailure> serve_as_root(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                        const std::vector<std::size_t>& todo, unsigned jobs, int ranks,
                                        const CellDone& done, const SweepProgress& progress) {
  const SweepIdentity id = transfer_identity(plan);
  std::deque<std::size_t> queue(todo.begin(), todo.end());
  const unsigned threads = sweep_threads(jobs, todo.size());
  LocalPool pool(plan, threads);
  unsigned local_running = 0;
  int hellos = 0;
  long long remote_slots = 0;  // requests of other ranks not yet answered with "no more"
  std::size_t finished = 0;
  std::optional<RunFailure> failure;
  const auto next_cell = [&]() -> long long {
    if (failure || queue.empty()) return -1;
    const std::size_t k = queue.front();
    queue.pop_front();
    return static_cast<long long>(k);
  };
  const auto answer = [&](int rank) {
    const long long k = next_cell();
    if (k < 0) --remote_slots;
    MPI_Send(&k, 1, MPI_LONG_LONG, rank, tag_assign, MPI_COMM_WORLD);
  };
  const auto finish = [&](std::size_t k) {
    ++finished;
    if (done) done(k);
  };
  for (;;) {
    bool idle = true;
    for (LocalPool::Finished& f : pool.take()) {
      idle = false;
      --local_running;
      if (f.result) {
        cells[f.cell].result = std::move(*f.result);
        finish(f.cell);
      } else if (!failure) {
        failure = f.failure;
      }
    }
    while (local_running < threads && !failure && !queue.empty()) {
      pool.give(static_cast<std::size_t>(next_cell()));
      ++local_running;
    }
    int flag = 0;
    MPI_Status status;
    while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), flag) {
      idle = false;
      if (status.MPI_TAG == tag_hello) {
        int slots = 0;
        MPI_Recv(&slots, 1, MPI_INT, status.MPI_SOURCE, tag_hello, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++hellos;
        remote_slots += slots;
        for (int s = 0; s < slots; ++s) answer(status.MPI_SOURCE);
        continue;
      }
      const std::string message = receive_text(status);
      const std::size_t newline = message.find('\n');
      const std::string head = message.substr(0, newline);
      if (head.rfind("ok ", 0) == 0) {
        const std::size_t k = std::stoull(head.substr(3));
        RecordedRun r = parse_record_row(id, message.substr(newline + 1, message.size() - newline - 2),
                                         "rank " + std::to_string(status.MPI_SOURCE), 0);
        if (r.cell != k) throw brio::Error("sweep: rank " + std::to_string(status.MPI_SOURCE) + " sent a wrong run");
        cells[k].result = std::move(r.result.result);
        finish(k);
      } else if (!failure) {
        failure = RunFailure{message.substr(newline + 1), head.size() > 2 && head.back() == '1'};
      }
      answer(status.MPI_SOURCE);
    }
    if (progress) progress(finished, todo.size());
    if (hellos == ranks - 1 && remote_slots == 0 && local_running == 0 && (failure || queue.empty())) break;
    if (idle) pause_briefly();
  }
  return failure;
}

}  // namespace

bool built_with_mpi() { return true; }

SweepRanks::SweepRanks() {
  if (!launched_as_mpi_ranks()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw brio::Error("MPI: cannot join the job (MPI_Init_thread failed)");
  }
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

SweepRanks::~SweepRanks() {
  if (joined_) MPI_Finalize();
}

bool SweepRanks::all(bool ok) const {
  if (size_ == 1) return ok;
  int mine = ok ? 1 : 0, every = 0;
  MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return every != 0;
}

std::string SweepRanks::broadcast(const std::string& text) const {
  if (size_ == 1) return text;
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::string out = root() ? text : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

int SweepRanks::broadcast(int value) const {
  if (size_ == 1) return value;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

std::optional<RunFailure> SweepRanks::run_cells(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                                const std::vector<std::size_t>& todo, unsigned jobs,
                                                const CellDone& done, const SweepProgress& progress) const {
  if (size_ == 1) return learning::run_cells(plan, cells, todo, jobs, done, progress);
  if (!root()) {
    serve_as_worker(plan, jobs);
    return std::nullopt;
  }
  return serve_as_root(plan, cells, todo, jobs, size_, done, progress);
}

void SweepRanks::barrier() const {
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void SweepRanks::abort(int code) const {
  if (joined_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace brio::learning
