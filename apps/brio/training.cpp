#include "training.hpp"

#include "cli_support.hpp"
#include "labyrinth_environment.hpp"

#include <brio/data_files.hpp>
#include <qcon/error.hpp>
#include <qcon/trainer.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace brio::cli {
namespace {

double number(const std::string& name, const std::string& text) {
  const auto v = parse_finite(text);
  if (!v) throw UsageError(name + ": '" + text + "' is not a finite number");
  return *v;
}

qcon::TemperatureSchedule parse_schedule(const std::string& text) {
  const auto parts = split(text, ':');
  qcon::TemperatureSchedule s;
  const auto kind = qcon::schedule_from_string(parts[0]);
  if (!kind) throw UsageError("schedule: unknown kind '" + parts[0] + "' (linear, exponential or constant)");
  s.kind = *kind;
  if (s.kind == qcon::ScheduleKind::constant) {
    if (parts.size() != 2) throw UsageError("schedule: expected 'constant:T', got '" + text + "'");
    s.start = s.end = number("schedule", parts[1]);
  } else {
    if (parts.size() != 4) {
      throw UsageError("schedule: expected 'linear:START:END:STEP' or 'exponential:START:END:FACTOR', got '" + text +
                       "'");
    }
    s.start = number("schedule", parts[1]);
    s.end = number("schedule", parts[2]);
    const double rate = number("schedule", parts[3]);
    if (s.kind == qcon::ScheduleKind::linear) {
      s.step = rate;
    } else {
      s.factor = rate;
    }
  }
  try {
    s.validate();
  } catch (const qcon::Error& e) {
    throw UsageError(std::string("schedule '") + text + "': " + e.what());
  }
  return s;
}

// the mechanism with both servos at rate (rad/s); rate 0 keeps the URDF's limits
BoardMechanism with_servo_rate(BoardMechanism mechanism, double rate) {
  if (rate > 0.0) mechanism.roll.max_velocity = mechanism.pitch.max_velocity = rate;
  return mechanism;
}

}  // namespace

const std::vector<std::string>& sweep_parameters() {
  static const std::vector<std::string> names{"alpha",  "hidden", "gamma",  "schedule", "reward", "activation",
                                              "period", "maze",   "replay", "target",   "rolling",  "servo",  "start",
                                              "step",   "explore"};
  return names;
}

void apply_parameter(RunSpec& spec, const std::string& name, const std::string& value) {
  if (name == "alpha") {
    const double v = number(name, value);
    if (v <= 0.0 || v > 100.0) throw UsageError("alpha: the learning rate must be in (0, 100], got " + value);
    spec.agent.learning_rate = v;
  } else if (name == "hidden") {
    const double v = number(name, value);
    if (v < 1 || v > 4096 || v != std::floor(v)) throw UsageError("hidden: expected 1 to 4096 units, got " + value);
    spec.agent.hidden = {static_cast<int>(v)};
  } else if (name == "gamma") {
    const double v = number(name, value);
    if (v < 0.0 || v > 1.0) throw UsageError("gamma: the discount must be in [0, 1], got " + value);
    spec.agent.discount = v;
  } else if (name == "schedule") {
    spec.agent.schedule = parse_schedule(value);
  } else if (name == "reward") {
    const auto parts = split(value, '/');
    if (parts.size() != 2) throw UsageError("reward: expected 'HOLE/STEP' (e.g. -1/0), got '" + value + "'");
    spec.task.rewards.hole = number(name, parts[0]);
    spec.task.rewards.step = number(name, parts[1]);
  } else if (name == "activation") {
    const auto a = qcon::activation_from_string(value);
    if (!a) throw UsageError("activation: unknown '" + value + "' (lin, logistic, symmetric, tanh, linear)");
    spec.agent.hidden_activation = *a;
  } else if (name == "period") {
    const double v = number(name, value);
    if (v <= 0.0 || v > 10.0) throw UsageError("period: the action period must be in (0, 10] s, got " + value);
    spec.task.action_period = v;
  } else if (name == "maze") {
    spec.maze = value;
  } else if (name == "replay") {
    if (value == "off") {
      spec.agent.replay.enabled = false;
    } else {
      const double v = number(name, value);
      if (v < 1 || v > 10000 || v != std::floor(v)) throw UsageError("replay: expected 'off' or 1 to 10000 lessons");
      spec.agent.replay.enabled = true;
      spec.agent.replay.lessons = static_cast<int>(v);
    }
  } else if (name == "target") {
    if (value == "off") {
      spec.agent.target.enabled = false;
    } else {
      const double v = number(name, value);
      if (v < 1 || v != std::floor(v)) throw UsageError("target: expected 'off' or a sync interval >= 1");
      spec.agent.target.enabled = true;
      spec.agent.target.sync_interval = static_cast<int>(v);
    }
  } else if (name == "rolling") {
    const double v = number(name, value);
    if (v < 0.0 || v > 1.0) throw UsageError("rolling: the rolling resistance must be in [0, 1], got " + value);
    spec.physics.rolling_resistance = v;
  } else if (name == "explore") {
    // boltzmann (the thesis, with the schedule's temperature), greedy, or epsilon-greedy:EPSILON
    const auto parts = split(value, ':');
    const auto e = qcon::exploration_from_string(parts[0]);
    if (!e || (parts.size() != (*e == qcon::Exploration::epsilon_greedy ? 2u : 1u))) {
      throw UsageError("explore: expected 'boltzmann', 'greedy' or 'epsilon-greedy:EPSILON', got '" + value + "'");
    }
    spec.agent.exploration = *e;
    if (*e == qcon::Exploration::epsilon_greedy) {
      const double v = number(name, parts[1]);
      if (v < 0.0 || v > 1.0) throw UsageError("explore: epsilon must be in [0, 1], got " + parts[1]);
      spec.agent.epsilon = v;
    }
  } else if (name == "step") {
    const double v = number(name, value);
    if (v <= 0.0 || v > 0.02) throw UsageError("step: the physics time step must be in (0, 0.02] s, got " + value);
    spec.physics.time_step = v;
  } else if (name == "servo") {
    const double v = number(name, value);
    if (v <= 0.0 || v > 1e6) throw UsageError("servo: the servo rate must be in (0, 1e6] deg/s, got " + value);
    spec.servo_rate = v * std::numbers::pi / 180.0;
  } else if (name == "start") {
    if (value != "fixed" && value != "random") {
      throw UsageError("start: expected 'fixed' or 'random', got '" + value + "'");
    }
    spec.task.random_start = value == "random";
  } else {
    std::string known;
    for (const auto& n : sweep_parameters()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown parameter '" + name + "' (known: " + known + ")");
  }
}

void apply_settings(RunSpec& spec, const std::vector<std::string>& settings) {
  for (const std::string& kv : settings) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw UsageError("--set: expected NAME=VALUE, got '" + kv + "'");
    apply_parameter(spec, kv.substr(0, eq), kv.substr(eq + 1));
  }
}

RunResult run_training(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress) {
  const BoardMechanism mechanism = with_servo_rate(urdf_mechanism, spec.servo_rate);
  LabyrinthEnvironment env(maze, mechanism, spec.physics, spec.task);
  TaskConfig evaluation_task = spec.task;
  evaluation_task.random_start = true;
  evaluation_task.start_span = spec.evaluation_span;
  LabyrinthEnvironment evaluation_env(maze, mechanism, spec.physics, evaluation_task);
  qcon::QconConfig agent_config = spec.agent;
  agent_config.state_size = LearningTask::state_size;
  agent_config.action_count = static_cast<int>(LearningTask::actions.size());
  qcon::QconAgent agent(agent_config, spec.seed);

  RunResult result;
  qcon::TrainerConfig trainer;
  trainer.trials = spec.max_trials;
  trainer.max_steps = spec.max_steps;
  trainer.evaluate_every = 0;  // evaluated below, once a trial has lasted max_steps
  trainer.seed = spec.seed;
  qcon::TrainerCallbacks callbacks;
  callbacks.on_trial = [&](const qcon::TrialInfo& info) {
    TrialRow row;
    row.trial = info.trial + 1;
    row.steps = info.steps;
    row.end = info.terminal ? static_cast<TaskEnd>(info.reason) : TaskEnd::none;
    row.total_reward = info.total_reward;
    row.temperature = info.temperature;
    if (result.first_full_trial < 0 && info.steps >= spec.max_steps && !info.terminal) {
      result.first_full_trial = row.trial;
    }
    if (result.first_full_trial >= 0 && spec.evaluate_every > 0 && row.trial % spec.evaluate_every == 0 &&
        result.greedy_learned < 0) {
      // greedy trials from the same starts at every evaluation of this run; the first one that fails ends the
      // evaluation, since learnt means all of them last
      qcon::Rng starts(spec.seed ^ 0xe7a1e7a1e7a1e7a1ull);
      int passed = 0;
      for (; passed < spec.evaluation_starts; ++passed) {
        Eigen::VectorXd s = evaluation_env.reset(starts);
        bool ended = false;
        for (int k = 0; k < spec.max_steps && !ended; ++k) {
          qcon::StepResult r = evaluation_env.step(agent.greedy(s));
          ended = r.terminal;
          s = std::move(r.state);
        }
        if (ended) break;
      }
      row.evaluation = passed;
      if (passed == spec.evaluation_starts) result.greedy_learned = row.trial;
    }
    result.rows.push_back(row);
    if (progress) progress(row.trial);
  };
  callbacks.stop = [&](const qcon::TrialInfo&) { return spec.stop_when_learned && result.greedy_learned >= 0; };
  const qcon::TrainingSummary summary = qcon::train(env, agent, trainer, callbacks);
  result.trials = summary.trials;
  result.actions = env.actions() + evaluation_env.actions();
  result.physics_steps = result.actions * env.task().steps_per_action();
  result.solver_warnings = env.task().simulation().solver_warnings() + evaluation_env.task().simulation().solver_warnings();
  result.agent.emplace(std::move(agent));
  return result;
}

std::string trial_log_csv(const RunResult& result) {
  std::string csv = "trial,steps,end,total_reward,temperature,greedy_full_of_starts\n";
  char row[200];
  for (const TrialRow& r : result.rows) {
    std::snprintf(row, sizeof row, "%lld,%d,%s,%.9g,%.9g,%s\n", r.trial, r.steps,
                  r.end == TaskEnd::none ? "cut_off" : to_string(r.end), r.total_reward, r.temperature,
                  r.evaluation < 0 ? "" : std::to_string(r.evaluation).c_str());
    csv += row;
  }
  return csv;
}

}  // namespace brio::cli

namespace brio::cli {

RunSpec default_run_spec() {
  RunSpec spec;
  spec.agent.learning_rate = 0.2;  // thesis Table 4.3
  spec.agent.hidden = {10};
  spec.agent.discount = 0.8;
  spec.agent.hidden_activation = qcon::Activation::lin;
  spec.agent.output_activation = qcon::Activation::linear;
  spec.agent.schedule.kind = qcon::ScheduleKind::exponential;  // "a factor 0.09": read as T <- 0.91 T per trial
  spec.agent.schedule.start = 1.0;
  // the thesis's floor is 0.0002; at it most runs lock onto one action for good, at 0.1 all of them learn
  // (docs/results.md, "the temperature's floor")
  spec.agent.schedule.end = 0.1;
  spec.agent.schedule.factor = 0.91;
  spec.task.rewards.hole = -1.0;
  spec.task.rewards.step = 0.0;
  return spec;
}

}  // namespace brio::cli

namespace brio::cli {

RandomPolicyResult random_policy(const Maze& maze, const BoardMechanism& mechanism, const RunSpec& spec, int trials) {
  LabyrinthEnvironment env(maze, with_servo_rate(mechanism, spec.servo_rate), spec.physics, spec.task);
  qcon::Rng rng(spec.seed);
  RandomPolicyResult out;
  out.trials = trials;
  double steps = 0.0;
  for (int t = 0; t < trials; ++t) {
    env.reset(rng);
    int k = 0;
    bool ended = false;
    for (; k < spec.max_steps && !ended; ++k) ended = env.step(static_cast<int>(rng.below(4))).terminal;
    steps += k;
    if (!ended) ++out.survived;
  }
  out.mean_steps = steps / trials;
  return out;
}

}  // namespace brio::cli
