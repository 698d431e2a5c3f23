#pragma once
/// @file trainer.hpp  A generic, seeded trainer: trials of at most N steps on any Environment, with greedy
/// evaluations (on the same or a second environment) every K trials and callbacks for metrics.

#include <qcon/environment.hpp>
#include <qcon/episode.hpp>
#include <qcon/learner.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace qcon {

/// How greedy evaluations run during training.
struct EvaluationConfig {
  int every = 10;                      ///< an evaluation after every K-th learning trial (the thesis: 10); 0: none
  int starts = 1;                      ///< greedy plays per evaluation (>= 1)
  std::optional<std::uint64_t> seed;   ///< seeds the plays' starts, the same at every evaluation; default: derived
                                       ///< from the trainer's seed
  bool stop_at_first_failure = false;  ///< end an evaluation at its first play that does not succeed
  bool after_first_success = false;    ///< no evaluation until a learning trial has succeeded
  bool until_all_pass = false;         ///< no evaluation after the first one in which every play succeeded
  bool stop_when_all_pass = false;     ///< end training after an evaluation in which every play succeeded
  /// Whether a play (or a learning trial) succeeded; default: it lasted max_steps without a terminal state.
  std::function<bool(const TrialInfo&)> success;
  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
};

/// Where a training run stands between two trials: with the learner's own state (QconState and QconMemory), what
/// train() needs to continue it bit for bit.
struct TrainerProgress {
  long long trials = 0;                ///< learning trials done
  long long steps = 0;                 ///< learning steps done
  long long first_success_trial = -1;  ///< as TrainingSummary's, -1 if none yet
  long long all_passed_after = -1;     ///< as TrainingSummary's, -1 if none yet
  std::array<std::uint64_t, 4> rng{};  ///< the state of the generator of starts and exploration
  long long learner_start = 0;  ///< the trial the learner began after (a restart within the run: a fresh learner),
                                ///< so it has ended trials - learner_start trials
};

/// How long and how to train.
struct TrainerConfig {
  long long trials = 1000;        ///< learning trials (>= 1)
  int max_steps = 1000;           ///< steps per trial before it is cut off (not terminal: s' keeps its value)
  std::uint64_t seed = 1;         ///< seeds every draw: starts and exploration (evaluations use their own stream)
  EvaluationConfig evaluation{};  ///< the greedy evaluations
  /// A teacher (Lin's lessons): called before each learning step with the 0-based trial and the state; an action
  /// it returns is taken instead of the learner's own choice and learnt from like any other step. Unset or
  /// returning nullopt: the learner explores.
  std::function<std::optional<int>(long long trial, const Eigen::VectorXd& state)> teacher;
  /// Call the checkpoint callback after every K-th trial (after its evaluation, unless training stops there); 0: never.
  int checkpoint_every = 0;
  /// Continue a run from this point instead of starting one (the learner restored to the same moment); its trials
  /// must be below `trials`.
  std::optional<TrainerProgress> resume;
  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
};

/// One learning step, as given to the step callback.
struct StepInfo {
  long long trial = 0;    ///< 0-based trial number
  int step = 0;           ///< 0-based step within the trial
  int action = 0;         ///< action taken
  double reward = 0.0;    ///< reward received
  double td_error = 0.0;  ///< target - Q(s, a) before the update
  bool terminal = false;  ///< the step ended the trial
  int reason = 0;         ///< the environment's terminal reason (0 while running)
};

/// A greedy evaluation after some learning trials.
struct EvaluationInfo {
  long long after_trials = 0;    ///< learning trials done before it
  int trials = 0;                ///< greedy plays run (fewer than the starts when stopped at a failure)
  int passed = 0;                ///< plays that succeeded
  double mean_steps = 0.0;       ///< mean steps per greedy play
  double mean_reward = 0.0;      ///< mean total reward per greedy play
  int cut_off = 0;               ///< plays that reached max_steps without a terminal state
  std::map<int, int> reasons;    ///< count of plays per terminal reason
  std::vector<TrialInfo> plays;  ///< every play, in order
};

/// Optional per-step, per-trial and per-evaluation callbacks.
struct TrainerCallbacks {
  std::function<void(const StepInfo&)> on_step;              ///< after every learning step
  std::function<void(const TrialInfo&)> on_trial;            ///< after every learning trial, before its evaluation
  std::function<void(const EvaluationInfo&)> on_evaluation;  ///< after every evaluation
  std::function<bool(const TrialInfo&)> stop;  ///< after each trial and its evaluation: true ends training
  std::function<void(const TrainerProgress&)> on_checkpoint;  ///< every checkpoint_every trials: save it all here
};

/// What a training run did.
struct TrainingSummary {
  long long trials = 0;                     ///< learning trials run
  long long steps = 0;                      ///< learning steps run
  long long first_success_trial = -1;       ///< first learning trial (1-based) that succeeded, -1 if none
  long long all_passed_after = -1;          ///< learning trials before the first evaluation passing every play, -1
  std::vector<EvaluationInfo> evaluations;  ///< every evaluation of this call (since the resume point), in order
};

/// Runs greedy plays from starts drawn from rng as config says (its every, seed and stop flags are not used).
EvaluationInfo evaluate(Environment& env, Learner& learner, const EvaluationConfig& config, int max_steps, Rng& rng);

/// Runs greedy trials of at most max_steps with starts drawn from rng; learner is not changed.
EvaluationInfo evaluate(Environment& env, Learner& learner, int trials, int max_steps, Rng& rng);

/// The evaluation seed train() uses when EvaluationConfig::seed is unset.
std::uint64_t default_evaluation_seed(std::uint64_t trainer_seed) noexcept;

/// Trains learner on env, evaluating on evaluation_env (env itself when null); throws qcon::Error when their
/// sizes differ or the config is invalid.
TrainingSummary train(Environment& env, Learner& learner, const TrainerConfig& config,
                      const TrainerCallbacks& callbacks = {}, Environment* evaluation_env = nullptr);

}  // namespace qcon
