#include "committee_stages.hpp"

#include "work_pool.hpp"

#include <algorithm>
#include <deque>
#include <optional>
#include <stdexcept>

namespace brio::learning {
namespace {

// one run of the first training: a seed of an area, with its hand-overs tested or not
struct Job {
  int area;
  bool tested;
  int seed;
};

// the first training with hand-over checks. Every area trains with the test of its hand-overs by the next area's
// policy, and the tested run is kept if it passed its last evaluation, else the area's untested run. Area k's
// tested runs need area k + 1's kept QCON, so they form a chain from the last area to the first and go first; the
// untested runs are needed only for the last area, for an area whose successor is not tested, and for a tested run
// that failed, and they fill the cores meanwhile, nearest the chain first. The results are those of the areas one
// after another, whatever the order the runs end in. Not thread-safe: the caller holds a lock around every call.
class ChainedTraining {
public:
  explicit ChainedTraining(AreaTrainer& trainer)
      : t_(trainer),
        n_(trainer.areas()),
        seeds_(trainer.options().area_seeds),
        results_(count()),
        handed_(count()),
        plain_runs_(count(), std::vector<RunResult>(static_cast<std::size_t>(seeds_))),
        tested_runs_(plain_runs_),
        tested_specs_(count()),
        plain_left_(count(), seeds_),
        tested_left_(count(), -1),
        plain_needed_(count(), false),
        kept_(count(), false),
        tested_pick_(count()) {
    tested_left_[count() - 1] = 0;
    tested_specs_[count() - 1] = t_.area_spec(n_ - 1, 0, handed_);
    for (int k = n_ - 1; k >= 0; --k) {
      for (int j = 0; j < seeds_; ++j) spare_.push_back({k, false, j});
    }
    settle(n_ - 1);
  }

  bool finished() const noexcept { return finished_ == n_; }
  // the next run to start, needed ones first; none while every run left waits for one that is running
  std::optional<Job> take() {
    std::deque<Job>& from = needed_.empty() ? spare_ : needed_;
    if (from.empty()) return std::nullopt;
    const Job job = from.front();
    from.pop_front();
    return job;
  }
  RunSpec spec_of(const Job& job) const {
    return job.tested ? tested_specs_[static_cast<std::size_t>(job.area)] : t_.area_spec(job.area, 0, handed_);
  }
  // a run that ended: stored, and the areas it completes kept
  void finish(const Job& job, RunResult r) {
    const auto a = static_cast<std::size_t>(job.area);
    (job.tested ? tested_runs_ : plain_runs_)[a][static_cast<std::size_t>(job.seed)] = std::move(r);
    --(job.tested ? tested_left_ : plain_left_)[a];
    settle(job.area);
  }
  std::vector<RunResult> results() { return std::move(results_); }

private:
  std::size_t count() const noexcept { return static_cast<std::size_t>(n_); }

  // area k's untested runs not yet started move to the needed ones
  void need_plain(int k) {
    if (plain_needed_[static_cast<std::size_t>(k)]) return;
    plain_needed_[static_cast<std::size_t>(k)] = true;
    const auto moved =
        std::stable_partition(spare_.begin(), spare_.end(), [k](const Job& job) { return job.area != k; });
    needed_.insert(needed_.begin(), moved, spare_.end());
    spare_.erase(moved, spare_.end());
  }

  // whether area a's kept run is known (then in results_); asks for its untested runs when they are needed
  bool choose(int k) {
    const auto a = static_cast<std::size_t>(k);
    if (tested_specs_[a].handover_check && !plain_needed_[a]) {
      if (!tested_pick_[a]) tested_pick_[a] = t_.pick(tested_runs_[a]);
      if (agent_passes(tested_specs_[a], *tested_pick_[a])) {
        results_[a] = std::move(*tested_pick_[a]);
        return true;
      }
    }
    need_plain(k);
    if (plain_left_[a] != 0) return false;
    results_[a] = t_.pick(plain_runs_[a]);
    return true;
  }

  // area k is kept once the runs it needs are in, and then area k - 1's tested runs can start
  void settle(int k) {
    for (; k >= 0; --k) {
      const auto a = static_cast<std::size_t>(k);
      if (kept_[a] || tested_left_[a] != 0 || !choose(k)) return;
      // the untested runs of a kept tested area are not needed: those not started are dropped
      std::erase_if(spare_, [k](const Job& job) { return job.area == k; });
      kept_[a] = true;
      ++finished_;
      if (k == 0) return;
      tested_specs_[a - 1] = t_.with_check(t_.area_spec(k - 1, 0, handed_), results_);
      if (tested_specs_[a - 1].handover_check) {
        tested_left_[a - 1] = seeds_;
        for (int j = seeds_ - 1; j >= 0; --j) needed_.push_front({k - 1, true, j});
        return;
      }
      tested_left_[a - 1] = 0;
    }
  }

  AreaTrainer& t_;
  int n_, seeds_;
  std::vector<RunResult> results_;
  std::vector<std::vector<TaskStart>> handed_;  // none yet: the first training has played nothing
  std::vector<std::vector<RunResult>> plain_runs_, tested_runs_;
  std::vector<RunSpec> tested_specs_;
  // runs still to come per area; for the tested ones -1 while it is not known whether the area is tested
  std::vector<int> plain_left_, tested_left_;
  // whether an area's untested runs are known to be needed, and whether it is kept; its tested runs' pick
  std::vector<bool> plain_needed_, kept_;
  std::vector<std::optional<RunResult>> tested_pick_;
  // runs known to be needed, and untested runs that may be
  std::deque<Job> needed_, spare_;
  int finished_ = 0;
};

// the chained first training on the work pool: a run is started whenever a thread is free and one is ready
std::vector<RunResult> chained_first_training(AreaTrainer& trainer) {
  ChainedTraining chain(trainer);
  const int jobs = std::max(1, trainer.options().jobs);
  std::mutex mutex;
  int running = 0;
  std::function<void()> dispatch;
  // declared after what its tasks use, so that it ends (waiting for them) first
  WorkPool pool(jobs);
  // with the lock held: fills the free threads
  dispatch = [&] {
    while (running < jobs && !chain.finished()) {
      const std::optional<Job> job = chain.take();
      if (!job) break;
      ++running;
      pool.submit([&, job = *job, spec = chain.spec_of(*job)](int) {
        RunResult r = trainer.train_seed(spec, job.seed);
        std::lock_guard<std::mutex> lock(mutex);
        chain.finish(job, std::move(r));
        --running;
        dispatch();
      });
    }
    if (running == 0 && !chain.finished()) throw std::logic_error("first training: no run can start");
  };
  {
    std::lock_guard<std::mutex> lock(mutex);
    dispatch();
  }
  pool.wait();
  return chain.results();
}

}  // namespace

std::vector<RunResult> first_training(AreaTrainer& trainer) {
  if (trainer.options().check_handovers) return chained_first_training(trainer);
  const std::vector<std::vector<TaskStart>> handed(static_cast<std::size_t>(trainer.areas()));
  std::vector<RunSpec> specs;
  for (int k = 0; k < trainer.areas(); ++k) specs.push_back(trainer.area_spec(k, 0, handed));
  return trainer.train_all(specs);
}

}  // namespace brio::learning
