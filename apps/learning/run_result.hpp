#pragma once
// what one training run produced: its trial log, its learning curve, its measures and counters, and its agent
// (training.hpp runs it; run_checkpoint.hpp keeps it in checkpoints)

#include <brio/learning_task.hpp>
#include <qcon/episode.hpp>
#include <qcon/qcon_agent.hpp>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace brio::learning {

// one row of the per-trial log
struct TrialRow {
  long long trial = 0;          // 1-based
  int steps = 0;                // actions taken
  TaskEnd end = TaskEnd::none;  // none when cut off at max_steps
  double total_reward = 0.0;
  double temperature = 0.0;
  int evaluation = -1;  // the greedy evaluation after this trial: plays that succeeded (with the first-pass measure,
                        // before the first that did not), -1 when none ran
};

// one greedy evaluation of a run: how its plays ended (success: lasted the trial, or reached the subgoal in an area)
struct CurvePoint {
  long long trial = 0;              // learning trials before it
  int starts = 0;                   // plays
  int hole_plays = 0;               // plays that ended in a hole
  double hole_mean_steps = 0.0;     // their mean steps (0 when none)
  int success_plays = 0;            // plays that succeeded
  double success_mean_steps = 0.0;  // their mean steps
  int other_plays = 0;              // plays that ended otherwise (an area play cut off, left the area or the board)
  double other_mean_steps = 0.0;    // their mean steps
};

// the whole of a run
struct RunResult {
  std::uint64_t seed = 0;           // the run's seed (spec.seed)
  long long first_full_trial = -1;  // the first training trial that succeeded (1-based), -1 if none
  long long greedy_learned = -1;    // first pass: trials after which the greedy policy succeeded from every start
  long long stable_learned = -1;    // stable: the learnt trial of docs/learning.md, -1 if not met
  long long trials = 0;             // trials run (the trial it diverged in, for a diverged run)
  long long diverged_trial = -1;    // spec.divergence_is_outcome: the trial whose update went non-finite, -1 if none
  long long diverged_updates = -1;  // and the learner's updates by then, replays included
  long long actions = 0;            // actions taken in training and evaluation
  long long physics_steps = 0;      // physics steps taken
  unsigned long long solver_warnings = 0;  // ODE solver messages during the run (it recovers from them)
  std::vector<TrialRow> rows;
  std::vector<qcon::TrialInfo> last_evaluation;  // the plays of the last greedy evaluation, in start order
  std::vector<CurvePoint> curve;                 // every greedy evaluation, in order
  std::vector<long long> restarts;               // spec.restart_after: the trials after which the run began again
  std::optional<qcon::QconAgent> agent;          // the run's agent (spec.keep_candidates: the best candidate)
  long long kept_after = -1;  // keep=best: the trials after which the kept agent was taken (-1: keep=last)
  int kept_successes = -1;    // keep=best: its successes in spec.keep_starts fresh greedy plays (-1: keep=last)
  int seed_successes = -1;  // --area-seeds: its successes in area_seed_starts fresh plays, the most of the area's seeds
  std::vector<std::pair<std::uint64_t, int>> seed_candidates;  // --area-seeds: each seed tried and its successes
};

}  // namespace brio::learning
