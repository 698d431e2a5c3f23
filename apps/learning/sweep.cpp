#include "sweep.hpp"

#include "labyrinth_environment.hpp"
#include "parameters.hpp"
#include "usage_error.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace brio::learning {

SweepPlan plan_sweep(const std::string& param, const std::vector<std::string>& values, int runs, std::uint64_t seed,
                     const RunSpec& base, const BoardMechanism& mechanism) {
  if (!find_parameter(param)) {
    throw app::UsageError("unknown parameter '" + param + "' (known: " + parameter_names() + ")");
  }
  SweepPlan plan{param, values, runs, seed, {}, {}, mechanism};
  for (const std::string& v : values) {
    RunSpec s = base;
    apply_parameter(s, param, v);
    if (!plan.mazes.count(s.maze)) plan.mazes.emplace(s.maze, load_maze_by_name(s.maze));
    plan.specs.push_back(s);
  }
  for (const RunSpec& s : plan.specs) require_area(plan.mazes.at(s.maze), s.task.area);
  // a value may be fine alone and clash with the rest of the task (a period that is no whole number of steps)
  for (std::size_t i = 0; i < plan.specs.size(); ++i) {
    try {
      const LearningTask probe(make_run_model(plan.mazes.at(plan.specs[i].maze), mechanism, plan.specs[i]),
                               plan.specs[i].task);
    } catch (const brio::Error& e) {
      throw app::UsageError(param + "=" + values[i] + ": " + e.what());
    }
  }
  return plan;
}

unsigned sweep_threads(unsigned jobs, std::size_t cells) {
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n = jobs > 0 ? jobs : hardware;
  return static_cast<unsigned>(std::min<std::size_t>(n, cells));
}

std::vector<SweepCell> run_sweep(const SweepPlan& plan, unsigned jobs,
                                 const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<SweepCell> cells;
  for (std::size_t i = 0; i < plan.values.size(); ++i) {
    for (int r = 0; r < plan.runs; ++r)
      cells.push_back({plan.values[i], r, plan.seed + static_cast<std::uint64_t>(r), {}});
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex failure_mutex;
  std::string failure;
  bool unstable = false;  // the first failure was a run that diverged (exit 1), not bad input
  auto worker = [&] {
    for (std::size_t k = next++; k < cells.size(); k = next++) {
      try {
        RunSpec s = plan.specs[k / static_cast<std::size_t>(plan.runs)];
        s.seed = cells[k].seed;
        cells[k].result = run_training(plan.mazes.at(s.maze), plan.mechanism, s);
        cells[k].result.agent.reset();
        cells[k].result.rows.clear();
        cells[k].result.last_evaluation.clear();
      } catch (const std::exception& e) {
        std::lock_guard lock(failure_mutex);
        if (failure.empty()) {
          failure = plan.param + "=" + cells[k].value + ", seed " + std::to_string(cells[k].seed) + ": " + e.what();
          unstable = dynamic_cast<const app::InstabilityError*>(&e) != nullptr;
        }
      }
      ++done;
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < sweep_threads(jobs, cells.size()); ++t) threads.emplace_back(worker);
  while (done.load() < cells.size()) {
    if (progress) progress(done.load(), cells.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& t : threads) t.join();
  if (!failure.empty() && unstable) throw app::InstabilityError("sweep: a run failed: " + failure);
  if (!failure.empty()) throw brio::Error("sweep: a run failed: " + failure);
  return cells;
}

}  // namespace brio::learning
