// brio train: train one QCON on the two holes problem or one area of a maze.
#include "train_options.hpp"

#include "committee_training.hpp"
#include "learning_errors.hpp"
#include "default_sets.hpp"
#include "parameters.hpp"
#include "run_checkpoint.hpp"
#include "file_lock.hpp"
#include "run_folder.hpp"
#include "task_record.hpp"
#include "work_pool.hpp"
#include "training.hpp"
#include "whole_board.hpp"

#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

using learning::RunSpec;

// the default set of the run's kind of task and learner, with the values typed as flags (--maze, --area, --seed,
// --trials, --steps, --eval-starts), then each parameter flag and --set on top, each changing its own value only
void apply_options(TrainOptions& o) {
  const RunSpec& typed = o.spec;
  if (o.whole_board && o.command->count("--learner") > 0) {
    throw UsageError("--learner: not with --whole-board, whose learner is the lasting one with the whole board's set");
  }
  RunSpec defaults = o.whole_board ? learning::default_whole_board_spec()
                                   : learning::default_run_spec(learning::task_kind(typed.task.area, o.all_areas),
                                                                learning::learner_from_string(o.learner));
  defaults.maze = typed.maze;
  defaults.task.area = typed.task.area;
  defaults.seed = typed.seed;
  // the whole board has its own counts; a typed flag replaces them
  const auto typed_or_default = [&o](const char* flag, auto typed_value, auto default_value) {
    return !o.whole_board || o.command->count(flag) > 0 ? typed_value : default_value;
  };
  defaults.max_trials = typed_or_default("--trials", typed.max_trials, defaults.max_trials);
  defaults.max_steps = typed_or_default("--steps", typed.max_steps, defaults.max_steps);
  defaults.evaluation_starts = typed_or_default("--eval-starts", typed.evaluation_starts, defaults.evaluation_starts);
  o.spec = std::move(defaults);
  for (const learning::Parameter& p : learning::parameters()) {
    if (p.name == "maze" || o.command->count("--" + p.name) == 0) continue;
    const std::string& value = o.flags[p.name];
    try {
      learning::apply_parameter(o.spec, p.name, value);
    } catch (const learning::InputError& e) {
      // named by the flag the user typed; a refusal of the parse quotes the value already
      throw UsageError("--" + p.name + (e.input() == p.name ? "" : " " + value) + ": " + e.detail());
    }
  }
  RunSpec& s = o.spec;
  if (o.random_start) s.task.random_start = true;
  learning::apply_settings(s, o.settings);
  learning::validate_run_limits(s);
  if (o.checkpoint_every < 1 || o.checkpoint_every > 1000000) {
    throw UsageError("--checkpoint-every: expected 1 to 1000000 trials");
  }
  if (o.command->count("--checkpoint-every") > 0 && o.checkpoint.empty() && o.resume.empty()) {
    throw UsageError("--checkpoint-every: needs --checkpoint F (or --resume F) to write to");
  }
  if (o.overwrite_checkpoint && o.checkpoint.empty()) {
    throw UsageError("--overwrite-checkpoint: needs --checkpoint F, the file it lets the run replace");
  }
  if (o.random_trials > 0 && (!o.checkpoint.empty() || !o.resume.empty())) {
    throw UsageError("--random-policy: learns nothing, so it takes no --checkpoint or --resume");
  }
  for (const auto& [option, path] :
       {std::pair{"--out", o.out}, {"--log", o.log}, {"--curve", o.curve}, {"--run-dir", o.run_dir}}) {
    if (o.random_trials > 0 && !path.empty()) {
      throw UsageError("--random-policy: learns nothing, so it takes no " + std::string(option) +
                       " (it prints its counts, or --json)");
    }
  }
  if (s.keep_candidates > 0 && (!o.checkpoint.empty() || !o.resume.empty())) {
    throw UsageError(
        "keep=best: its candidate agents are not kept in checkpoints, so it takes no --checkpoint or "
        "--resume");
  }
  if (o.command->count("--random-policy") > 0 && o.random_trials < 1) {
    throw UsageError("--random-policy: expected a number of trials >= 1");
  }
  s.stop_when_learned = !o.keep_going;
  s.measure = learning::measure_from_string(o.measure);
  if (!o.whole_board && s.measure == learning::Measure::stable && s.evaluation_starts < s.stable_pass) {
    throw UsageError("--eval-starts: the stable measure needs " + std::to_string(s.stable_pass) +
                     " successes per evaluation, so at least as many starts (or --measure first-pass)");
  }
  s.curve = !o.curve.empty();
}

// a checkpoint file: a regular file no larger than a checkpoint of this run can be, parsed with file and line in
// every error
qcon::TrainingCheckpoint load_checkpoint_file(const std::string& path, const learning::RunSpec& spec,
                                              const qcon::QconConfig& agent) {
  if (!std::filesystem::exists(path)) throw UsageError("--resume " + path + ": no such checkpoint file");
  const std::size_t bound = learning::checkpoint_bytes_bound(spec, agent);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > bound) {
    throw UsageError("--resume " + path + ": " + std::to_string(size) + " bytes, more than a checkpoint of this run " +
                     "can hold (" + std::to_string(bound) + " bytes at most); not a checkpoint of this run");
  }
  return qcon::parse_checkpoint(app::read_text_file(path, bound), path);
}

// throws UsageError unless --checkpoint path may be written: absent, or the file --resume continues; a checkpoint
// of this run or of another, or any other file, is replaced only with --overwrite-checkpoint
void require_checkpoint_free(const std::string& path, const std::string& resume, const qcon::AgentMetadata& identity,
                             long long max_trials) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return;
  if (!resume.empty() && std::filesystem::equivalent(path, resume, ec)) return;
  const std::string refused = "--checkpoint " + path + ": ";
  const std::string ask = "; give another file, or --overwrite-checkpoint to replace it";
  std::optional<qcon::TrainingCheckpoint> saved;
  try {
    saved.emplace(qcon::parse_checkpoint(app::read_text_file(path, qcon::max_checkpoint_file_bytes), path));
  } catch (const std::exception&) {
    throw UsageError(refused + "exists and is not a readable checkpoint" + ask);
  }
  try {
    // the identity alone: a finished run's checkpoint is still this run's
    learning::require_same_run(saved->metadata, identity, path, saved->progress.trials,
                               std::max(max_trials, saved->progress.trials + 1));
  } catch (const learning::InputError&) {
    throw UsageError(refused + "holds the checkpoint of another run (at trial " +
                     std::to_string(saved->progress.trials) + ")" + ask);
  }
  throw UsageError(refused + "holds this run's checkpoint at trial " + std::to_string(saved->progress.trials) +
                   "; --resume " + path + " continues it, --overwrite-checkpoint starts the run again");
}

// --random-policy N: the baseline, a uniformly random policy that learns nothing
int run_random_policy(const TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism) {
  const learning::RandomPolicyResult b = learning::random_policy(maze, mechanism, o.spec, o.random_trials);
  if (o.json) {
    nlohmann::json j;
    j["maze"] = maze.name();
    j["random_policy_trials"] = b.trials;
    j["survived"] = b.survived;
    j["mean_steps"] = b.mean_steps;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("random policy on %s: %d of %d trials lasted %d actions (%.1f %%), %.1f actions on average\n",
                maze.name().c_str(), b.survived, b.trials, o.spec.max_steps, 100.0 * b.survived / b.trials,
                b.mean_steps);
  }
  return exit_ok;
}

// the outputs of one run checked before the time is spent: folders, kinds, collisions and the run folder
void require_run_outputs(const TrainOptions& o, const std::string& checkpoint) {
  if (!o.run_dir.empty()) {
    app::require_replaceable_folder("--run-dir", o.run_dir, {"agent.qcon", "log.csv", "curve.csv", "result.json"},
                                    {{"--maze", resolve_maze_path(o.spec.maze).string()},
                                     {"--urdf", app::mechanism_input(o.urdf)},
                                     {"--resume", o.resume},
                                     {"--checkpoint", o.checkpoint},
                                     {"--out", o.out},
                                     {"--log", o.log},
                                     {"--curve", o.curve}});
  }
  require_writable_outputs({{"--out", o.out}, {"--log", o.log}, {"--curve", o.curve}, {"--checkpoint", checkpoint}});
  require_distinct_files(
      {{"--maze", resolve_maze_path(o.spec.maze).string()}, {"--urdf", app::mechanism_input(o.urdf)}},
      {{"--out", o.out}, {"--log", o.log}, {"--curve", o.curve}, {"--checkpoint", o.checkpoint}});
  require_distinct_files({{"--resume", o.resume}}, {{"--out", o.out}, {"--log", o.log}, {"--curve", o.curve}});
}

// what brio train --json prints, and --run-dir keeps as result.json
nlohmann::json result_json(const TrainOptions& o, const Maze& maze, const learning::RunResult& r, double seconds) {
  const auto known = [](long long v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); };
  nlohmann::json j;
  j["maze"] = maze.name();
  j["area"] = o.spec.task.area;
  j["seed"] = o.spec.seed;
  j["trials"] = r.trials;
  j["first_full_trial"] = known(r.first_full_trial);
  j["greedy_learned_trial"] = known(r.greedy_learned);
  j["measure"] = o.measure;
  j["learner"] = o.learner;
  j["stable_learned_trial"] = known(r.stable_learned);
  nlohmann::json plays = nlohmann::json::array();
  for (const auto& p : r.last_evaluation) {
    plays.push_back({{"steps", p.steps},
                     {"end", p.terminal ? to_string(static_cast<TaskEnd>(p.reason)) : "cut_off"},
                     {"reward", p.total_reward}});
  }
  j["last_evaluation"] = plays;
  const auto best = learning::best_evaluation(r);
  j["best_evaluation"] = best ? nlohmann::json{{"after_trials", best->after_trials},
                                               {"successes", best->passed},
                                               {"starts", o.spec.evaluation_starts}}
                              : nlohmann::json(nullptr);
  if (o.spec.restart_after > 0) j["restarts"] = r.restarts;
  if (r.kept_successes >= 0) {
    j["kept"] = {{"after_trials", r.kept_after},
                 {"successes", r.kept_successes},
                 {"starts", o.spec.keep_starts},
                 {"judging_seed", learning::keep_judging_seed(o.spec.seed)}};
  }
  j["actions"] = r.actions;
  j["physics_steps"] = r.physics_steps;
  j["solver_warnings"] = r.solver_warnings;
  j["wall_seconds"] = seconds;
  if (!o.out.empty()) j["agent"] = o.out;
  if (!o.log.empty()) j["log"] = o.log;
  if (!o.run_dir.empty()) j["run_dir"] = o.run_dir;
  return j;
}

// "best evaluation: 8 of 10 starts after trial 340", or that none ran
std::string best_evaluation_text(const TrainOptions& o, const learning::RunResult& r) {
  const auto best = learning::best_evaluation(r);
  if (!best) return "no greedy evaluation ran (none runs before a trial lasts, with --measure first-pass)";
  return "best evaluation: " + std::to_string(best->passed) + " of " + std::to_string(o.spec.evaluation_starts) +
         " starts" + (o.spec.measure == learning::Measure::first_pass ? " before the first failure" : "") +
         " after trial " + std::to_string(best->after_trials);
}

// what brio train prints as text
void print_result(const TrainOptions& o, const Maze& maze, const learning::RunResult& r, double seconds) {
  std::printf("maze %s%s, seed %llu: %lld trials\n", maze.name().c_str(),
              o.spec.task.area >= 0 ? (", area " + std::to_string(o.spec.task.area)).c_str() : "",
              static_cast<unsigned long long>(o.spec.seed), r.trials);
  if (r.first_full_trial > 0) {
    std::printf("first trial lasting %d actions: %lld\n", o.spec.max_steps, r.first_full_trial);
  } else {
    std::printf("no trial lasted %d actions\n", o.spec.max_steps);
  }
  const char* success = o.spec.task.area >= 0 ? "reaches the subgoal" : "lasts the trial";
  if (r.greedy_learned > 0) {
    std::printf("greedy policy %s from %d of %d starts after trial %lld\n", success, o.spec.evaluation_starts,
                o.spec.evaluation_starts, r.greedy_learned);
  } else {
    std::printf("the greedy policy never %s from all %d starts\n", success, o.spec.evaluation_starts);
  }
  if (!r.restarts.empty()) {
    std::string after;
    for (const long long t : r.restarts) after += (after.empty() ? "" : ", ") + std::to_string(t);
    std::printf("restarted with fresh nets after trials %s (no evaluation passed %d of %d for %d trials)\n",
                after.c_str(), learning::evaluation_pass_count(o.spec), o.spec.evaluation_starts, o.spec.restart_after);
  }
  if (o.spec.measure == learning::Measure::stable) {
    if (r.stable_learned > 0) {
      std::printf("stable: learnt at trial %lld (every evaluation of the next %d trials passed %d of %d)\n",
                  r.stable_learned, o.spec.stable_window, o.spec.stable_pass, o.spec.evaluation_starts);
    } else {
      std::printf("stable: not learnt within %lld trials; %s\n", r.trials, best_evaluation_text(o, r).c_str());
    }
  } else if (r.greedy_learned <= 0) {
    std::printf("first-pass: not learnt within %lld trials; %s\n", r.trials, best_evaluation_text(o, r).c_str());
  }
  if (r.kept_successes >= 0) {
    std::printf("kept: the agent after trial %lld, %s from %d of %d fresh starts\n", r.kept_after, success,
                r.kept_successes, o.spec.keep_starts);
  }
  std::printf("%lld actions, %lld physics steps in %.2f s (%.0f steps/s)\n", r.actions, r.physics_steps, seconds,
              static_cast<double>(r.physics_steps) / seconds);
}

// one QCON trained, checkpointed into --checkpoint and resumed from --resume; its outputs written
int run_one(TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism) {
  // --resume F keeps checkpointing into F unless --checkpoint names another file
  const std::string checkpoint = o.checkpoint.empty() ? o.resume : o.checkpoint;
  require_run_outputs(o, checkpoint);
  const learning::TaskRecord record = learning::make_task_record(o.spec, maze, mechanism);
  learning::RunCheckpoints checkpoints;
  checkpoints.path = checkpoint;
  checkpoints.every = o.checkpoint_every;
  checkpoints.identity = learning::checkpoint_identity(record, learning::run_agent_config(o.spec, record.mechanism));
  // held for the run: no second command writes or resumes the same checkpoint meanwhile
  std::optional<app::FileLock> checkpoint_lock;
  if (!checkpoint.empty()) checkpoint_lock.emplace(o.checkpoint.empty() ? "--resume" : "--checkpoint", checkpoint);
  if (!o.checkpoint.empty() && !o.overwrite_checkpoint) {
    require_checkpoint_free(o.checkpoint, o.resume, checkpoints.identity, o.spec.max_trials);
  }
  std::optional<qcon::TrainingCheckpoint> resumed;
  if (!o.resume.empty()) {
    resumed.emplace(load_checkpoint_file(o.resume, o.spec, learning::run_agent_config(o.spec, record.mechanism)));
    learning::require_same_run(resumed->metadata, checkpoints.identity, o.resume, resumed->progress.trials,
                               o.spec.max_trials);
    learning::require_same_run(learning::checkpoint_identity(record, resumed->agent.config()), checkpoints.identity,
                               o.resume, resumed->progress.trials, o.spec.max_trials);
    checkpoints.resume = &*resumed;
    checkpoints.resume_path = o.resume;
  }
  Progress progress("train", show_progress(o.json));
  const auto start = std::chrono::steady_clock::now();
  const learning::RunResult r = learning::run_training(
      maze, mechanism, o.spec,
      [&](long long trial) { progress.update(static_cast<double>(trial) / static_cast<double>(o.spec.max_trials)); },
      checkpoints);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json j = result_json(o, maze, r, seconds);
  if (!o.log.empty()) write_file_atomically(o.log, learning::trial_log_csv(r));
  if (!o.curve.empty()) write_file_atomically(o.curve, learning::curve_csv(r));
  if (!o.out.empty()) learning::save_trained_agent(o.out, *r.agent, record);
  if (!o.run_dir.empty()) {
    app::write_folder_atomically(o.run_dir,
                                 {{"agent.qcon", qcon::format_agent(*r.agent, learning::to_metadata(record))},
                                  {"log.csv", learning::trial_log_csv(r)},
                                  {"curve.csv", learning::curve_csv(r)},
                                  {"result.json", j.dump(2) + "\n"}});
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_result(o, maze, r, seconds);
  }
  return exit_ok;
}

int run(TrainOptions& o) {
  apply_options(o);
  const Maze maze = load_maze_by_name(o.spec.maze);
  const BoardMechanism mechanism = load_board_mechanism(resolve_mechanism_path(o.urdf));
  learning::require_area(maze, o.spec.task.area);
  for (const char* option :
       {"--handover-rounds", "--handover-check", "--handover-check-actions", "--handover-play-actions",
        "--handover-from", "--polish-rounds", "--polish-pick", "--speed-rounds", "--committees", "--area-seeds"}) {
    if (!o.all_areas && o.command->count(option) > 0) throw UsageError(std::string(option) + ": only with --all-areas");
  }
  if (o.whole_board) return run_whole_board(o, maze, mechanism);
  if (o.all_areas) o.spec.task.area = 0;
  learning::resolve_inputs(o.spec, maze, o.all_areas);
  if (o.all_areas) return run_all_areas(o, maze, mechanism);
  if (o.random_trials > 0) return run_random_policy(o, maze, mechanism);
  return run_one(o, maze, mechanism);
}

}  // namespace

void add_train_command(CLI::App& app, int& exit_code) {
  static TrainOptions o;
  auto* c = app.add_subcommand("train", "Train one QCON on the two holes problem or one area of a maze");
  o.command = c;
  c->add_option("--maze", o.spec.maze, learning::find_parameter("maze")->help);
  c->add_option("--area", o.spec.task.area, "area index to train on (default: the whole field, no subgoal)");
  c->add_flag("--all-areas", o.all_areas,
              "train one QCON per area of the maze, in parallel, and write them as one committee file (--out) that "
              "brio play plays from start to goal");
  c->add_flag(
      "--whole-board", o.whole_board,
      "train one QCON over the whole board instead of areas (the flat learner: CyberRunner's observation of "
      "the ball, plate angles, next five path points and progress, a reward for progress along the path, the "
      "shortcut rule; the thesis's four actions) and write it to --out, which brio play plays; its defaults: "
      "the area set with architecture=single-net teacher=0 progress-reward=26 alpha=0.01 keep=best:3:30, --steps "
      "9600, --eval-starts 5 every 50 trials (docs/learning.md)");
  c->add_option("--jobs", o.jobs, "with --all-areas: areas trained at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--handover-rounds", o.handover_rounds,
                "with --all-areas: rounds in which the committee plays the board and every area that lost the ball "
                "trains again with the states it took control in as half of its starts, kept if it then loses it "
                "less; the committee of the round that reached the goal most often is kept (default " +
                    std::to_string(learning::CommitteeOptions{}.handover_rounds) +
                    "; 0: each area on its own starts only)")
      ->check(CLI::Range(0, 30));
  c->add_option("--handover-check", o.handover_check,
                "with --all-areas: on trains the areas from the last to the first, and an area's ball reaching its "
                "subgoal counts only if the next area's trained policy then keeps it out of holes and in its area "
                "for --handover-check-actions actions (default on; off: all areas at once, every subgoal reach "
                "counts)")
      ->check(CLI::IsMember({"on", "off"}));
  c->add_option("--polish-rounds", o.polish_rounds,
                "with --all-areas: after the hand-over rounds, rounds that each retrain only the area losing the most "
                "balls in the best committee's play, keeping the committee it makes if it reaches the goal more often "
                "(default " +
                    std::to_string(learning::CommitteeOptions{}.polish_rounds) + "; none when --handover-rounds is 0)")
      ->check(CLI::Range(0, 100));
  c->add_option(
       "--speed-rounds", o.speed_rounds,
       "with --all-areas: after the polish rounds, if the best committee reached the goal in every "
       "episode of its play, rounds that each retrain only its slowest area (the longest mean time in control) "
       "and keep the committee it makes if it loses no goal and its mean time to the goal is less, both played "
       "on the same episodes (default " +
           std::to_string(learning::CommitteeOptions{}.speed_rounds) + "; docs/results.md section S27)")
      ->check(CLI::Range(0, 100));
  c->add_option("--polish-pick", o.polish_pick,
                "with --all-areas and --area-seeds above 1: which of a polish round's seed runs is kept: area, the "
                "one succeeding from the most of the area's fresh starts; board, the one whose committee reaches the "
                "goal most often in the round's play (default " +
                    o.polish_pick + ")")
      ->check(CLI::IsMember({"area", "board"}));
  c->add_option("--handover-from", o.handover_from,
                "with --all-areas: last starts every hand-over round from the committee of the round just before, best "
                "from that of the round that reached the goal most often so far (default last)")
      ->check(CLI::IsMember({"best", "last"}));
  c->add_option("--handover-play-actions", o.handover_play_actions,
                "with --all-areas: actions before a whole-board episode of the hand-over rounds or of judging "
                "--committees is cut off (default " +
                    std::to_string(learning::BoardPlayConfig{}.max_actions) + ", as brio play)");
  c->add_option("--handover-check-actions", o.handover_check_actions,
                "with --all-areas and --handover-check on: actions the next area's policy must keep a handed-over "
                "ball out of holes and in its area for, unless it reaches its own subgoal sooner (default " +
                    std::to_string(learning::default_handover_check_actions) + ")")
      ->check(CLI::Range(1, 100000));
  c->add_option("--committees", o.committees,
                "with --all-areas: train this many committees, from --seed, --seed + 1, ..., judge each on " +
                    std::to_string(learning::judging_episodes) +
                    " whole-board episodes of its own start noise and keep the one with the most goals (default 1)")
      ->check(CLI::Range(1, 100));
  c->add_option("--area-seeds", o.area_seeds,
                "with --all-areas: train each area from this many seeds (its own, then + " +
                    std::to_string(learning::area_seed_stride) + " each), judge each seed's agent on the same " +
                    std::to_string(learning::area_seed_starts) +
                    " fresh starts and keep the most successful (default 1)")
      ->check(CLI::Range(1, 100));
  c->add_option("--seed", o.spec.seed, "seed of the weights, starts and exploration (default 1)")
      ->check(app::seed_validator());
  for (const learning::Parameter& p : learning::parameters()) {
    if (p.name == "maze") continue;
    c->add_option("--" + p.name, o.flags[p.name], p.help + (p.unit == "-" ? "" : " [" + p.unit + "]"))
        ->type_name(p.syntax);
  }
  c->add_option("--set", o.settings, "NAME=VALUE for any parameter below (repeatable)");
  c->add_option("--trials", o.spec.max_trials, "trial cap (default 1000)");
  c->add_option("--steps", o.spec.max_steps, "actions per trial before it is cut off (default 600)");
  c->add_option("--eval-starts", o.spec.evaluation_starts,
                "greedy evaluation starts (default 10; at least 9 with --measure stable)");
  c->add_flag("--random-start", o.random_start, "start training trials anywhere in the area (as --start random)");
  c->add_flag("--keep-going", o.keep_going, "train to the trial cap even after the greedy policy has learnt");
  c->add_option("--measure", o.measure,
                "what learnt means and where training stops: stable (default) or first-pass (docs/learning.md)");
  c->add_option("--learner", o.learner,
                "lasting (default) or thesis: the learning settings the parameters below start from "
                "(docs/learning.md)");
  c->add_option("--curve", o.curve, "evaluate every 10th trial for the whole run and write the learning curve here");
  c->add_option("--out", o.out, "write the trained agent and its task record here (docs/agent-format.md)");
  c->add_option("--log", o.log, "write the per-trial CSV here (columns in docs/learning.md)");
  c->add_option("--run-dir", o.run_dir,
                "write agent.qcon, log.csv, curve.csv and result.json into this folder, all or none (it replaces a "
                "folder an earlier --run-dir wrote, and nothing else)");
  c->add_option("--checkpoint", o.checkpoint,
                "save the run's complete state here every --checkpoint-every trials, to continue it with --resume");
  c->add_option("--checkpoint-every", o.checkpoint_every, "trials between checkpoints (default 50)");
  c->add_flag("--overwrite-checkpoint", o.overwrite_checkpoint,
              "let --checkpoint replace an existing file (another run's checkpoint, or this run's without --resume) at "
              "the run's first checkpoint");
  c->add_option("--resume", o.resume,
                "continue the run saved in this checkpoint (the same options; --trials may be larger); it goes on "
                "checkpointing there unless --checkpoint names another file");
  c->add_option("--urdf", o.urdf,
                "board mechanism: a URDF file, or thesis (the default: +-3 deg, 60 deg/s) or real (the real board: +-8 "
                "deg, XL330-M077-T servos; docs/physics.md)");
  c->add_option("--random-policy", o.random_trials,
                "run this many trials of a uniformly random policy instead of learning (the task's baseline)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->footer(learning::parameters_help());
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
