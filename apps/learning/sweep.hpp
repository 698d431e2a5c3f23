#pragma once
// the sweep engine: seeded training runs for each value of one parameter, spread over threads; every run is a fixed
// (value, seed) pair, so results do not depend on the threads, the ranks or their timing

#include "training.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

struct SweepPlan {
  std::string param;                // a parameter of the table
  std::vector<std::string> values;  // its values, in order
  int runs = 20;                    // runs per value; run r uses seed + r
  std::uint64_t seed = 1;
  std::vector<RunSpec> specs;         // one per value: the base spec with the value applied
  std::map<std::string, Maze> mazes;  // every maze the specs name, loaded
  BoardMechanism mechanism;           // the URDF's
};

// one run's outcome (its agent and trial rows dropped)
struct SweepCell {
  std::string value;
  int run = 0;
  std::uint64_t seed = 0;
  RunResult result;
};

// checks every value, loads every maze and builds every task once before any run; throws InputError naming
// PARAM=VALUE for a value that is bad alone or clashes with the rest of the task
SweepPlan plan_sweep(const std::string& param, const std::vector<std::string>& values, int runs, std::uint64_t seed,
                     const RunSpec& base, const BoardMechanism& mechanism);

// cell k of the plan (value k / runs, run k % runs, its seed), its result still empty
SweepCell plan_cell(const SweepPlan& plan, std::size_t k);

// the plan's cells in value-major order (cell k is value k / runs, run k % runs), their results still empty
std::vector<SweepCell> plan_cells(const SweepPlan& plan);

// runs cell k of the plan (its agent, trial rows and last evaluation dropped); throws what the training throws
RunResult run_cell(const SweepPlan& plan, std::size_t k);

// the first run that failed, as the sweep reports it
struct RunFailure {
  std::string message;    // PARAM=VALUE, seed S: what went wrong
  bool unstable = false;  // a run that diverged (exit 1), not bad input
};

// the failure of cell k's run by e: PARAM=VALUE, seed S: what e says, unstable when e is an InstabilityError
RunFailure run_failure(const SweepPlan& plan, std::size_t k, const std::exception& e);

// throws the failure as InstabilityError or brio::Error, "sweep: a run failed: ..."
[[noreturn]] void throw_run_failure(const RunFailure& failure);

// called on the calling thread once cell k holds its result, in the order runs finish
using CellDone = std::function<void(std::size_t k)>;
// called on the calling thread about ten times a second with the runs of todo done and todo's size
using SweepProgress = std::function<void(std::size_t, std::size_t)>;

// runs the cells listed in todo on jobs threads (0: all cores), storing each result in cells; once a run fails no
// further run starts; returns the first failure, if any
std::optional<RunFailure> run_cells(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                    const std::vector<std::size_t>& todo, unsigned jobs, const CellDone& done = {},
                                    const SweepProgress& progress = {});

// runs every cell of the plan on jobs threads; throws brio::Error (InstabilityError for a divergent run) when a run
// failed
std::vector<SweepCell> run_sweep(const SweepPlan& plan, unsigned jobs, const SweepProgress& progress = {});

// the number of threads run_cells uses for jobs (0: all cores) and cells
unsigned sweep_threads(unsigned jobs, std::size_t cells);

}  // namespace brio::learning
