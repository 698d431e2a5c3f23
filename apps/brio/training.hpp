#pragma once
// one seeded training run of a QCON on a labyrinth task, with the "trials to learn" measures; shared by
// brio train and brio sweep

#include <brio/board_mechanism.hpp>
#include <brio/learning_task.hpp>
#include <brio/maze.hpp>
#include <qcon/qcon_agent.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brio::cli {

// everything one run needs
struct RunSpec {
  std::string maze = "two-holes";  // file or built-in name
  TaskConfig task{};
  qcon::QconConfig agent{};
  PhysicsParams physics{};
  double servo_rate = 0.0;      // servo rate (rad/s) for both joints; 0: the URDF's velocity limits
  long long max_trials = 1000;  // trial cap
  int max_steps = 600;          // actions per trial before it is cut off (the thesis: 600)
  int evaluate_every = 10;      // greedy evaluations every K trials once a trial has lasted max_steps
  int evaluation_starts = 10;   // greedy trials per evaluation, from random starts in the area
  double evaluation_span = 0.5; // the evaluation starts come from this central fraction of the area
  std::uint64_t seed = 1;
  bool stop_when_learned = true;  // stop once the strict measure is met
};

// one row of the per-trial log
struct TrialRow {
  long long trial = 0;       // 1-based
  int steps = 0;             // actions taken
  TaskEnd end = TaskEnd::none;  // none when cut off at max_steps
  double total_reward = 0.0;
  double temperature = 0.0;
  int evaluation = -1;       // greedy trials that lasted max_steps before the first that did not, -1 when none ran
};

struct RunResult {
  long long first_full_trial = -1;  // the first trial that lasted max_steps (1-based), -1 if none
  long long greedy_learned = -1;    // trials after which the greedy policy lasted max_steps from every start
  long long trials = 0;             // trials run
  long long actions = 0;            // actions taken in training and evaluation
  long long physics_steps = 0;      // physics steps taken
  unsigned long long solver_warnings = 0;  // ODE solver messages during the run (it recovers from them)
  std::vector<TrialRow> rows;
  std::optional<qcon::QconAgent> agent;
};

// runs one training; progress(trial) is called after every trial
RunResult run_training(const Maze& maze, const BoardMechanism& mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress = {});

// the thesis's defaults for the two holes problem (Table 4.3 as the issue gives it) and our documented choices
RunSpec default_run_spec();

// a uniformly random policy on the task: how many of its trials last max_steps
struct RandomPolicyResult {
  int trials = 0;
  int survived = 0;
  double mean_steps = 0.0;
};
RandomPolicyResult random_policy(const Maze& maze, const BoardMechanism& mechanism, const RunSpec& spec, int trials);

// the per-trial CSV (columns in docs/learning.md)
std::string trial_log_csv(const RunResult& result);

// learning parameter names shared by train and sweep, and how a value is applied to a spec; throws UsageError
// naming the parameter for a bad value
const std::vector<std::string>& sweep_parameters();
void apply_parameter(RunSpec& spec, const std::string& name, const std::string& value);
// applies NAME=VALUE pairs (the --set options) in order
void apply_settings(RunSpec& spec, const std::vector<std::string>& settings);

}  // namespace brio::cli
