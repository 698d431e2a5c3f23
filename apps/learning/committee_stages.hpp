#pragma once
// the stages of committee training (train_committee in committee_training.hpp): the first training of every area,
// the hand-over rounds, the polish rounds; each takes the committee so far and returns it with its play record

#include "board_play.hpp"
#include "committee_training.hpp"
#include "run_spec.hpp"
#include "training.hpp"

#include <brio/maze.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace brio::learning {

// what every stage shares: the board, the run's spec and options, the model, and the count of trials done for the
// progress bar; trains and plays areas, and is safe to call from several threads at once
class AreaTrainer {
public:
  AreaTrainer(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
              const CommitteeOptions& options, const std::function<void(long long, long long)>& progress);

  int areas() const noexcept { return areas_; }
  const CommitteeOptions& options() const noexcept { return options_; }

  // the spec area k trains with in round number: a fresh seed each round (so that one unlucky seed does not fail
  // an area every round), the states it was handed (handed[k]) among its starts
  RunSpec area_spec(int k, int number, const std::vector<std::vector<TaskStart>>& handed) const;
  // s with the test of its area's hand-overs by the next area's policy in areas, when hand-overs are checked and
  // that policy passed its last evaluation (a weak one would fail every area before it)
  RunSpec with_check(RunSpec s, const std::vector<RunResult>& areas) const;
  // one seed's run of base: candidate j of its seeds, judged on the area's fresh starts when there are several
  RunResult train_seed(const RunSpec& base, int j);
  // of one spec's seed runs (in seed order), run chosen, counting the work of all and listing every seed tried
  RunResult keep_run(std::vector<RunResult>& runs, std::size_t chosen) const;
  // of one spec's seed runs, the most successful on the area's fresh starts (the first on a tie)
  RunResult pick(std::vector<RunResult>& runs) const;
  // every spec's seed runs from scratch, options.jobs runs at a time, in spec then seed order
  std::vector<RunResult> train_candidates(const std::vector<RunSpec>& specs);
  // every spec trained from its seeds, the picked run of each in the order of the specs
  std::vector<RunResult> train_all(const std::vector<RunSpec>& specs);
  // handover_episodes whole-board episodes of the committee of areas' agents, from the start noise of play number
  std::vector<BoardEpisode> play(const std::vector<RunResult>& areas, std::uint64_t number) const;
  // the states every area took control in during episodes, appended to handed as starts for its next retraining
  void keep_handed(const std::vector<BoardEpisode>& episodes, std::vector<std::vector<TaskStart>>& handed) const;
  // the committee of agents (one per area, in area order), its regions over the whole field
  qcon::Committee committee_of(std::vector<qcon::QconAgent> agents) const;

private:
  const Maze& maze_;
  const BoardMechanism& mechanism_;
  const RunSpec& spec_;
  const CommitteeOptions& options_;
  const std::function<void(long long, long long)>& progress_;
  int areas_;
  ModelPtr model_;
  RunSpec whole_;        // the spec of the whole board (task.area = -1)
  long long total_ = 0;  // trials the progress bar runs to
  long long done_ = 0;   // trials done, guarded by mutex_
  std::mutex mutex_;
};

// the committee so far: every area's run, the starts each area was handed, how the committee played, and the
// rounds' record with the best committee kept
struct CommitteeSoFar {
  std::vector<RunResult> areas;
  std::vector<std::vector<TaskStart>> handed;
  BoardSummary play;                  // the latest play of the committee as it stands
  int from = 0;                       // the round whose committee areas holds
  std::vector<HandoverRound> rounds;  // every round's play, round 0 first
  std::vector<RunResult> best;        // the committee of the kept round
  BoardSummary best_play;             // and its play
  int kept_round = 0;
};

// wall seconds since the last call
class Lap {
public:
  double operator()();

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// stage 1: every area trained once from scratch, with its hand-overs tested by the next area's policy when the
// options ask for it (docs/learning.md, "Hand-over rounds"); the runs in area order
std::vector<RunResult> first_training(AreaTrainer& trainer);

// stages 2 and 3: up to handover_rounds hand-over rounds, then up to polish_rounds polish rounds, from the first
// training's committee; the committee returned holds the kept round's areas
CommitteeSoFar improve_by_rounds(AreaTrainer& trainer, std::vector<RunResult> first, Lap& lap);

}  // namespace brio::learning
