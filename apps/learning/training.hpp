#pragma once
// one seeded training run of a QCON on a labyrinth task with the "trials to learn" measures (brio train, brio
// sweep), and the task's baseline: a uniformly random policy

#include "run_spec.hpp"

#include <brio/maze.hpp>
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

struct RunResult {
  long long first_full_trial = -1;         // the first trial that lasted max_steps (1-based), -1 if none
  long long greedy_learned = -1;           // trials after which the greedy policy lasted max_steps from every start
  long long trials = 0;                    // trials run
  long long actions = 0;                   // actions taken in training and evaluation
  long long physics_steps = 0;             // physics steps taken
  unsigned long long solver_warnings = 0;  // ODE solver messages during the run (it recovers from them)
  std::vector<TrialRow> rows;
  std::vector<qcon::TrialInfo> last_evaluation;  // the plays of the last greedy evaluation, in start order
  std::optional<qcon::QconAgent> agent;
};

// runs one training; progress(trial) is called after every trial
RunResult run_training(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress = {});

// the per-trial CSV (columns in docs/learning.md)
std::string trial_log_csv(const RunResult& result);

// a uniformly random policy on the task: how many of its trials last max_steps
struct RandomPolicyResult {
  int trials = 0;
  int survived = 0;
  double mean_steps = 0.0;
};
RandomPolicyResult random_policy(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                                 int trials);

}  // namespace brio::learning
