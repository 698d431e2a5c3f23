#include "training.hpp"

#include "labyrinth_environment.hpp"

#include <qcon/trainer.hpp>

#include <cstdio>

namespace brio::learning {

RunResult run_training(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress) {
  const ModelPtr model = make_run_model(maze, urdf_mechanism, spec);
  LabyrinthEnvironment env(model, spec.task);
  LabyrinthEnvironment evaluation_env(model, evaluation_task(spec));
  qcon::QconConfig agent_config = spec.agent;
  agent_config.state_size = LearningTask::state_size;
  agent_config.action_count = static_cast<int>(LearningTask::actions.size());
  qcon::QconAgent agent(agent_config, spec.seed);

  qcon::TrainerConfig trainer;
  trainer.trials = spec.max_trials;
  trainer.max_steps = spec.max_steps;
  trainer.seed = spec.seed;
  // greedy plays from the same starts at every evaluation, once a trial has lasted max_steps; learnt means all of
  // them last, so an evaluation ends at its first failure, and none runs after the first that passed
  trainer.evaluation.every = spec.evaluate_every;
  trainer.evaluation.starts = spec.evaluation_starts;
  trainer.evaluation.seed = evaluation_seed(spec.seed);
  trainer.evaluation.stop_at_first_failure = true;
  trainer.evaluation.after_first_full_trial = true;
  trainer.evaluation.until_all_pass = true;
  trainer.evaluation.stop_when_all_pass = spec.stop_when_learned;

  RunResult result;
  qcon::TrainerCallbacks callbacks;
  callbacks.on_trial = [&](const qcon::TrialInfo& info) {
    TrialRow row;
    row.trial = info.trial + 1;
    row.steps = info.steps;
    row.end = info.terminal ? static_cast<TaskEnd>(info.reason) : TaskEnd::none;
    row.total_reward = info.total_reward;
    row.temperature = info.temperature;
    result.rows.push_back(row);
    if (progress) progress(row.trial);
  };
  callbacks.on_evaluation = [&](const qcon::EvaluationInfo& e) {
    result.rows.back().evaluation = e.passed;
    result.last_evaluation = e.plays;
  };
  const qcon::TrainingSummary summary = qcon::train(env, agent, trainer, callbacks, &evaluation_env);
  result.trials = summary.trials;
  result.first_full_trial = summary.first_full_trial;
  result.greedy_learned = summary.all_passed_after;
  result.actions = env.actions() + evaluation_env.actions();
  result.physics_steps = result.actions * env.task().steps_per_action();
  result.solver_warnings =
      env.task().simulation().solver_warnings() + evaluation_env.task().simulation().solver_warnings();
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

RandomPolicyResult random_policy(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                                 int trials) {
  LabyrinthEnvironment env(make_run_model(maze, urdf_mechanism, spec), spec.task);
  qcon::Rng rng(spec.seed);
  RandomPolicyResult out;
  out.trials = trials;
  double steps = 0.0;
  const auto policy = [&](const Eigen::VectorXd&) { return static_cast<int>(rng.below(4)); };
  for (int t = 0; t < trials; ++t) {
    const qcon::TrialInfo play = qcon::play(env, policy, spec.max_steps, rng);
    steps += play.steps;
    if (!play.terminal) ++out.survived;
  }
  out.mean_steps = steps / trials;
  return out;
}

}  // namespace brio::learning
