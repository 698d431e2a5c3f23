#include "sweep.hpp"

#include "labyrinth_environment.hpp"
#include "parameters.hpp"
#include "learning_errors.hpp"
#include "work_pool.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

namespace brio::learning {

SweepPlan plan_sweep(const std::string& param, const std::vector<std::string>& values, int runs, std::uint64_t seed,
                     const RunSpec& base, const BoardMechanism& mechanism) {
  if (!find_parameter(param)) {
    throw InputError("", "unknown parameter '" + param + "' (known: " + parameter_names() + ")");
  }
  SweepPlan plan{param, values, runs, seed, {}, {}, mechanism};
  for (const std::string& v : values) {
    RunSpec s = base;
    apply_parameter(s, param, v);
    if (!plan.mazes.count(s.maze)) plan.mazes.emplace(s.maze, load_maze_by_name(s.maze));
    plan.specs.push_back(s);
  }
  for (RunSpec& s : plan.specs) {
    require_area(plan.mazes.at(s.maze), s.task.area);
    resolve_inputs(s, plan.mazes.at(s.maze), false);
  }
  // a value may be fine alone and clash with the rest of the task (a period that is no whole number of steps)
  for (std::size_t i = 0; i < plan.specs.size(); ++i) {
    try {
      const LearningTask probe(make_run_model(plan.mazes.at(plan.specs[i].maze), mechanism, plan.specs[i]),
                               plan.specs[i].task);
    } catch (const brio::Error& e) {
      throw InputError(param + "=" + values[i], e.what());
    }
  }
  return plan;
}

unsigned sweep_threads(unsigned jobs, std::size_t cells) {
  const auto n = static_cast<unsigned>(threads_for(static_cast<int>(jobs)));
  return static_cast<unsigned>(std::min<std::size_t>(n, cells));
}

SweepCell plan_cell(const SweepPlan& plan, std::size_t k) {
  const std::size_t runs = static_cast<std::size_t>(plan.runs);
  return {plan.values[k / runs], static_cast<int>(k % runs), plan.seed + k % runs, {}};
}

std::vector<SweepCell> plan_cells(const SweepPlan& plan) {
  std::vector<SweepCell> cells;
  for (std::size_t k = 0; k < plan.values.size() * static_cast<std::size_t>(plan.runs); ++k)
    cells.push_back(plan_cell(plan, k));
  return cells;
}

RunResult run_cell(const SweepPlan& plan, std::size_t k) {
  RunSpec s = plan.specs[k / static_cast<std::size_t>(plan.runs)];
  s.seed = plan.seed + k % static_cast<std::size_t>(plan.runs);
  RunResult result = run_training(plan.mazes.at(s.maze), plan.mechanism, s);
  result.agent.reset();
  result.rows.clear();
  result.last_evaluation.clear();
  return result;
}

RunFailure run_failure(const SweepPlan& plan, std::size_t k, const std::exception& e) {
  const SweepCell cell = plan_cell(plan, k);
  return {plan.param + "=" + cell.value + ", seed " + std::to_string(cell.seed) + ": " + e.what(),
          dynamic_cast<const InstabilityError*>(&e) != nullptr};
}

void throw_run_failure(const RunFailure& failure) {
  if (failure.unstable) throw InstabilityError("sweep: a run failed: " + failure.message);
  throw brio::Error("sweep: a run failed: " + failure.message);
}

std::optional<RunFailure> run_cells(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                    const std::vector<std::size_t>& todo, unsigned jobs, const CellDone& done,
                                    const SweepProgress& progress) {
  std::mutex mutex;  // guards finished and failure
  std::vector<std::size_t> finished;
  std::size_t finished_count = 0;
  std::optional<RunFailure> failure;
  std::atomic<bool> stop{false};
  WorkPool pool(static_cast<int>(sweep_threads(jobs, todo.size())));
  for (const std::size_t k : todo) {
    pool.submit([&, k](int) {
      if (stop) return;
      std::optional<RunFailure> failed;
      try {
        cells[k].result = run_cell(plan, k);
      } catch (const std::exception& e) {
        failed = run_failure(plan, k, e);
      }
      std::lock_guard lock(mutex);
      if (failed && !failure) failure = failed;
      if (failed) stop = true;
      if (!failed) finished.push_back(k);
    });
  }
  // the calling thread reports finished runs and progress until every run has ended
  for (;;) {
    const bool last = pool.wait_for(std::chrono::milliseconds(0));
    std::vector<std::size_t> ready;
    {
      std::lock_guard lock(mutex);
      ready.swap(finished);
    }
    for (std::size_t k : ready) {
      ++finished_count;
      if (done) done(k);
    }
    if (progress) progress(finished_count, todo.size());
    if (last) break;
    pool.wait_for(std::chrono::milliseconds(ready.empty() ? 100 : 1));
  }
  return failure;
}

std::vector<SweepCell> run_sweep(const SweepPlan& plan, unsigned jobs, const SweepProgress& progress) {
  std::vector<SweepCell> cells = plan_cells(plan);
  std::vector<std::size_t> todo(cells.size());
  for (std::size_t k = 0; k < todo.size(); ++k) todo[k] = k;
  if (const auto failure = run_cells(plan, cells, todo, jobs, {}, progress)) throw_run_failure(*failure);
  return cells;
}

}  // namespace brio::learning
