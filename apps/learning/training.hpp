#pragma once
// one seeded training run of a QCON on a labyrinth task with the "trials to learn" measures (brio train, brio
// sweep), and the task's baseline: a uniformly random policy

#include "labyrinth_environment.hpp"
#include "run_spec.hpp"

#include <brio/maze.hpp>
#include <qcon/checkpoint_file.hpp>
#include <qcon/episode.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

// one row of the per-trial log
struct TrialRow {
  long long trial = 0;          // 1-based
  int steps = 0;                // actions taken
  TaskEnd end = TaskEnd::none;  // none when cut off at max_steps
  double total_reward = 0.0;
  double temperature = 0.0;
  int evaluation = -1;  // greedy plays that lasted max_steps before the first that did not, -1 when none ran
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

struct RunResult {
  std::uint64_t seed = 0;           // the run's seed (spec.seed)
  long long first_full_trial = -1;  // the first training trial that succeeded (1-based), -1 if none
  long long greedy_learned = -1;    // first pass: trials after which the greedy policy succeeded from every start
  long long stable_learned = -1;    // stable: the learnt trial of docs/learning.md, -1 if not met
  long long trials = 0;             // trials run
  long long actions = 0;            // actions taken in training and evaluation
  long long physics_steps = 0;      // physics steps taken
  unsigned long long solver_warnings = 0;  // ODE solver messages during the run (it recovers from them)
  std::vector<TrialRow> rows;
  std::vector<qcon::TrialInfo> last_evaluation;  // the plays of the last greedy evaluation, in start order
  std::vector<CurvePoint> curve;                 // every greedy evaluation, in order
  std::optional<qcon::QconAgent> agent;          // the run's agent (spec.keep_candidates: the best candidate)
  long long kept_after = -1;  // keep=best: the trials after which the kept agent was taken (-1: keep=last)
  int kept_successes = -1;    // keep=best: its successes in spec.keep_starts fresh greedy plays (-1: keep=last)
  int seed_successes = -1;  // --area-seeds: its successes in area_seed_starts fresh plays, the most of the area's seeds
  std::vector<std::pair<std::uint64_t, int>> seed_candidates;  // --area-seeds: each seed tried and its successes
};

// where a run saves its complete state, how often, and the checkpoint it continues from
struct RunCheckpoints {
  std::string path;                                  // empty: no checkpoints
  int every = 50;                                    // trials between checkpoints
  qcon::AgentMetadata identity;                      // checkpoint_identity of the run, stored with each
  const qcon::TrainingCheckpoint* resume = nullptr;  // continue this checkpoint (its identity checked by the caller)
  std::string resume_path;                           // the file resume came from (for messages)
};

// runs one training; progress(trial) is called after every trial
RunResult run_training(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress = {}, const RunCheckpoints& checkpoints = {});

// whether a play or trial of spec's task succeeded: it lasted max_steps (whole field) or reached the subgoal (area)
bool task_success(const RunSpec& spec, const qcon::TrialInfo& play);
// how many plays of result's last greedy evaluation succeeded under spec's task
int last_evaluation_successes(const RunSpec& spec, const RunResult& result);
// how many of starts greedy plays of agent in env (spec's evaluation task) succeed, the starts drawn from
// evaluation_seed(seed); it stops once it can no longer reach at_least (the count then falls short of it)
int fresh_successes(LabyrinthEnvironment& env, const RunSpec& spec, qcon::QconAgent& agent, int starts,
                    std::uint64_t seed, int at_least = 0);
// whether result's agent passes as the stable measure's evaluations do (stable_pass of evaluation_starts): its last
// evaluation, or with keep=best the same share of its keep_starts fresh plays
bool agent_passes(const RunSpec& spec, const RunResult& result);

// the per-trial CSV (columns in docs/learning.md)
std::string trial_log_csv(const RunResult& result);
// the learning curve CSV: one row per greedy evaluation (columns in docs/learning.md)
std::string curve_csv(const RunResult& result);

// a uniformly random policy on the task: how many of its trials last max_steps
struct RandomPolicyResult {
  int trials = 0;
  int survived = 0;
  double mean_steps = 0.0;
};
RandomPolicyResult random_policy(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                                 int trials);

}  // namespace brio::learning
