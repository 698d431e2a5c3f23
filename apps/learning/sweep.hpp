#pragma once
// the sweep engine: seeded training runs for each value of one parameter, spread over threads; every run is a fixed
// (value, seed) pair, so results do not depend on the threads or their timing

#include "training.hpp"

#include <cstdint>
#include <functional>
#include <map>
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

// checks every value, loads every maze and builds every task once before any run; throws UsageError naming
// PARAM=VALUE for a value that is bad alone or clashes with the rest of the task
SweepPlan plan_sweep(const std::string& param, const std::vector<std::string>& values, int runs, std::uint64_t seed,
                     const RunSpec& base, const BoardMechanism& mechanism);

// runs every cell of the plan on jobs threads (0: all cores), in value-major order; progress(done, total) is called
// from the calling thread about ten times a second; throws brio::Error when a run failed
std::vector<SweepCell> run_sweep(const SweepPlan& plan, unsigned jobs,
                                 const std::function<void(std::size_t, std::size_t)>& progress = {});

// the number of threads run_sweep uses for jobs (0: all cores) and cells
unsigned sweep_threads(unsigned jobs, std::size_t cells);

}  // namespace brio::learning
