#pragma once
/// @file trainer.hpp  A generic, seeded trainer: trials of at most N steps on any Environment, with greedy
/// evaluations every K trials and callbacks for metrics.

#include <qcon/environment.hpp>
#include <qcon/learner.hpp>

#include <cstdint>
#include <functional>
#include <map>

namespace qcon {

/// How long and how to train.
struct TrainerConfig {
  long long trials = 1000;     ///< learning trials (>= 1)
  int max_steps = 1000;        ///< steps per trial before it is cut off (not terminal: s' keeps its value)
  int evaluate_every = 10;     ///< a greedy evaluation after every K-th trial (the thesis: 10); 0 for none
  int evaluation_trials = 1;   ///< greedy trials per evaluation (>= 1)
  std::uint64_t seed = 1;      ///< seeds every draw: starts and exploration (evaluations use their own stream)
  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
};

/// One learning step, as given to the step callback.
struct StepInfo {
  long long trial = 0;     ///< 0-based trial number
  int step = 0;            ///< 0-based step within the trial
  int action = 0;          ///< action taken
  double reward = 0.0;     ///< reward received
  double td_error = 0.0;   ///< target - Q(s, a) before the update
  bool terminal = false;   ///< the step ended the trial
  int reason = 0;          ///< the environment's terminal reason (0 while running)
};

/// A finished trial (learning or evaluation).
struct TrialInfo {
  long long trial = 0;        ///< 0-based trial number (for evaluations: the evaluation run's index)
  int steps = 0;              ///< steps taken
  double total_reward = 0.0;  ///< sum of rewards
  bool terminal = false;      ///< ended by the environment (else cut off at max_steps)
  int reason = 0;             ///< the environment's terminal reason (0 when cut off)
  double temperature = 0.0;   ///< exploration temperature of the trial (learning trials)
};

/// A greedy evaluation after some learning trials.
struct EvaluationInfo {
  long long after_trials = 0;          ///< learning trials done before it
  int trials = 0;                      ///< greedy trials run
  double mean_steps = 0.0;             ///< mean steps per greedy trial
  double mean_reward = 0.0;            ///< mean total reward per greedy trial
  int cut_off = 0;                     ///< greedy trials that reached max_steps without a terminal state
  std::map<int, int> reasons;          ///< count of greedy trials per terminal reason
};

/// Optional per-step, per-trial and per-evaluation callbacks.
struct TrainerCallbacks {
  std::function<void(const StepInfo&)> on_step;              ///< after every learning step
  std::function<void(const TrialInfo&)> on_trial;            ///< after every learning trial
  std::function<void(const EvaluationInfo&)> on_evaluation;  ///< after every evaluation
  std::function<bool(const TrialInfo&)> stop;                 ///< after each trial and its evaluation: true ends training
};

/// What a training run did.
struct TrainingSummary {
  long long trials = 0;                      ///< learning trials run
  long long steps = 0;                       ///< learning steps run
  std::vector<EvaluationInfo> evaluations;   ///< every evaluation, in order
};

/// Runs greedy trials of at most max_steps with starts drawn from rng; learner is not changed.
EvaluationInfo evaluate(Environment& env, Learner& learner, int trials, int max_steps, Rng& rng);

/// Trains learner on env; throws qcon::Error when their sizes differ or the config is invalid.
TrainingSummary train(Environment& env, Learner& learner, const TrainerConfig& config,
                      const TrainerCallbacks& callbacks = {});

}  // namespace qcon
