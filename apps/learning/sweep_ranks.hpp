#pragma once
// the processes one sweep runs on: this one alone, or every rank of an MPI job (mpirun, mpiexec, srun), rank 0
// handing out runs as threads become free and gathering every result (docs/cluster.md)

#include "sweep.hpp"

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

// whether this process was started by an MPI launcher as one of several ranks: Open MPI's mpirun, MPICH's or
// Slurm's PMI, or srun with PMIx say so in the environment
inline bool launched_as_mpi_ranks() {
  const auto more_than_one = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && std::atol(v) > 1;
  };
  return more_than_one("OMPI_COMM_WORLD_SIZE") || more_than_one("PMI_SIZE") ||
         (std::getenv("PMIX_RANK") != nullptr && more_than_one("SLURM_NTASKS"));
}

// whether this brio was built with MPI
bool built_with_mpi();

class SweepRanks {
public:
  // joins the MPI job when launched as one of several ranks; throws InputError when launched so by a brio built
  // without MPI (each rank would run the whole sweep and write the same files)
  SweepRanks();
  ~SweepRanks();
  SweepRanks(const SweepRanks&) = delete;
  SweepRanks& operator=(const SweepRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // true on every rank when ok is true on every rank (a collective: every rank must call it)
  bool all(bool ok) const;
  // rank 0's text, on every rank (a collective)
  std::string broadcast(const std::string& text) const;
  // rank 0's number, on every rank (a collective)
  int broadcast(int value) const;

  // runs the cells of todo over every rank, each on jobs threads (0: all its cores): rank 0 hands out one cell at a
  // time to whichever thread of whichever rank is free, and every result lands in rank 0's cells, where done and
  // progress are called; once a run fails no further run starts; returns the first failure on rank 0 (nullopt on
  // the others); a collective
  std::optional<RunFailure> run_cells(const SweepPlan& plan, std::vector<SweepCell>& cells,
                                      const std::vector<std::size_t>& todo, unsigned jobs, const CellDone& done,
                                      const SweepProgress& progress) const;

  // waits until every rank has come here (a collective)
  void barrier() const;
  // ends every rank of the job with code (after a failure that leaves others waiting)
  [[noreturn]] void abort(int code) const;

private:
  int rank_ = 0;
  int size_ = 1;
  bool joined_ = false;
};

}  // namespace brio::learning
