// SweepRanks for a brio built without MPI: always this process alone
#include "sweep_ranks.hpp"

#include "learning_errors.hpp"

#include <cstdlib>

namespace brio::learning {

bool built_with_mpi() { return false; }

SweepRanks::SweepRanks() {
  if (launched_as_mpi_ranks()) {
    throw InputError("ranks",
                     "started as one of several MPI ranks, but this brio was built without MPI: every rank would run "
                     "the whole sweep and write the same files; install libopenmpi-dev and rebuild (docs/cluster.md)");
  }
}

SweepRanks::~SweepRanks() = default;

bool SweepRanks::all(bool ok) const { return ok; }

std::string SweepRanks::broadcast(const std::string& text) const { return text; }

int SweepRanks::broadcast(int value) const { return value; }

std::optional<RunFailure> SweepRanks::run_cells(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                                const std::vector<std::size_t>& todo, unsigned jobs,
                                                const CellDone& done, const SweepProgress& progress) const {
  return learning::run_cells(plan, cells, todo, jobs, done, progress);
}

void SweepRanks::barrier() const {}

void SweepRanks::abort(int code) const { std::exit(code); }

}  // namespace brio::learning
