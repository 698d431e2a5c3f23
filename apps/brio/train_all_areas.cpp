// brio train --all-areas: one QCON per area of the maze, in parallel, saved as one committee file with the record of
// how it was made (the rounds' plays, every area's run)
#include "train_options.hpp"

#include "task_record.hpp"
#include "training.hpp"
#include "work_pool.hpp"

#include <brio/data_files.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

// the refusals of options a committee does not take, and the output checks, before any time is spent
void require_committee_command(const TrainOptions& o, const Maze& maze) {
  for (const auto& [option, given] :
       std::vector<std::pair<std::string, bool>>{{"--area", o.command->count("--area") > 0},
                                                 {"--log", !o.log.empty()},
                                                 {"--curve", !o.curve.empty()},
                                                 {"--run-dir", !o.run_dir.empty()},
                                                 {"--checkpoint", !o.checkpoint.empty()},
                                                 {"--resume", !o.resume.empty()},
                                                 {"--random-policy", o.random_trials > 0}}) {
    if (given) throw UsageError(option + ": not with --all-areas, which trains every area and writes one committee");
  }
  if (o.out.empty()) throw UsageError("--all-areas: --out names the committee file to write");
  if (maze.areas().empty()) {
    throw UsageError("--all-areas: maze '" + maze.name() + "' has no areas (brio maze regions M --out M2 adds them)");
  }
  require_writable_outputs({{"--out", o.out}});
  require_distinct_files(
      {{"--maze", resolve_maze_path(o.spec.maze).string()}, {"--urdf", app::mechanism_input(o.urdf)}},
      {{"--out", o.out}});
}

// one committee judged on its own whole-board episodes (--committees K)
struct JudgedCommittee {
  std::uint64_t seed = 0;
  learning::BoardSummary score;
};

// the committees of --committees K, trained from seed, seed + 1, ...: the kept one (the most goals in its judging
// play, then the most progress; the first on a tie), its seed, and every judged one
struct TrainedCommittees {
  learning::CommitteeRun kept;
  std::uint64_t seed = 0;
  std::vector<JudgedCommittee> judged;
};

TrainedCommittees train_committees(const TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism,
                                   const learning::CommitteeOptions& options) {
  Progress progress("train " + std::to_string(maze.areas().size()) + " areas", show_progress(o.json));
  std::optional<learning::CommitteeRun> run;
  std::uint64_t kept_seed = o.spec.seed;
  std::vector<JudgedCommittee> judged;
  learning::BoardSummary best;
  for (int c = 0; c < o.committees; ++c) {
    learning::RunSpec spec = o.spec;
    spec.seed = o.spec.seed + static_cast<std::uint64_t>(c);
    learning::CommitteeRun trained =
        learning::train_committee(maze, mechanism, spec, options, [&](long long done, long long total) {
          progress.update((static_cast<double>(c) + static_cast<double>(done) / static_cast<double>(total)) /
                          static_cast<double>(o.committees));
        });
    if (o.committees == 1) {
      run = std::move(trained);
      break;
    }
    const learning::BoardSummary score =
        learning::judge_committee(maze, mechanism, spec, trained.committee, o.handover_play_actions, options.jobs);
    judged.push_back({spec.seed, score});
    if (!run || score.goals > best.goals || (score.goals == best.goals && score.mean_progress > best.mean_progress)) {
      run = std::move(trained);
      best = score;
      kept_seed = spec.seed;
    }
  }
  progress.finish();
  return {std::move(*run), kept_seed, std::move(judged)};
}

// a known count or index, or null for -1 (not reached)
nlohmann::json known(long long v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); }

// --area-seeds: every seed an area trained from and its successes on the judging starts, in seed order (else null)
nlohmann::json seed_candidates(const learning::RunResult& r) {
  if (r.seed_candidates.empty()) return nullptr;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [seed, successes] : r.seed_candidates) out.push_back({{"seed", seed}, {"successes", successes}});
  return out;
}

// area k's run as the JSON's "areas" lists it
nlohmann::json area_json(const TrainOptions& o, const Maze& maze, std::size_t k, const learning::RunResult& r) {
  learning::RunSpec s = o.spec;
  s.task.area = static_cast<int>(k);
  return {{"area", k},
          {"name", maze.areas()[k].name},
          {"seed", r.seed},
          {"trials", r.trials},
          {"first_full_trial", known(r.first_full_trial)},
          {"greedy_learned_trial", known(r.greedy_learned)},
          {"stable_learned_trial", known(r.stable_learned)},
          {"last_evaluation_successes", learning::last_evaluation_successes(s, r)},
          {"last_evaluation_starts", static_cast<int>(r.last_evaluation.size())},
          {"kept_after_trials", known(r.kept_after)},
          {"kept_successes", known(r.kept_successes)},
          {"kept_starts", r.kept_successes < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.keep_starts)},
          {"seed_successes", known(r.seed_successes)},
          {"seed_candidates", seed_candidates(r)},
          {"seed_starts", r.seed_successes < 0 ? nlohmann::json(nullptr) : nlohmann::json(learning::area_seed_starts)}};
}

// a hand-over round's play as the JSON's "handover_round_plays" lists it
nlohmann::json round_json(const learning::HandoverRound& r) {
  return {{"round", r.number},
          {"from", r.from < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.from)},
          {"polish", r.polish},
          {"speed", r.speed},
          {"retrained", r.retrained},
          {"reverted", r.reverted},
          {"goals", r.goals},
          {"candidate_goals", r.candidate_goals},
          {"candidate_mean_goal_time_s", r.candidate_mean_goal_time_s},
          {"episodes", learning::handover_episodes},
          {"mean_progress", r.mean_progress},
          {"train_seconds", r.train_seconds},
          {"play_seconds", r.play_seconds}};
}

// what brio train --all-areas --json prints
nlohmann::json committee_json(const TrainOptions& o, const Maze& maze, const TrainedCommittees& t, int jobs,
                              double seconds) {
  const learning::CommitteeRun& run = t.kept;
  nlohmann::json areas = nlohmann::json::array();
  long long actions = 0, steps = 0;
  for (std::size_t k = 0; k < run.areas.size(); ++k) {
    areas.push_back(area_json(o, maze, k, run.areas[k]));
    actions += run.areas[k].actions;
    steps += run.areas[k].physics_steps;
  }
  nlohmann::json weak = nlohmann::json::array();
  for (const learning::WeakArea& w : learning::weak_areas(run, o.spec)) {
    weak.push_back({{"area", w.area},
                    {"name", maze.areas()[static_cast<std::size_t>(w.area)].name},
                    {"took", w.took},
                    {"lost", w.lost},
                    {"last_evaluation_successes", w.evaluation_successes},
                    {"last_evaluation_starts", w.evaluation_starts}});
  }
  nlohmann::json j;
  j["maze"] = maze.name();
  j["seed"] = o.spec.seed;
  j["committee"] = o.out;
  j["areas"] = areas;
  j["kept_play"] = run.kept_play.episodes > 0 ? nlohmann::json{{"round", run.kept_round},
                                                               {"episodes", run.kept_play.episodes},
                                                               {"goals", run.kept_play.goals},
                                                               {"mean_progress", run.kept_play.mean_progress}}
                                              : nlohmann::json(nullptr);
  j["weak_areas"] = weak;
  j["actions"] = actions;
  j["physics_steps"] = steps;
  j["jobs"] = jobs;
  j["handover_rounds"] = o.handover_rounds;
  j["handover_check"] = o.handover_check == "on";
  j["area_seeds"] = o.area_seeds;
  j["handover_check_actions"] = o.handover_check_actions;
  j["handover_play_actions"] = o.handover_play_actions;
  j["handover_from"] = o.handover_from;
  j["polish_rounds"] = o.polish_rounds;
  j["polish_pick"] = o.polish_pick;
  j["speed_rounds"] = o.speed_rounds;
  if (o.committees > 1) {
    nlohmann::json judged = nlohmann::json::array();
    for (const JudgedCommittee& c : t.judged) {
      judged.push_back({{"seed", c.seed},
                        {"goals", c.score.goals},
                        {"episodes", c.score.episodes},
                        {"mean_progress", c.score.mean_progress}});
    }
    j["committees"] = judged;
  }
  nlohmann::json rounds = nlohmann::json::array();
  for (const learning::HandoverRound& r : run.rounds) rounds.push_back(round_json(r));
  j["handover_round_plays"] = rounds;
  j["kept_round"] = run.rounds.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.kept_round);
  j["wall_seconds"] = seconds;
  return j;
}

// one line per hand-over or polish round
void print_rounds(const Maze& maze, const learning::CommitteeRun& run) {
  for (const learning::HandoverRound& r : run.rounds) {
    std::string names;
    for (int k : r.retrained) {
      names += (names.empty() ? "" : " ") + maze.areas()[static_cast<std::size_t>(k)].name;
      if (std::find(r.reverted.begin(), r.reverted.end(), k) != r.reverted.end()) names += " (put back)";
    }
    std::string candidates;
    for (int g : r.candidate_goals)
      candidates += (candidates.empty() ? " (its seeds' goals: " : ", ") + std::to_string(g);
    if (!candidates.empty()) candidates += ")";
    const std::string what = r.number == 0
                                 ? "the first training"
                                 : (r.from + 1 == r.number ? "" : "from round " + std::to_string(r.from) + ", ") +
                                       "trained again " + names + candidates;
    std::printf("%s round %d: %s; %d of %d episodes to the goal, mean progress %.1f %%%s\n",
                r.speed    ? "speed"
                : r.polish ? "polish"
                           : "hand-over",
                r.number, what.c_str(), r.goals, learning::handover_episodes, 100.0 * r.mean_progress,
                r.number == run.kept_round ? " (kept)" : "");
  }
}

// one line per area: its trials, measures and last evaluation, with the kept agent and the chosen seed when asked
void print_areas(const TrainOptions& o, const Maze& maze, const learning::CommitteeRun& run) {
  const int kept_width = o.spec.keep_candidates > 0 ? 36 : 0;
  std::printf("%-5s %-8s %7s %11s %7s %-31s%-*s%s\n", "area", "name", "trials", "first pass", "stable",
              "last evaluation", kept_width, kept_width > 0 ? "kept agent" : "", o.area_seeds > 1 ? "chosen seed" : "");
  const auto show = [](long long v) { return v < 0 ? std::string("-") : std::to_string(v); };
  for (std::size_t k = 0; k < run.areas.size(); ++k) {
    const learning::RunResult& r = run.areas[k];
    learning::RunSpec s = o.spec;
    s.task.area = static_cast<int>(k);
    char last[64];
    std::snprintf(last, sizeof last, "%d of %d reach the subgoal", learning::last_evaluation_successes(s, r),
                  static_cast<int>(r.last_evaluation.size()));
    std::string kept;
    if (r.kept_successes >= 0) {
      kept = "after " + show(r.kept_after) + ": " + std::to_string(r.kept_successes) + " of " +
             std::to_string(s.keep_starts) + " fresh starts";
    }
    std::string chosen;
    if (r.seed_successes >= 0) {
      chosen = std::to_string(r.seed) + ": " + std::to_string(r.seed_successes) + " of " +
               std::to_string(learning::area_seed_starts) + " fresh starts";
    }
    std::printf("%-5d %-8s %7lld %11s %7s %-31s%-*s%s\n", static_cast<int>(k), maze.areas()[k].name.c_str(), r.trials,
                show(r.greedy_learned).c_str(), show(r.stable_learned).c_str(), last, kept_width, kept.c_str(),
                chosen.c_str());
  }
}

// the kept committee's own plays and the areas that are weak in it
void print_verdict(const TrainOptions& o, const Maze& maze, const learning::CommitteeRun& run) {
  const learning::BoardSummary& play = run.kept_play;
  if (play.episodes > 0) {
    std::printf("kept committee (round %d): %d of %d of its own episodes to the goal, mean progress %.1f %%\n",
                run.kept_round, play.goals, play.episodes, 100.0 * play.mean_progress);
  } else {
    std::printf("kept committee: no hand-over rounds, so it played no episodes of its own (brio play judges it)\n");
  }
  const std::vector<learning::WeakArea> weak = learning::weak_areas(run, o.spec);
  if (weak.empty()) {
    std::printf("weak areas: none (each passed on every ball it took and %d or more of %d of its last evaluation)\n",
                o.spec.stable_pass, o.spec.evaluation_starts);
    return;
  }
  std::string list;
  for (const learning::WeakArea& w : weak) {
    list += (list.empty() ? "" : "; ") + std::to_string(w.area) + " (" +
            maze.areas()[static_cast<std::size_t>(w.area)].name + "): ";
    if (play.episodes > 0)
      list += "lost " + std::to_string(w.lost) + " of " + std::to_string(w.took) + " balls it took, ";
    list += "last evaluation " + std::to_string(w.evaluation_successes) + " of " + std::to_string(w.evaluation_starts);
  }
  std::printf("weak areas: %s\n", list.c_str());
}

// what brio train --all-areas prints as text
void print_committee(const TrainOptions& o, const Maze& maze, const TrainedCommittees& t, int jobs, double seconds) {
  const learning::CommitteeRun& run = t.kept;
  std::printf("maze %s, seed %llu: %zu areas trained (%d at a time), committee written to %s\n", maze.name().c_str(),
              static_cast<unsigned long long>(o.spec.seed), run.areas.size(), jobs, o.out.c_str());
  for (const JudgedCommittee& c : t.judged) {
    std::printf("committee of seed %llu: %d of %d judging episodes to the goal, mean progress %.1f %%%s\n",
                static_cast<unsigned long long>(c.seed), c.score.goals, c.score.episodes, 100.0 * c.score.mean_progress,
                c.seed == o.spec.seed ? " (kept)" : "");
  }
  print_rounds(maze, run);
  print_areas(o, maze, run);
  print_verdict(o, maze, run);
  long long actions = 0, steps = 0;
  for (const learning::RunResult& r : run.areas) {
    actions += r.actions;
    steps += r.physics_steps;
  }
  std::printf("%lld actions, %lld physics steps in %.1f s\n", actions, steps, seconds);
}

}  // namespace

int run_all_areas(TrainOptions& o, const Maze& maze, const BoardMechanism& mechanism) {
  require_committee_command(o, maze);
  const int jobs = learning::threads_for(o.jobs);
  const learning::CommitteeOptions options{.jobs = jobs,
                                           .handover_rounds = o.handover_rounds,
                                           .check_handovers = o.handover_check == "on",
                                           .area_seeds = o.area_seeds,
                                           .handover_check_actions = o.handover_check_actions,
                                           .play_actions = o.handover_play_actions,
                                           .polish_rounds = o.polish_rounds,
                                           .rounds_from_best = o.handover_from == "best",
                                           .polish_pick_board = o.polish_pick == "board",
                                           .speed_rounds = o.speed_rounds};
  learning::validate(options);
  const auto start = std::chrono::steady_clock::now();
  const TrainedCommittees trained = train_committees(o, maze, mechanism, options);
  o.spec.seed = trained.seed;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  learning::RunSpec whole = o.spec;
  whole.task.area = -1;
  learning::save_trained_committee(o.out, trained.kept.committee, learning::make_task_record(whole, maze, mechanism));
  if (o.json) {
    std::cout << committee_json(o, maze, trained, jobs, seconds).dump(2) << "\n";
  } else {
    print_committee(o, maze, trained, jobs, seconds);
  }
  return exit_ok;
}

}  // namespace brio::cli
