#include "qcon/trainer.hpp"

#include "qcon/error.hpp"

#include <string>

namespace qcon {

void TrainerConfig::validate() const {
  if (trials < 1) throw Error("trainer: trials must be >= 1");
  if (max_steps < 1) throw Error("trainer: max_steps must be >= 1");
  if (evaluate_every < 0) throw Error("trainer: evaluate_every must be >= 0");
  if (evaluation_trials < 1) throw Error("trainer: evaluation_trials must be >= 1");
}

namespace {

void check_sizes(const Environment& env, const Learner& learner) {
  if (env.state_size() != learner.state_size() || env.action_count() != learner.action_count()) {
    throw Error("trainer: the environment has " + std::to_string(env.state_size()) + " state values and " +
                std::to_string(env.action_count()) + " actions, the agent " + std::to_string(learner.state_size()) +
                " and " + std::to_string(learner.action_count()));
  }
}

void check_state(const Environment& env, const Eigen::VectorXd& s) {
  if (s.size() != env.state_size() || !s.allFinite()) {
    throw Error("trainer: the environment returned a state of the wrong size or with non-finite values");
  }
}

}  // namespace

EvaluationInfo evaluate(Environment& env, Learner& learner, int trials, int max_steps, Rng& rng) {
  check_sizes(env, learner);
  EvaluationInfo info;
  info.trials = trials;
  double steps = 0.0, reward = 0.0;
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd s = env.reset(rng);
    check_state(env, s);
    int k = 0;
    int reason = 0;
    bool terminal = false;
    for (; k < max_steps && !terminal; ++k) {
      StepResult r = env.step(learner.greedy(s));
      reward += r.reward;
      terminal = r.terminal;
      reason = r.reason;
      s = std::move(r.state);
      if (!terminal) check_state(env, s);
    }
    steps += k;
    if (terminal) {
      ++info.reasons[reason];
    } else {
      ++info.cut_off;
    }
  }
  info.mean_steps = steps / trials;
  info.mean_reward = reward / trials;
  return info;
}

TrainingSummary train(Environment& env, Learner& learner, const TrainerConfig& config,
                      const TrainerCallbacks& callbacks) {
  config.validate();
  check_sizes(env, learner);
  Rng rng(config.seed);
  TrainingSummary summary;
  Transition t;
  for (long long trial = 0; trial < config.trials; ++trial) {
    TrialInfo info;
    info.trial = trial;
    info.temperature = learner.temperature();
    t.state = env.reset(rng);
    check_state(env, t.state);
    for (int k = 0; k < config.max_steps; ++k) {
      t.action = learner.explore(t.state, rng);
      StepResult r = env.step(t.action);
      if (!r.terminal) check_state(env, r.state);
      t.reward = r.reward;
      t.next_state = std::move(r.state);
      t.terminal = r.terminal;
      const double td = learner.learn(t);
      ++info.steps;
      ++summary.steps;
      info.total_reward += t.reward;
      if (callbacks.on_step) callbacks.on_step({trial, k, t.action, t.reward, td, t.terminal, r.reason});
      if (t.terminal) {
        info.terminal = true;
        info.reason = r.reason;
        break;
      }
      std::swap(t.state, t.next_state);
    }
    learner.end_trial();
    ++summary.trials;
    if (callbacks.on_trial) callbacks.on_trial(info);
    if (config.evaluate_every > 0 && (trial + 1) % config.evaluate_every == 0) {
      // every evaluation starts from the same states, so successive ones are comparable
      Rng evaluation_rng(config.seed ^ 0x5eed5eed5eed5eedull);
      EvaluationInfo e = evaluate(env, learner, config.evaluation_trials, config.max_steps, evaluation_rng);
      e.after_trials = trial + 1;
      if (callbacks.on_evaluation) callbacks.on_evaluation(e);
      summary.evaluations.push_back(std::move(e));
    }
    if (callbacks.stop && callbacks.stop(info)) break;
  }
  return summary;
}

}  // namespace qcon
