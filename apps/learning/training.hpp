#pragma once
// one seeded training run of a QCON on a labyrinth task with the "trials to learn" measures (brio train, brio
// sweep), and the task's baseline: a uniformly random policy

#include "labyrinth_environment.hpp"
#include "run_result.hpp"
#include "run_spec.hpp"

#include <brio/maze.hpp>
#include <qcon/checkpoint_file.hpp>
#include <qcon/episode.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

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

// the successes of its starts an evaluation passes with: stable_pass, or every start with the first-pass measure
int evaluation_pass_count(const RunSpec& spec) noexcept;

// the seed of a run's restart-th restart (restart=): its nets, starts and exploration
std::uint64_t restart_seed(std::uint64_t seed, int restart) noexcept;

// whether a play or trial of spec's task succeeded: it lasted max_steps (whole field) or reached the subgoal (area)
bool task_success(const RunSpec& spec, const qcon::TrialInfo& play);
// how many plays of result's last greedy evaluation succeeded under spec's task
int last_evaluation_successes(const RunSpec& spec, const RunResult& result);
// how many of starts greedy plays of agent in env (spec's evaluation task) succeed, the starts drawn from
// evaluation_seed(seed); it stops once it can no longer reach at_least (the count then falls short of it)
int fresh_successes(LabyrinthEnvironment& env, const RunSpec& spec, qcon::QconAgent& agent, int starts,
                    std::uint64_t seed, int at_least = 0);
// the run's best greedy evaluation: the most plays passed (the first such evaluation on a tie) and the trials after
// which it ran; none when no evaluation ran
struct BestEvaluation {
  long long after_trials = 0;
  int passed = 0;  // successes of the evaluation's starts (with the first-pass measure: before the first failure)
};
std::optional<BestEvaluation> best_evaluation(const RunResult& result);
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
