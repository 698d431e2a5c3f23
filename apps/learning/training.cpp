#include "training.hpp"

#include "labyrinth_environment.hpp"
#include "run_checkpoint.hpp"

#include "learning_errors.hpp"

#include <brio/path_follower.hpp>
#include <brio/path_speed_planner.hpp>
#include <qcon/error.hpp>
#include <qcon/trainer.hpp>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <utility>

namespace brio::learning {

namespace {

// the trainer's settings for spec: trials, evaluations (the stable or the first-pass protocol) and Lin's lessons
qcon::TrainerConfig trainer_config(const RunSpec& spec, const LabyrinthEnvironment& env, const Maze& maze) {
  qcon::TrainerConfig trainer;
  trainer.trials = spec.max_trials;
  trainer.max_steps = spec.max_steps;
  trainer.seed = spec.seed;
  // greedy plays from the same starts at every evaluation
  trainer.evaluation.every = spec.evaluate_every;
  trainer.evaluation.starts = spec.evaluation_starts;
  trainer.evaluation.seed = evaluation_seed(spec.seed);
  trainer.evaluation.success = [&spec](const qcon::TrialInfo& play) { return task_success(spec, play); };
  if (!full_evaluations(spec)) {
    // the first-pass protocol: evaluations once a trial has succeeded; learnt means all plays succeed, so an
    // evaluation ends at its first failure, and none runs after the first that passed
    trainer.evaluation.stop_at_first_failure = true;
    trainer.evaluation.after_first_success = true;
    trainer.evaluation.until_all_pass = true;
  }
  // the trainer finds the first pass itself (the first evaluation in which every play succeeded)
  trainer.evaluation.stop_when_all_pass = spec.stop_when_learned && spec.measure == Measure::first_pass;
  // Lin's lessons from a teacher: the teacher plays every K-th trial, and the agent learns from it
  if (spec.teacher_every > 0 && spec.teacher_rule == TeacherRule::speed) {
    MazePath path(maze.path());
    if (path.length() <= 0.0) {
      throw InputError("teacher-rule", "speed follows the maze's marked path, and maze '" + maze.name() +
                                           "' has none (use teacher-rule=path, or teacher=0)");
    }
    const LearningTask& task = env.task();
    const PathSpeedProfile profile(
        std::move(path), task.model()->mechanism(), task.model()->physics().gravity,
        task.config().action_step_deg * (std::numbers::pi / 180.0) / task.config().action_period,
        teacher_planner(task.config().action_step_deg));
    trainer.teacher = [&spec, &env, profile](long long trial, const Eigen::VectorXd&) -> std::optional<int> {
      if (trial % spec.teacher_every != 0) return std::nullopt;
      return follow_speed_profile(env.task(), profile);
    };
  } else if (spec.teacher_every > 0) {
    trainer.teacher = [&spec, &env, &maze](long long trial, const Eigen::VectorXd& state) -> std::optional<int> {
      if (trial % spec.teacher_every != 0) return std::nullopt;
      TaskState s{};
      for (std::size_t k = 0; k < s.size(); ++k) s[k] = state[static_cast<Eigen::Index>(k)];
      return follow_path(env.task(), maze, s);
    };
  }
  return trainer;
}

// an evaluation's point of the learning curve: its plays counted by how they ended, with their mean lengths
CurvePoint curve_point(const RunSpec& spec, const qcon::EvaluationInfo& e) {
  CurvePoint c;
  c.trial = e.after_trials;
  c.starts = e.trials;
  for (const qcon::TrialInfo& p : e.plays) {
    const bool ok = task_success(spec, p);
    const bool hole = p.terminal && static_cast<TaskEnd>(p.reason) == TaskEnd::hole;
    int& n = ok ? c.success_plays : hole ? c.hole_plays : c.other_plays;
    double& mean = ok ? c.success_mean_steps : hole ? c.hole_mean_steps : c.other_mean_steps;
    ++n;
    mean += (p.steps - mean) / n;
  }
  return c;
}

// keep=best: an agent kept at an evaluation among the best so far (most passed, then latest)
struct Candidate {
  int passed = 0;
  long long after = 0;
  qcon::QconState state;
};

// what a run records as it trains: the trial log, the curve, the stable measure and keep=best's candidates
class RunRecorder {
public:
  // a resumed run's current attempt began at its last restart; its last passing evaluation is read off its rows
  RunRecorder(const RunSpec& spec, RunResult& result, long long passing_since)
      : spec_(spec),
        result_(result),
        passing_since_(passing_since),
        attempt_start_(result.restarts.empty() ? 0 : result.restarts.back()) {
    for (const TrialRow& row : result.rows) {
      if (row.trial > attempt_start_ && row.evaluation >= evaluation_pass_count(spec)) last_pass_ = row.trial;
      if (all_passed_after_ < 0 && row.evaluation >= spec.evaluation_starts) all_passed_after_ = row.trial;
    }
  }

  long long attempt_start() const noexcept { return attempt_start_; }

  long long passing_since() const noexcept { return passing_since_; }
  // the trainer's two measures as this run's trials and evaluations met them (what a diverged run had reached)
  long long first_success() const noexcept { return first_success_; }
  long long all_passed_after() const noexcept { return all_passed_after_; }
  std::vector<Candidate>& candidates() noexcept { return candidates_; }

  // restart=TRIALS: after trials_done trials, whether the current attempt has gone that long without a passing
  // evaluation and a trial is left to start again in (the cap decides nothing else, so a longer run of the same
  // seed begins as the shorter one did)
  bool stalled(long long trials_done) const noexcept {
    const bool stable = spec_.measure == Measure::stable;
    if (spec_.restart_after <= 0 || result_.stable_learned >= 0 || (!stable && all_passed_after_ >= 0)) return false;
    const long long since = std::max(attempt_start_, last_pass_);
    return trials_done - since >= spec_.restart_after && trials_done < spec_.max_trials;
  }

  void restart(long long trials_done) {
    result_.restarts.push_back(trials_done);
    attempt_start_ = trials_done;
    passing_since_ = -1;
  }

  void trial(const qcon::TrialInfo& info) {
    TrialRow row;
    row.trial = info.trial + 1;
    row.steps = info.steps;
    row.end = info.terminal ? static_cast<TaskEnd>(info.reason) : TaskEnd::none;
    row.total_reward = info.total_reward;
    row.temperature = info.temperature;
    result_.rows.push_back(row);
    if (first_success_ < 0 && task_success(spec_, info)) first_success_ = row.trial;
  }

  void evaluation(const qcon::EvaluationInfo& e, const qcon::QconAgent& agent) {
    result_.rows.back().evaluation = e.passed;
    if (all_passed_after_ < 0 && !e.plays.empty() && e.passed == static_cast<int>(e.plays.size())) {
      all_passed_after_ = e.after_trials;
    }
    result_.last_evaluation = e.plays;
    result_.curve.push_back(curve_point(spec_, e));
    if (spec_.keep_candidates > 0) keep_candidate(e, agent);
    if (e.passed >= evaluation_pass_count(spec_)) last_pass_ = e.after_trials;
    if (spec_.measure == Measure::stable && result_.stable_learned < 0) {
      if (e.passed < spec_.stable_pass) {
        passing_since_ = -1;
      } else {
        if (passing_since_ < 0) passing_since_ = e.after_trials;
        if (e.after_trials - passing_since_ >= spec_.stable_window) result_.stable_learned = passing_since_;
      }
    }
  }

private:
  // the agent's state is copied only when it takes a place among the candidates
  void keep_candidate(const qcon::EvaluationInfo& e, const qcon::QconAgent& agent) {
    if (static_cast<int>(candidates_.size()) < spec_.keep_candidates) {
      candidates_.push_back({e.passed, e.after_trials, agent.state()});
      return;
    }
    auto worst = std::min_element(candidates_.begin(), candidates_.end(), [](const auto& a, const auto& b) {
      return a.passed != b.passed ? a.passed < b.passed : a.after < b.after;
    });
    if (e.passed >= worst->passed) *worst = {e.passed, e.after_trials, agent.state()};
  }

  const RunSpec& spec_;
  RunResult& result_;
  long long passing_since_;  // the stable measure: the start of the current run of passing evaluations
  long long attempt_start_;  // restart=: the trials before the current attempt began
  long long last_pass_ = 0;  // restart=: the trials before the attempt's last passing evaluation (0: none yet)
  std::vector<Candidate> candidates_;
  long long first_success_ = -1;
  long long all_passed_after_ = -1;
};

// keep=best: every candidate and the final agent play the same fresh starts; the most successful is kept in
// result, the later on a tie, and the plays' work counted
void keep_best_candidate(const ModelPtr& model, const RunSpec& spec, std::vector<Candidate> candidates,
                         const qcon::QconAgent& agent, long long trials, RunResult& result) {
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.after < b.after; });
  if (candidates.empty() || candidates.back().after != trials) candidates.push_back({0, trials, agent.state()});
  LabyrinthEnvironment judge_env(model, evaluation_task(spec), spec.handover_check);
  for (const Candidate& c : candidates) {
    qcon::QconAgent candidate(agent.config(), c.state);
    // a candidate that can no longer draw level with the best so far stops playing
    const int successes = fresh_successes(judge_env, spec, candidate, spec.keep_starts, keep_judging_seed(spec.seed),
                                          result.kept_successes);
    if (successes >= result.kept_successes) {
      result.kept_successes = successes;
      result.kept_after = c.after;
      result.agent.emplace(std::move(candidate));
    }
  }
  result.actions += judge_env.actions();
  result.physics_steps += static_cast<long long>(judge_env.task().simulation().solver_steps());
}

// the run's counters into its result: actions (training and evaluation), solver steps and warnings
void take_counters(RunResult& result, const RunCounters& done) {
  result.actions = done.training_actions + done.evaluation_actions;
  result.physics_steps = done.physics_steps;
  result.solver_warnings = done.solver_warnings;
}

// a run whose learner diverged, as a result: the trial it diverged in, the updates by then, what it had learnt
// before (its measures as recorded) and its counters; no agent
RunResult diverged_result(RunResult result, const RunRecorder& recorder, const qcon::QconAgent& agent,
                          const RunCounters& done) {
  result.diverged_trial = static_cast<long long>(result.rows.size()) + 1;
  result.diverged_updates = agent.state().updates;
  result.trials = result.diverged_trial;
  // a resumed run's measures from before its checkpoint stand
  if (result.first_full_trial < 0) result.first_full_trial = recorder.first_success();
  if (result.greedy_learned < 0) result.greedy_learned = recorder.all_passed_after();
  take_counters(result, done);
  result.agent.reset();
  return result;
}

}  // namespace

RunResult run_training(const Maze& maze, const BoardMechanism& urdf_mechanism, const RunSpec& spec,
                       const std::function<void(long long)>& progress, const RunCheckpoints& checkpoints) {
  const ModelPtr model = make_run_model(maze, urdf_mechanism, spec);
  LabyrinthEnvironment env(model, spec.task, spec.handover_check);
  LabyrinthEnvironment evaluation_env(model, evaluation_task(spec), spec.handover_check);
  qcon::QconAgent agent = checkpoints.resume ? checkpoints.resume->agent
                                             : qcon::QconAgent(run_agent_config(spec, model->mechanism()), spec.seed);
  qcon::TrainerConfig trainer = trainer_config(spec, env, maze);
  RunResult result;
  result.seed = spec.seed;
  // what the run had done before the checkpoint it continues: its log, curve, measures and counters
  RunCounters before;
  if (checkpoints.resume) {
    restore_progress(checkpoints.resume->payload, checkpoints.resume_path, result, before);
    if (before.physics_steps < 0) {
      before.physics_steps = (before.training_actions + before.evaluation_actions) * env.task().steps_per_action();
    }
    trainer.resume = checkpoints.resume->progress;
  }
  RunRecorder recorder(spec, result, before.passing_since);
  if (trainer.resume && trainer.resume->learner_start != recorder.attempt_start()) {
    throw InputError("", checkpoints.resume_path + ": the checkpoint's learner began after trial " +
                             std::to_string(trainer.resume->learner_start) + " but its last restart was after " +
                             std::to_string(recorder.attempt_start()) + " (a checkpoint of two moments)");
  }
  qcon::TrainerCallbacks callbacks;
  callbacks.on_trial = [&](const qcon::TrialInfo& info) {
    recorder.trial(info);
    if (progress) progress(result.rows.back().trial);
  };
  callbacks.on_evaluation = [&](const qcon::EvaluationInfo& e) { recorder.evaluation(e, agent); };
  bool restarting = false;
  callbacks.stop = [&](const qcon::TrialInfo& info) {
    if (spec.stop_when_learned && spec.measure == Measure::stable && result.stable_learned >= 0) return true;
    restarting = recorder.stalled(info.trial + 1);
    return restarting;
  };
  const auto counters = [&] {
    return RunCounters{.training_actions = before.training_actions + env.actions(),
                       .evaluation_actions = before.evaluation_actions + evaluation_env.actions(),
                       .solver_warnings = before.solver_warnings + env.task().simulation().solver_warnings() +
                                          evaluation_env.task().simulation().solver_warnings(),
                       .physics_steps = before.physics_steps +
                                        static_cast<long long>(env.task().simulation().solver_steps() +
                                                               evaluation_env.task().simulation().solver_steps()),
                       .passing_since = recorder.passing_since()};
  };
  if (!checkpoints.path.empty()) {
    trainer.checkpoint_every = checkpoints.every;
    callbacks.on_checkpoint = [&](const qcon::TrainerProgress& p) {
      qcon::save_checkpoint(checkpoints.path, p, agent, checkpoints.identity, progress_payload(result, counters()));
    };
  }
  // a stalled attempt: fresh nets and a fresh stream of starts and exploration, the trials and the evaluation
  // starts going on as they were
  const auto start_again = [&](const qcon::TrainerProgress& done) {
    recorder.restart(done.trials);
    const std::uint64_t seed = restart_seed(spec.seed, static_cast<int>(result.restarts.size()));
    agent = qcon::QconAgent(run_agent_config(spec, model->mechanism()), seed);
    trainer.resume = qcon::TrainerProgress{
        done.trials, done.steps, done.first_success_trial, done.all_passed_after, qcon::Rng(seed).state(), done.trials};
  };
  // a run resumed with a higher cap than it was saved at may be due a restart at once
  if (trainer.resume && recorder.stalled(trainer.resume->trials)) start_again(*trainer.resume);
  qcon::TrainingSummary summary;
  try {
    summary = qcon::train(env, agent, trainer, callbacks, &evaluation_env);
    while (restarting) {
      restarting = false;
      start_again({summary.trials, summary.steps, summary.first_success_trial, summary.all_passed_after, {}, 0});
      summary = qcon::train(env, agent, trainer, callbacks, &evaluation_env);
    }
  } catch (const qcon::Divergence& e) {
    if (spec.divergence_is_outcome) return diverged_result(std::move(result), recorder, agent, counters());
    char alpha[32];
    std::snprintf(alpha, sizeof alpha, "%g", spec.agent.learning_rate);
    throw InstabilityError(std::string(e.what()) + " in trial " + std::to_string(result.rows.size() + 1) + " of seed " +
                           std::to_string(spec.seed) + " (learning rate alpha " + alpha +
                           "; a lower alpha, or an advantage closer to 1, keeps it finite)");
  }
  result.trials = summary.trials;
  result.first_full_trial = summary.first_success_trial;
  result.greedy_learned = summary.all_passed_after;
  take_counters(result, counters());
  if (spec.keep_candidates > 0) {
    keep_best_candidate(model, spec, std::move(recorder.candidates()), agent, summary.trials, result);
    return result;
  }
  result.agent.emplace(std::move(agent));
  return result;
}

int evaluation_pass_count(const RunSpec& spec) noexcept {
  return spec.measure == Measure::stable ? spec.stable_pass : spec.evaluation_starts;
}

std::uint64_t restart_seed(std::uint64_t seed, int restart) noexcept {
  return seed + static_cast<std::uint64_t>(restart) * 0xBF58476D1CE4E5B9ull;
}

int fresh_successes(LabyrinthEnvironment& env, const RunSpec& spec, qcon::QconAgent& agent, int starts,
                    std::uint64_t seed, int at_least) {
  qcon::Rng draws(evaluation_seed(seed));
  int successes = 0;
  for (int i = 0; i < starts && successes + starts - i >= at_least; ++i) {
    if (task_success(spec, qcon::play_greedy(env, agent, spec.max_steps, draws))) ++successes;
  }
  return successes;
}

bool task_success(const RunSpec& spec, const qcon::TrialInfo& play) {
  if (spec.task.area >= 0) return play.terminal && static_cast<TaskEnd>(play.reason) == TaskEnd::subgoal;
  return !play.terminal && play.steps >= spec.max_steps;
}

int last_evaluation_successes(const RunSpec& spec, const RunResult& result) {
  return static_cast<int>(std::count_if(result.last_evaluation.begin(), result.last_evaluation.end(),
                                        [&spec](const qcon::TrialInfo& play) { return task_success(spec, play); }));
}

std::optional<BestEvaluation> best_evaluation(const RunResult& result) {
  std::optional<BestEvaluation> best;
  for (const TrialRow& row : result.rows) {
    if (row.evaluation >= 0 && (!best || row.evaluation > best->passed))
      best = BestEvaluation{row.trial, row.evaluation};
  }
  return best;
}

bool agent_passes(const RunSpec& spec, const RunResult& result) {
  if (result.kept_successes < 0) return last_evaluation_successes(spec, result) >= spec.stable_pass;
  return static_cast<long long>(result.kept_successes) * spec.evaluation_starts >=
         static_cast<long long>(spec.stable_pass) * spec.keep_starts;
}

std::string curve_csv(const RunResult& result) {
  std::string csv =
      "trial,starts,successes,success_rate,hole_plays,hole_mean_steps,success_plays,success_mean_steps,other_plays,"
      "other_mean_steps\n";
  char row[300];
  for (const CurvePoint& c : result.curve) {
    std::snprintf(row, sizeof row, "%lld,%d,%d,%.4f,%d,%.2f,%d,%.2f,%d,%.2f\n", c.trial, c.starts, c.success_plays,
                  c.starts > 0 ? static_cast<double>(c.success_plays) / c.starts : 0.0, c.hole_plays, c.hole_mean_steps,
                  c.success_plays, c.success_mean_steps, c.other_plays, c.other_mean_steps);
    csv += row;
  }
  return csv;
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
