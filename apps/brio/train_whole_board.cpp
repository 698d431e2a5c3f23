// brio train --whole-board: the flat learner, one QCON over the whole board with CyberRunner's observation, progress
// reward and shortcut rule, saved with its task record and the board task it played (brio play replays it)
#include "train_options.hpp"

#include "task_record.hpp"
#include "whole_board.hpp"

#include <brio/data_files.hpp>
#include <brio/physics_params.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

// the refusals of options the flat learner does not take, and the output checks, before any time is spent
void require_whole_board_command(const TrainOptions& o, const Maze& maze) {
  for (const auto& [option, given] :
       std::vector<std::pair<std::string, bool>>{{"--area", o.command->count("--area") > 0},
                                                 {"--all-areas", o.all_areas},
                                                 {"--log", !o.log.empty()},
                                                 {"--curve", !o.curve.empty()},
                                                 {"--run-dir", !o.run_dir.empty()},
                                                 {"--checkpoint", !o.checkpoint.empty()},
                                                 {"--resume", !o.resume.empty()},
                                                 {"--random-policy", o.random_trials > 0},
                                                 {"--keep-going", o.keep_going},
                                                 {"--random-start", o.random_start},
                                                 {"--measure", o.command->count("--measure") > 0}}) {
    if (given) {
      throw UsageError(option + ": not with --whole-board, which trains one QCON over the whole board to the trial " +
                       "cap and writes it to --out");
    }
  }
  if (maze.path().size() < 2 || !maze.goal()) {
    throw UsageError("--whole-board: maze '" + maze.name() + "' has no marked path and goal to play to");
  }
  require_writable_outputs({{"--out", o.out}});
  require_distinct_files(
      {{"--maze", resolve_maze_path(o.spec.maze).string()}, {"--urdf", app::mechanism_input(o.urdf)}},
      {{"--out", o.out}});
}

// an evaluation's plays counted by how they ended, with their mean length and reward
nlohmann::json evaluation_json(const qcon::EvaluationInfo& e) {
  int goals = 0, holes = 0, shortcuts = 0, cut = 0;
  for (const qcon::TrialInfo& p : e.plays) {
    const auto end = static_cast<BoardEnd>(p.reason);
    if (!p.terminal) {
      ++cut;
    } else if (end == BoardEnd::goal) {
      ++goals;
    } else if (end == BoardEnd::hole) {
      ++holes;
    } else if (end == BoardEnd::shortcut) {
      ++shortcuts;
    }
  }
  return {{"after_trials", e.after_trials},
          {"plays", e.trials},
          {"goals", goals},
          {"holes", holes},
          {"shortcuts", shortcuts},
          {"cut_off", cut},
          {"mean_steps", e.mean_steps},
          {"mean_reward", e.mean_reward}};
}

}  // namespace

int run_whole_board(TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism) {
  require_whole_board_command(o, maze);
  learning::RunSpec& spec = o.spec;
  // greedy play is cut off after 240 s, as brio play's and brio plan's episodes
  const BoardTaskConfig task =
      learning::whole_board_task(spec, maze, static_cast<int>(std::lround(240.0 / spec.task.action_period)));
  PhysicsParams physics = with_steps_dividing(spec.physics, task.control_period);
  spec.physics = physics;
  const BoardMechanism run_mechanism = learning::with_servo_rate(mechanism, spec.servo_rate);
  const ModelPtr model = make_model(maze, run_mechanism, physics);
  Progress progress("train (whole board)", show_progress(o.json));
  const auto start = std::chrono::steady_clock::now();
  learning::WholeBoardResult r = learning::train_whole_board(model, spec, task, [&](long long trial) {
    progress.update(static_cast<double>(trial) / static_cast<double>(spec.max_trials));
  });
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spec.agent = r.agent->config();
  qcon::AgentMetadata metadata = learning::to_metadata(learning::make_task_record(spec, maze, mechanism));
  for (auto& kv : learning::whole_board_metadata(task)) metadata.push_back(std::move(kv));
  if (!o.out.empty()) qcon::save_agent(*r.agent, o.out, metadata);
  int best_goals = 0;
  for (const qcon::EvaluationInfo& e : r.evaluations) best_goals = std::max(best_goals, e.passed);
  if (o.json) {
    nlohmann::json j;
    j["maze"] = maze.name();
    j["whole_board"] = true;
    j["seed"] = spec.seed;
    j["trials"] = r.trials;
    j["max_steps"] = spec.max_steps;
    j["control_period_s"] = task.control_period;
    j["action_step_deg"] = task.action_step_deg;
    j["progress_reward_per_m"] = task.progress_reward;
    j["first_goal_trial"] = r.first_goal_trial < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.first_goal_trial);
    j["best_trial_progress"] = r.best_trial_progress;
    nlohmann::json evaluations = nlohmann::json::array();
    for (const qcon::EvaluationInfo& e : r.evaluations) evaluations.push_back(evaluation_json(e));
    j["evaluations"] = evaluations;
    if (r.kept_goals >= 0) {
      nlohmann::json judged = nlohmann::json::array();
      for (const auto& [after, goals] : r.judged) judged.push_back({{"after_trials", after}, {"goals", goals}});
      j["kept"] = {{"after_trials", r.kept_after},
                   {"goals", r.kept_goals},
                   {"episodes", spec.keep_starts},
                   {"judging_seed", learning::keep_judging_seed(spec.seed)},
                   {"judged", judged}};
    }
    j["actions"] = r.actions;
    j["evaluation_actions"] = r.evaluation_actions;
    j["played_s"] = static_cast<double>(r.actions) * task.control_period;
    j["wall_seconds"] = seconds;
    if (!o.out.empty()) j["agent"] = o.out;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("whole board of %s, seed %llu: %lld trials, %lld actions (%.2f h of play) in %.1f s\n",
                maze.name().c_str(), static_cast<unsigned long long>(spec.seed), r.trials, r.actions,
                static_cast<double>(r.actions) * task.control_period / 3600.0, seconds);
    std::printf("farthest learning trial: %.1f %% of the path; first trial at the goal: %s\n",
                100.0 * r.best_trial_progress,
                r.first_goal_trial < 0 ? "none" : std::to_string(r.first_goal_trial).c_str());
    if (!r.evaluations.empty()) {
      std::printf("%zu greedy evaluations of %d starts: at most %d reached the goal\n", r.evaluations.size(),
                  spec.evaluation_starts, best_goals);
    }
    if (r.kept_goals >= 0) {
      std::printf("kept: the agent after trial %lld, at the goal in %d of %d judging episodes\n", r.kept_after,
                  r.kept_goals, spec.keep_starts);
    }
    if (!o.out.empty())
      std::printf("agent written to %s (brio play --agent %s plays it)\n", o.out.c_str(), o.out.c_str());
  }
  return exit_ok;
}

}  // namespace brio::cli
