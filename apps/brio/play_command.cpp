// brio play: a whole board from its start to its goal, by a committee of area QCONs (brio train --all-areas) or by
// the path-following rule; per episode how it ended and how far along the path it came, over episodes the success
// rate, the times to the goal, the holes that catch the ball and each area's record.
#include "board_play.hpp"
#include "board_play_report.hpp"
#include "board_records.hpp"
#include "cli_support.hpp"
#include "committee_training.hpp"
#include "default_sets.hpp"
#include "parameters.hpp"
#include "whole_board.hpp"
#include "work_pool.hpp"

#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

struct PlayOptions {
  std::string agent;
  std::string maze;
  bool follow_path = false;
  int episodes = 100;
  std::uint64_t seed = 1;
  double start_noise = 0.001;
  int max_actions = learning::BoardPlayConfig{}.max_actions;
  std::vector<std::string> settings;
  std::string trace;
  int jobs = 0;
  bool json = false;
  CLI::App* command = nullptr;
};

// one row of --trace: the action that was just played (columns in docs/cli.md)
std::string trace_row(const learning::BoardPlay& play) {
  char row[400];
  const auto b = play.task().simulation().ball();
  const auto& st = play.task().simulation().state();
  std::snprintf(row, sizeof row, "%d,%d,%.3f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%d,%d,%.5f\n", play.episode_number(),
                play.episode().actions, play.episode().time_s, b.position.x(), b.position.y(), b.velocity.x(),
                b.velocity.y(), st.pitch * 180.0 / 3.141592653589793, st.roll * 180.0 / 3.141592653589793,
                play.active_area(), play.chosen_action(), play.episode().progress);
  return row;
}

// the summary as text
void print_summary(const PlayOptions& o, const learning::BoardPlayer& p, const learning::BoardSummary& s, int areas) {
  std::printf("%s on %s: %d of %d episodes reached the goal (%.1f %%)", p.committee ? "committee" : "path following",
              p.model->maze().name().c_str(), s.goals, s.episodes, 100.0 * s.success_rate);
  if (s.goals) std::printf(", mean time %.2f s, best %.2f s", s.mean_goal_time_s, s.best_goal_time_s);
  if (const std::string records = learning::records_text(p.model->maze().name()); !records.empty()) {
    std::printf(" (%s)", records.c_str());
  }
  std::printf("\nmean progress along the path %.1f %%; %d cut off after %d actions, %d off the board or unstable",
              100.0 * s.mean_progress, s.timeouts, o.max_actions, s.other_ends);
  std::printf("; %d shortcuts (a path point %.3f m ahead in one action: not goals)\n", s.shortcuts,
              learning::BoardPlayConfig{}.shortcut.jump);
  if (!s.holes.empty()) {
    std::printf("holes that caught the ball:");
    for (std::size_t k = 0; k < s.holes.size() && k < 8; ++k) {
      std::printf(" %d (%d)", s.holes[k].first + 1, s.holes[k].second);
    }
    std::printf("\n");
  }
  for (int a = 0; a < areas; ++a) {
    const auto k = static_cast<std::size_t>(a);
    if (s.area_entered[k] == 0) continue;
    std::printf("  area %-3d %-6s passed %3d of %3d (%3.0f %%), %6.2f s in control\n", a,
                p.model->maze().areas()[k].name.c_str(), s.area_passed[k], s.area_entered[k],
                100.0 * s.area_passed[k] / s.area_entered[k], s.area_mean_time_s[k]);
  }
}

// a whole-board agent (brio train --whole-board) played greedily on its recorded board task, episode k from start
// seed seed + k - 1
int play_whole_board_agent(const PlayOptions& o, learning::ReplayWholeBoard& r) {
  for (const auto& [option, given] :
       {std::pair<const char*, bool>{"--set", !o.settings.empty()}, {"--trace", !o.trace.empty()}}) {
    if (given) throw UsageError(std::string(option) + ": not for a whole-board agent (brio train --whole-board)");
  }
  for (const auto& w : r.warnings) std::fprintf(stderr, "brio: warning: %s\n", w.c_str());
  BoardTaskConfig task = r.task;
  task.start_noise = o.start_noise;
  if (o.command->count("--max-actions") > 0) task.max_steps = o.max_actions;
  Progress progress("play", show_progress(o.json));
  const std::vector<learning::WholeBoardEpisode> episodes =
      learning::play_whole_board(r.model, task, r.agent, o.seed, o.episodes,
                                 [&](int finished) { progress.update(static_cast<double>(finished) / o.episodes); });
  progress.finish();
  const learning::WholeBoardSummary s = learning::summarise(episodes);
  const std::string maze = r.model->maze().name();
  if (o.json) {
    nlohmann::json j;
    j["maze"] = maze;
    j["player"] = "whole-board";
    j["agent"] = o.agent;
    j["seed"] = o.seed;
    j["episodes"] = s.episodes;
    j["goals"] = s.goals;
    j["success_rate"] = static_cast<double>(s.goals) / s.episodes;
    j["mean_goal_time_s"] = s.goals ? nlohmann::json(s.mean_goal_time_s) : nlohmann::json(nullptr);
    j["best_goal_time_s"] = s.goals ? nlohmann::json(s.best_goal_time_s) : nlohmann::json(nullptr);
    j["mean_progress"] = s.mean_progress;
    j["timeouts"] = s.timeouts;
    j["shortcuts"] = s.shortcuts;
    j["shortcut_jump_m"] = task.shortcut_jump;
    j["other_ends"] = s.other;
    nlohmann::json holes = nlohmann::json::array();
    std::vector<std::pair<int, int>> caught(s.by_hole.begin(), s.by_hole.end());
    std::stable_sort(caught.begin(), caught.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [hole, count] : caught) holes.push_back({{"hole", hole}, {"episodes", count}});
    j["holes"] = holes;
    j["areas"] = nlohmann::json::array();
    nlohmann::json list = nlohmann::json::array();
    for (const auto& e : episodes) {
      list.push_back({{"end", to_string(e.end)},
                      {"hole", e.hole >= 0 ? nlohmann::json(e.hole + 1) : nlohmann::json(nullptr)},
                      {"time_s", e.time_s},
                      {"progress", e.progress}});
    }
    j["episode_list"] = list;
    std::cout << j.dump(2) << "\n";
    return exit_ok;
  }
  std::printf("whole-board agent on %s: %d of %d episodes reached the goal (%.1f %%)", maze.c_str(), s.goals,
              s.episodes, 100.0 * s.goals / s.episodes);
  if (s.goals) std::printf(", mean time %.2f s, best %.2f s", s.mean_goal_time_s, s.best_goal_time_s);
  if (const std::string records = learning::records_text(maze); !records.empty()) std::printf(" (%s)", records.c_str());
  std::printf("\nmean progress along the path %.1f %%; %d cut off after %d actions, %d off the board or unstable",
              100.0 * s.mean_progress, s.timeouts, task.max_steps, s.other);
  std::printf("; %d shortcuts (a path point %.3f m ahead in one action: not goals)\n", s.shortcuts, task.shortcut_jump);
  if (!s.by_hole.empty()) {
    std::printf("holes that caught the ball:");
    for (const auto& [h, n] : s.by_hole) std::printf(" %d (%d)", h, n);
    std::printf("\n");
  }
  return exit_ok;
}

int run(const PlayOptions& o) {
  if (!o.agent.empty() && !o.follow_path && std::filesystem::is_regular_file(o.agent)) {
    std::optional<learning::ReplayWholeBoard> whole =
        learning::load_replay_whole_board(o.agent, o.maze.empty() ? std::nullopt : std::optional<std::string>(o.maze));
    if (whole) return play_whole_board_agent(o, *whole);
  }
  if (o.agent.empty() == !o.follow_path) {
    throw UsageError("--agent: give a committee file (brio train --all-areas) or --follow-path, one of the two");
  }
  require_writable_outputs({{"--trace", o.trace}});
  if (!o.agent.empty()) require_distinct_files({{"--agent", o.agent}}, {{"--trace", o.trace}});
  const learning::BoardPlayer player = learning::load_board_player(o.agent, o.maze, o.settings);
  // the maze played is an input too: the one --maze names, or the one recorded in the committee file
  require_distinct_files({{o.maze.empty() && !o.agent.empty() ? "the maze recorded in --agent" : "--maze",
                           resolve_maze_path(player.spec.maze).string()}},
                         {{"--trace", o.trace}});
  for (const auto& w : player.warnings) std::fprintf(stderr, "brio: warning: %s\n", w.c_str());
  if (player.model->maze().path().size() < 2 || !player.model->maze().goal()) {
    throw UsageError("--maze: maze '" + player.model->maze().name() + "' has no marked path and goal to play to");
  }
  learning::BoardPlayConfig config;
  config.seed = o.seed;
  config.start_noise = o.start_noise;
  config.max_actions = o.max_actions;
  Progress progress("play", show_progress(o.json));
  // one trace per episode, each written by the thread that plays it
  std::vector<std::string> traces(o.trace.empty() ? 0 : static_cast<std::size_t>(o.episodes));
  learning::BoardStepHook record;
  if (!o.trace.empty()) {
    record = [&traces](int episode, const learning::BoardPlay& play) {
      traces[static_cast<std::size_t>(episode)] += trace_row(play);
    };
  }
  const std::vector<learning::BoardEpisode> episodes = learning::play_board(
      player.model, player.spec, player.committee, config, o.episodes, learning::threads_for(o.jobs), record,
      [&](int finished) { progress.update(static_cast<double>(finished) / o.episodes); });
  progress.finish();
  const int areas = player.committee ? static_cast<int>(player.model->maze().areas().size()) : 0;
  const learning::BoardSummary s = learning::summarise(episodes, areas);
  if (!o.trace.empty()) {
    std::string trace = "episode,action,time_s,x_m,y_m,vx_m_s,vy_m_s,pitch_deg,roll_deg,area,chosen,progress\n";
    for (const std::string& t : traces) trace += t;
    write_file_atomically(o.trace, trace);
  }
  if (o.json) {
    std::cout << learning::board_play_json(player, o.agent, o.seed, s, episodes).dump(2) << "\n";
  } else {
    print_summary(o, player, s, areas);
  }
  return exit_ok;
}

}  // namespace

void add_play_command(CLI::App& app, int& exit_code) {
  static PlayOptions o;
  auto* c = app.add_subcommand("play", "Play a whole board from start to goal with a committee of area QCONs");
  o.command = c;
  c->add_option("--agent", o.agent,
                "committee file written by brio train --all-areas, or a whole-board agent of brio train --whole-board");
  c->add_flag("--follow-path", o.follow_path, "play with the path-following rule instead (a baseline)");
  c->add_option("--maze", o.maze, "maze file or built-in name (default: the committee's; classic with --follow-path)");
  c->add_option("--episodes", o.episodes, "episodes to play (default 100)")->check(CLI::Range(1, 100000));
  c->add_option("--seed", o.seed, "seed of the start noise (default 1)")->check(app::seed_validator());
  c->add_option("--start-noise", o.start_noise, "standard deviation of the start along each axis (m, default 0.001)")
      ->check(CLI::Range(0.0, 0.1));
  c->add_option("--max-actions", o.max_actions,
                "actions before an episode is cut off (default " +
                    std::to_string(learning::BoardPlayConfig{}.max_actions) +
                    ": 240 s at 50 ms per action, 120 s at the areas' 25 ms since 2026-12-18)")
      ->check(CLI::Range(1, 1000000));
  c->add_option("--set", o.settings, "NAME=VALUE overriding a recorded setting (brio parameters)");
  c->add_option("--jobs", o.jobs, "episodes played at once (default: every core; the same results whatever it is)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--trace", o.trace, "write every action of every episode here (CSV, columns in docs/cli.md)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
