// brio eval: a saved agent's greedy play from fresh starts, under the task and physics it was trained on.
#include "cli_support.hpp"

#include "greedy_play.hpp"
#include "parameters.hpp"
#include "play_log.hpp"
#include "task_record.hpp"
#include "training.hpp"

#include <brio/data_files.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

struct EvalOptions {
  std::string agent, maze, urdf, log;
  int area = -1;
  int starts = 50;
  std::uint64_t seed = 0;
  int steps = 0;
  std::vector<std::string> settings;
  bool json = false;
  CLI::App* command = nullptr;
};

int run(const EvalOptions& o) {
  if (o.starts < 1 || o.starts > 100000) throw UsageError("--starts: expected 1 to 100000");
  learning::ReplayOverrides overrides;
  if (o.command->count("--maze")) overrides.maze = o.maze;
  if (o.command->count("--area")) overrides.area = o.area;
  overrides.settings = o.settings;
  overrides.urdf = o.urdf;
  learning::ReplayAgent a = learning::load_replay_agent(o.agent, overrides);
  for (const std::string& w : a.warnings) std::cerr << "brio: warning: " << w << "\n";
  if (o.command->count("--seed")) a.spec.seed = o.seed;
  if (o.command->count("--steps")) a.spec.max_steps = o.steps;
  learning::validate_run_limits(a.spec);
  require_writable_outputs({{"--log", o.log}});
  require_distinct_files({{"--agent", o.agent},
                          {"--maze", resolve_maze_path(a.spec.maze).string()},
                          {"--urdf", app::mechanism_input(o.urdf)}},
                         {{"--log", o.log}});
  const bool area_task = a.spec.task.area >= 0;
  learning::GreedyPlay play(a.model, a.spec, std::move(a.agent));
  std::map<std::string, int> outcomes{{"lasted", 0},  {"hole", 0},       {"subgoal", 0}, {"left_area", 0},
                                      {"timeout", 0}, {"left_board", 0}, {"unstable", 0}};
  std::string log = learning::play_log_header();
  nlohmann::json plays = nlohmann::json::array();
  int successes = 0;
  Progress progress("eval", show_progress(o.json));
  for (int k = 0; k < o.starts; ++k) {
    if (k > 0) play.begin();
    while (play.step()) {
      if (!o.log.empty()) log += learning::play_log_row(play);
    }
    if (!o.log.empty()) log += learning::play_log_row(play);
    // a play cut off at max_steps lasted (the two holes task's success) or timed out (an area's failure)
    const std::string outcome =
        play.end() != TaskEnd::none ? to_string(play.end()) : (area_task ? "timeout" : "lasted");
    ++outcomes[outcome];
    const bool success = learning::task_success(a.spec, play.info());
    successes += success ? 1 : 0;
    plays.push_back({{"steps", play.actions()},
                     {"end", play.end() != TaskEnd::none ? to_string(play.end()) : "cut_off"},
                     {"reward", play.info().total_reward},
                     {"success", success}});
    progress.update(static_cast<double>(k + 1) / o.starts);
  }
  progress.finish();
  if (!o.log.empty()) write_file_atomically(o.log, log);
  const double rate = static_cast<double>(successes) / o.starts;
  if (o.json) {
    nlohmann::json j;
    j["agent"] = o.agent;
    j["maze"] = a.model->maze().name();
    j["area"] = a.spec.task.area;
    j["seed"] = a.spec.seed;
    j["starts"] = o.starts;
    j["max_steps"] = a.spec.max_steps;
    j["task_recorded"] = a.recorded;
    j["success"] = area_task ? "subgoal" : "lasted";
    j["successes"] = successes;
    j["success_rate"] = rate;
    j["outcomes"] = outcomes;
    j["plays"] = plays;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s on %s%s, seed %llu: %d of %d greedy plays succeeded (%s), %.1f %%\n", o.agent.c_str(),
                a.model->maze().name().c_str(), area_task ? (", area " + std::to_string(a.spec.task.area)).c_str() : "",
                static_cast<unsigned long long>(a.spec.seed), successes, o.starts,
                area_task ? "reached the subgoal" : "lasted the trial", 100.0 * rate);
    for (const auto& [name, n] : outcomes) {
      if (n > 0) std::printf("  %-10s %d\n", name.c_str(), n);
    }
  }
  return exit_ok;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_code) {
  static EvalOptions o;
  auto* c = app.add_subcommand("eval", "Greedy play of a saved agent from fresh starts, under its recorded task");
  o.command = c;
  c->add_option("--agent", o.agent, "agent file written by brio train --out")->required();
  c->add_option("--maze", o.maze, "play on this maze instead of the recorded one (the hash check then only warns)");
  c->add_option("--area", o.area, "play this area instead of the recorded one");
  c->add_option("--starts", o.starts, "greedy plays, from the evaluation's starts in order (default 50)");
  c->add_option("--seed", o.seed,
                "seed of the starts (default: the agent's training seed, so the first plays are "
                "those of its training evaluations)")
      ->check(brio::app::seed_validator());
  c->add_option("--steps", o.steps, "actions per play before it is cut off (default: the recorded, 600)");
  c->add_option("--set", o.settings, "NAME=VALUE to override a recorded setting (repeatable)");
  c->add_option("--urdf", o.urdf, "board mechanism instead of the recorded one: a URDF file, thesis or real");
  c->add_option("--log", o.log, "write every action of every play here (CSV, columns in docs/cli.md)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->footer(learning::parameters_help());
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
