// brio sweep: R seeded training runs for each value of one learning parameter, over all cores; a CSV of every
// run, a summary per value, and a plot of trials to learn against the parameter.
#include "cli_support.hpp"

#include "parameters.hpp"
#include "sweep.hpp"
#include "sweep_report.hpp"

#include <brio/data_files.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

struct SweepOptions {
  std::string param;
  std::string values;
  int runs = 20;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string csv, summary, plot, urdf, curves, measure = "stable", learner = "lasting";
  std::vector<std::string> settings;
  long long trials = 1000;
  int steps = 600;
  int area = -1;
  bool json = false;
};

std::vector<std::string> split_values(const std::string& text) {
  const std::vector<std::string> out = split(text, ',');
  for (const auto& v : out) {
    if (v.empty()) throw UsageError("--values: empty value in '" + text + "'");
  }
  return out;
}

int run(const SweepOptions& o) {
  if (o.runs < 1 || o.runs > 10000) throw UsageError("--runs: expected 1 to 10000");
  if (o.jobs < 0 || o.jobs > 1024) throw UsageError("--jobs: expected 0 (all cores) to 1024");
  if (o.trials < 1 || o.trials > 1000000) throw UsageError("--trials: expected 1 to 1000000");
  if (o.steps < 1 || o.steps > 1000000) throw UsageError("--steps: expected 1 to 1000000");
  if (!learning::find_parameter(o.param)) {
    throw UsageError("unknown parameter '" + o.param + "' (known: " + learning::parameter_names() + ")");
  }
  const std::vector<std::string> values = split_values(o.values);
  learning::RunSpec base = learning::default_run_spec();
  learning::use_learner(base, learning::learner_from_string(o.learner));
  base.max_trials = o.trials;
  base.max_steps = o.steps;
  base.task.area = o.area;
  learning::apply_settings(base, o.settings);
  const bool hole_reward_given = o.param == "reward" || learning::sets_parameter(o.settings, "reward");
  // an area's task: the thesis's area rewards and random starts, the subgoal as success (as brio train)
  learning::use_area_defaults(base, hole_reward_given);
  base.measure = learning::measure_from_string(o.measure);
  const bool stable = base.measure == learning::Measure::stable;
  base.curve = !o.curves.empty();
  const BoardMechanism mechanism =
      load_board_mechanism(o.urdf.empty() ? default_board_urdf_path() : std::filesystem::path(o.urdf));
  if (o.area < -1) throw UsageError("--area: expected an area index >= 0");
  const learning::SweepPlan plan = learning::plan_sweep(o.param, values, o.runs, o.seed, base, mechanism);
  require_output_folders({o.csv, o.summary, o.plot, o.curves});
  std::vector<app::NamedPath> inputs{{"--urdf", o.urdf}};
  for (const auto& [name, maze] : plan.mazes) {
    inputs.push_back({o.param == "maze" ? "--values" : "--set maze", resolve_maze_path(name).string()});
  }
  require_distinct_files(inputs,
                         {{"--csv", o.csv}, {"--summary", o.summary}, {"--plot", o.plot}, {"--curves", o.curves}});

  Progress progress("sweep", show_progress(o.json));
  const auto start = std::chrono::steady_clock::now();
  const std::vector<learning::SweepCell> cells =
      learning::run_sweep(plan, static_cast<unsigned>(o.jobs), [&](std::size_t done, std::size_t total) {
        progress.update(static_cast<double>(done) / static_cast<double>(total));
      });
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  long long physics_steps = 0;
  for (const auto& c : cells) physics_steps += c.result.physics_steps;
  const std::vector<learning::ValueSummary> summary = learning::summarise(plan, cells, o.trials);
  if (!o.csv.empty()) write_file_atomically(o.csv, learning::sweep_runs_csv(o.param, cells, stable));
  if (!o.summary.empty()) write_file_atomically(o.summary, learning::sweep_summary_csv(summary, stable));
  if (!o.curves.empty()) {
    write_file_atomically(o.curves, learning::sweep_curves_csv(learning::summarise_curves(plan, cells)));
  }
  if (!o.plot.empty()) learning::write_sweep_plot(o.plot, o.param, summary, o.trials, stable);
  if (o.json) {
    nlohmann::json j;
    j["param"] = o.param;
    j["runs"] = o.runs;
    j["trial_cap"] = o.trials;
    j["measure"] = o.measure;
    j["learner"] = o.learner;
    j["summary"] = learning::sweep_summary_json(summary, stable);
    j["wall_seconds"] = seconds;
    j["physics_steps"] = physics_steps;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s sweep, %d runs per value, trial cap %lld (runs that never learnt count as the cap)\n",
                o.param.c_str(), o.runs, o.trials);
    std::printf("%-24s %-28s %-28s\n", "value", "first full trial: mean+-sd", "greedy from all starts");
    for (const auto& v : summary) {
      std::printf("%-24s %8.1f +- %-7.1f (%2d/%d)  %8.1f +- %-7.1f (%2d/%d)", v.value.c_str(), v.first_full.mean,
                  v.first_full.sd, v.first_full.learnt, o.runs, v.greedy.mean, v.greedy.sd, v.greedy.learnt, o.runs);
      if (stable) std::printf("  stable %8.1f +- %-7.1f (%2d/%d)", v.stable.mean, v.stable.sd, v.stable.learnt, o.runs);
      std::printf("\n");
    }
    std::printf("%zu runs in %.1f s on %u threads, %.0f physics steps/s\n", cells.size(), seconds,
                learning::sweep_threads(static_cast<unsigned>(o.jobs), cells.size()),
                static_cast<double>(physics_steps) / seconds);
  }
  return exit_ok;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  static SweepOptions o;
  auto* c = app.add_subcommand("sweep", "Seeded training runs for each value of one learning parameter");
  c->add_option("--param", o.param, "one of " + learning::parameter_names() + " (listed below)")->required();
  c->add_option("--values", o.values, "comma-separated values, e.g. 0.01,0.1,0.2")->required();
  c->add_option("--runs", o.runs, "runs per value (default 20, as the thesis)");
  c->add_option("--jobs", o.jobs, "threads (default 0: all cores); results do not depend on it");
  c->add_option("--seed", o.seed, "seed of run 0; run r uses seed + r, the same for every value (default 1)")
      ->check(app::seed_validator());
  c->add_option("--trials", o.trials, "trial cap per run (default 1000)");
  c->add_option("--area", o.area, "area index of the maze to train on (default: the whole field, no subgoal)");
  c->add_option("--steps", o.steps, "actions per trial before it is cut off (default 600)");
  c->add_option("--set", o.settings, "NAME=VALUE for the other parameters (repeatable)");
  c->add_option("--csv", o.csv, "write every run here (columns in docs/learning.md)");
  c->add_option("--summary", o.summary, "write the per-value summary CSV here");
  c->add_option("--plot", o.plot, "write a PNG of trials to learn against the parameter (needs gnuplot)");
  c->add_option("--measure", o.measure, "stable (default) or first-pass: what learnt means (docs/learning.md)");
  c->add_option("--learner", o.learner,
                "lasting (default) or thesis: the learning settings --set and --param start from (docs/learning.md)");
  c->add_option("--curves", o.curves, "evaluate every 10th trial of every run and write the curves averaged per value");
  c->add_option("--urdf", o.urdf, "board mechanism URDF (default: the shipped brio_board.urdf)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->footer(learning::parameters_help());
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
