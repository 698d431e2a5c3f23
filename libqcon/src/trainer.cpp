#include "qcon/trainer.hpp"

#include "qcon/error.hpp"

#include <string>

namespace qcon {

void EvaluationConfig::validate() const {
  if (every < 0) throw Error("trainer: evaluation every must be >= 0");
  if (starts < 1) throw Error("trainer: evaluation starts must be >= 1");
}

void TrainerConfig::validate() const {
  if (trials < 1) throw Error("trainer: trials must be >= 1");
  if (max_steps < 1) throw Error("trainer: max_steps must be >= 1");
  if (checkpoint_every < 0) throw Error("trainer: checkpoint_every must be >= 0");
  if (resume && (resume->trials < 0 || resume->trials >= trials || resume->steps < 0)) {
    throw Error("trainer: the resume point's trials must be 0 to " + std::to_string(trials - 1));
  }
  if (resume && (resume->learner_start < 0 || resume->learner_start > resume->trials)) {
    throw Error("trainer: the resume point's learner start must be 0 to its trials");
  }
  evaluation.validate();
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

bool lasted(const TrialInfo& t, int max_steps) { return !t.terminal && t.steps >= max_steps; }

}  // namespace

std::uint64_t default_evaluation_seed(std::uint64_t trainer_seed) noexcept {
  return trainer_seed ^ 0x5eed5eed5eed5eedull;
}

EvaluationInfo evaluate(Environment& env, Learner& learner, const EvaluationConfig& config, int max_steps, Rng& rng) {
  check_sizes(env, learner);
  EvaluationInfo info;
  double steps = 0.0, reward = 0.0;
  for (int t = 0; t < config.starts; ++t) {
    TrialInfo play = play_greedy(env, learner, max_steps, rng);
    play.trial = t;
    ++info.trials;
    steps += play.steps;
    reward += play.total_reward;
    if (play.terminal) {
      ++info.reasons[play.reason];
    } else {
      ++info.cut_off;
    }
    const bool ok = config.success ? config.success(play) : lasted(play, max_steps);
    if (ok) ++info.passed;
    info.plays.push_back(play);
    if (!ok && config.stop_at_first_failure) break;
  }
  info.mean_steps = steps / info.trials;
  info.mean_reward = reward / info.trials;
  return info;
}

EvaluationInfo evaluate(Environment& env, Learner& learner, int trials, int max_steps, Rng& rng) {
  EvaluationConfig c;
  c.starts = trials;
  c.validate();
  return evaluate(env, learner, c, max_steps, rng);
}

TrainingSummary train(Environment& env, Learner& learner, const TrainerConfig& config,
                      const TrainerCallbacks& callbacks, Environment* evaluation_env) {
  config.validate();
  check_sizes(env, learner);
  Environment& judge = evaluation_env ? *evaluation_env : env;
  check_sizes(judge, learner);
  const EvaluationConfig& ev = config.evaluation;
  const std::uint64_t evaluation_seed = ev.seed.value_or(default_evaluation_seed(config.seed));
  Rng rng(config.seed);
  TrainingSummary summary;
  long long first_trial = 0;
  const long long learner_start = config.resume ? config.resume->learner_start : 0;
  if (config.resume) {
    const TrainerProgress& p = *config.resume;
    rng.set_state(p.rng);
    first_trial = summary.trials = p.trials;
    summary.steps = p.steps;
    summary.first_success_trial = p.first_success_trial;
    summary.all_passed_after = p.all_passed_after;
  }
  Transition t;
  for (long long trial = first_trial; trial < config.trials; ++trial) {
    TrialInfo info;
    info.trial = trial;
    info.temperature = learner.temperature();
    t.state = env.reset(rng);
    check_state(env, t.state);
    for (int k = 0; k < config.max_steps; ++k) {
      const std::optional<int> taught = config.teacher ? config.teacher(trial, t.state) : std::nullopt;
      if (taught && (*taught < 0 || *taught >= learner.action_count())) {
        throw Error("train: the teacher chose action " + std::to_string(*taught) + " of " +
                    std::to_string(learner.action_count()));
      }
      t.action = taught ? *taught : learner.explore(t.state, rng);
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
    if (summary.first_success_trial < 0 && (ev.success ? ev.success(info) : lasted(info, config.max_steps))) {
      summary.first_success_trial = trial + 1;
    }
    if (callbacks.on_trial) callbacks.on_trial(info);
    const bool due = ev.every > 0 && (trial + 1) % ev.every == 0 &&
                     (!ev.after_first_success || summary.first_success_trial > 0) &&
                     !(ev.until_all_pass && summary.all_passed_after > 0);
    if (due) {
      // every evaluation starts from the same states, so successive ones are comparable
      Rng evaluation_rng(evaluation_seed);
      EvaluationInfo e = evaluate(judge, learner, ev, config.max_steps, evaluation_rng);
      e.after_trials = trial + 1;
      if (e.passed == ev.starts && summary.all_passed_after < 0) summary.all_passed_after = trial + 1;
      if (callbacks.on_evaluation) callbacks.on_evaluation(e);
      summary.evaluations.push_back(std::move(e));
    }
    if (ev.stop_when_all_pass && summary.all_passed_after > 0) break;
    if (callbacks.stop && callbacks.stop(info)) break;
    if (config.checkpoint_every > 0 && (trial + 1) % config.checkpoint_every == 0 && callbacks.on_checkpoint) {
      callbacks.on_checkpoint({summary.trials, summary.steps, summary.first_success_trial, summary.all_passed_after,
                               rng.state(), learner_start});
    }
  }
  return summary;
}

}  // namespace qcon
