// brio sweep: R seeded training runs for each value of one learning parameter, over all cores; a CSV of every
// run, a summary per value, and a plot of trials to learn against the parameter.
#include "cli_support.hpp"
#include "training.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/file_io.hpp>
#include <brio/maze_format.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

namespace brio::cli {
namespace {

struct SweepOptions {
  std::string param;
  std::string values;
  int runs = 20;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string csv, summary, plot, urdf;
  std::vector<std::string> settings;
  long long trials = 1000;
  int steps = 600;
  bool json = false;
};

struct Cell {
  std::string value;
  int run = 0;
  std::uint64_t seed = 0;
  RunResult result;
};

// statistics of one measure over the runs of a value; runs that never met it count as the trial cap
struct Stats {
  double mean = 0, sd = 0, median = 0;
  int learnt = 0;
};

Stats stats_of(const std::vector<long long>& trials, long long cap) {
  Stats s;
  std::vector<double> v;
  for (long long t : trials) {
    if (t > 0) ++s.learnt;
    v.push_back(static_cast<double>(t > 0 ? t : cap));
  }
  const double n = static_cast<double>(v.size());
  for (double x : v) s.mean += x / n;
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / (n - 1.0)) : 0.0;
  std::sort(v.begin(), v.end());
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

std::vector<std::string> split_values(const std::string& text) {
  const std::vector<std::string> out = split(text, ',');
  for (const auto& v : out) {
    if (v.empty()) throw UsageError("--values: empty value in '" + text + "'");
  }
  return out;
}

void write_plot(const std::string& path, const std::string& param, const std::vector<std::string>& values,
                const std::vector<Stats>& loose, const std::vector<Stats>& strict, long long cap, bool numeric) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("brio-plot-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir);
  // a value that is a file (a maze) is labelled by its name alone
  std::vector<std::string> labels;
  for (const auto& v : values) {
    labels.push_back(v.find('/') != std::string::npos || v.ends_with(".maze") ? std::filesystem::path(v).stem().string()
                                                                                : v);
  }
  std::string data;
  for (std::size_t i = 0; i < values.size(); ++i) {
    data += std::to_string(i) + " \"" + labels[i] + "\" " + (numeric ? values[i] : std::to_string(i)) + " " +
            std::to_string(loose[i].mean) + " " + std::to_string(loose[i].sd) + " " + std::to_string(strict[i].mean) +
            " " + std::to_string(strict[i].sd) + "\n";
  }
  write_file_atomically(dir / "data.txt", data);
  const std::string temp_png = (std::filesystem::path(path).parent_path().empty()
                                    ? std::filesystem::path(".")
                                    : std::filesystem::path(path).parent_path()) /
                               ("." + std::filesystem::path(path).filename().string() + ".part.png");
  std::string script =
      "set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'\n"
      "set output '" + temp_png + "'\n"
      "set title 'Trials to learn against " + param + " (mean +- sd over runs; capped at " + std::to_string(cap) +
      ")'\n"
      "set xlabel '" + param + "'\nset ylabel 'training trials'\nset grid\nset key outside top center horizontal\n"
      "set yrange [0:*]\nset xtics (" ;
  for (std::size_t i = 0; i < values.size(); ++i) {
    script += (i ? ", " : "") + std::string("\"") + labels[i] + "\" " + (numeric ? values[i] : std::to_string(i));
  }
  script += ")\n";
  // long labels (schedules) would run into each other: slant them
  std::size_t longest = 0;
  for (const auto& l : labels) longest = std::max(longest, l.size());
  if (longest * values.size() > 90) {
    script += "set xtics rotate by -20 left\nset bmargin 8\nset rmargin 12\nset xlabel offset 0,-1\n";
  }
  if (numeric) script += "set offsets graph 0.05, graph 0.05, 0, 0\n";
  else script += "set xrange [-0.5:" + std::to_string(static_cast<double>(values.size()) - 0.5) + "]\n";
  script += "plot '" + (dir / "data.txt").string() +
            "' using 3:4:5 with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'first trial lasting the full trial', "
            "'' using 3:6:7 with yerrorlines lw 2 pt 5 lc rgb '#d62728' title 'greedy policy from all starts'\n";
  write_file_atomically(dir / "plot.gp", script);
  const std::string command = "gnuplot '" + (dir / "plot.gp").string() + "' 2>&1";
  const int rc = std::system(command.c_str());
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (rc != 0 || !std::filesystem::exists(temp_png)) {
    std::filesystem::remove(temp_png, ec);
    throw brio::Error("--plot: gnuplot failed (is the Debian package gnuplot-nox installed?)");
  }
  std::filesystem::rename(temp_png, path);
}

int run(const SweepOptions& o) {
  if (o.runs < 1 || o.runs > 10000) throw UsageError("--runs: expected 1 to 10000");
  if (o.jobs < 0 || o.jobs > 1024) throw UsageError("--jobs: expected 0 (all cores) to 1024");
  if (o.trials < 1 || o.trials > 1000000) throw UsageError("--trials: expected 1 to 1000000");
  const auto& known = sweep_parameters();
  if (std::find(known.begin(), known.end(), o.param) == known.end()) {
    RunSpec probe;
    apply_parameter(probe, o.param, "");  // throws the message listing the known parameters
  }
  const std::vector<std::string> values = split_values(o.values);
  RunSpec base = default_run_spec();
  base.max_trials = o.trials;
  base.max_steps = o.steps;
  apply_settings(base, o.settings);
  // every value is checked, and every maze loaded, before any run starts
  std::map<std::string, Maze> mazes;
  std::vector<RunSpec> specs;
  for (const std::string& v : values) {
    RunSpec s = base;
    apply_parameter(s, o.param, v);
    if (!mazes.count(s.maze)) mazes.emplace(s.maze, load_maze(resolve_maze_path(s.maze)));
    specs.push_back(s);
  }
  const BoardMechanism mechanism =
      load_board_mechanism(o.urdf.empty() ? default_board_urdf_path() : std::filesystem::path(o.urdf));
  // a value may be fine alone and clash with the rest of the task (a period that is no whole number of steps)
  for (std::size_t i = 0; i < specs.size(); ++i) {
    try {
      const LearningTask probe(mazes.at(specs[i].maze), mechanism, specs[i].physics, specs[i].task);
    } catch (const brio::Error& e) {
      throw UsageError(o.param + "=" + values[i] + ": " + e.what());
    }
  }
  require_output_folders({o.csv, o.summary, o.plot});

  std::vector<Cell> cells;
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int r = 0; r < o.runs; ++r) cells.push_back({values[i], r, o.seed + static_cast<std::uint64_t>(r), {}});
  }
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned jobs = o.jobs > 0 ? static_cast<unsigned>(o.jobs) : hardware;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex failure_mutex;
  std::string failure;
  Progress progress("sweep", show_progress(o.json));
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    // each cell is a fixed (value, seed) pair: results do not depend on which thread runs it, or when
    for (std::size_t k = next++; k < cells.size(); k = next++) {
      try {
        const std::size_t value_index = k / static_cast<std::size_t>(o.runs);
        RunSpec s = specs[value_index];
        s.seed = cells[k].seed;
        cells[k].result = run_training(mazes.at(s.maze), mechanism, s);
        cells[k].result.agent.reset();
        cells[k].result.rows.clear();
      } catch (const std::exception& e) {
        std::lock_guard lock(failure_mutex);
        if (failure.empty()) failure = e.what();
      }
      ++done;
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < std::min<std::size_t>(jobs, cells.size()); ++t) threads.emplace_back(worker);
  while (done.load() < cells.size()) {
    progress.update(static_cast<double>(done.load()) / static_cast<double>(cells.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& t : threads) t.join();
  progress.finish();
  if (!failure.empty()) throw brio::Error("sweep: a run failed: " + failure);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::string csv = "param,value,run,seed,first_full_trial,greedy_learned_trial,trials,actions,physics_steps\n";
  long long physics_steps = 0;
  for (const Cell& c : cells) {
    const RunResult& r = c.result;
    csv += o.param + "," + c.value + "," + std::to_string(c.run) + "," + std::to_string(c.seed) + "," +
           (r.first_full_trial > 0 ? std::to_string(r.first_full_trial) : "") + "," +
           (r.greedy_learned > 0 ? std::to_string(r.greedy_learned) : "") + "," + std::to_string(r.trials) + "," +
           std::to_string(r.actions) + "," + std::to_string(r.physics_steps) + "\n";
    physics_steps += r.physics_steps;
  }
  std::vector<Stats> loose, strict;
  std::string summary =
      "value,runs,first_full_learnt,first_full_mean,first_full_sd,first_full_median,greedy_learnt,greedy_mean,"
      "greedy_sd,greedy_median\n";
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::vector<long long> a, b;
    for (int r = 0; r < o.runs; ++r) {
      const RunResult& res = cells[i * static_cast<std::size_t>(o.runs) + static_cast<std::size_t>(r)].result;
      a.push_back(res.first_full_trial);
      b.push_back(res.greedy_learned);
    }
    loose.push_back(stats_of(a, o.trials));
    strict.push_back(stats_of(b, o.trials));
    char line[400];
    std::snprintf(line, sizeof line, "%s,%d,%d,%.2f,%.2f,%.1f,%d,%.2f,%.2f,%.1f\n", values[i].c_str(), o.runs,
                  loose[i].learnt, loose[i].mean, loose[i].sd, loose[i].median, strict[i].learnt, strict[i].mean,
                  strict[i].sd, strict[i].median);
    summary += line;
    table.push_back({{"value", values[i]},
                     {"runs", o.runs},
                     {"first_full", {{"learnt", loose[i].learnt}, {"mean", loose[i].mean}, {"sd", loose[i].sd},
                                     {"median", loose[i].median}}},
                     {"greedy", {{"learnt", strict[i].learnt}, {"mean", strict[i].mean}, {"sd", strict[i].sd},
                                 {"median", strict[i].median}}}});
  }
  if (!o.csv.empty()) write_file_atomically(o.csv, csv);
  if (!o.summary.empty()) write_file_atomically(o.summary, summary);
  if (!o.plot.empty()) {
    // a numeric axis unless the values are not numbers or crowd together on it (then evenly spaced labels)
    bool numeric = true;
    std::vector<double> xs;
    for (const auto& v : values) {
      const auto x = parse_finite(v);
      numeric = numeric && x.has_value();
      if (x) xs.push_back(*x);
    }
    if (numeric && xs.size() >= 2) {
      std::sort(xs.begin(), xs.end());
      double gap = xs.back() - xs.front();
      for (std::size_t k = 1; k < xs.size(); ++k) gap = std::min(gap, xs[k] - xs[k - 1]);
      numeric = gap >= 0.03 * (xs.back() - xs.front());
    }
    write_plot(o.plot, o.param, values, loose, strict, o.trials, numeric);
  }
  if (o.json) {
    nlohmann::json j;
    j["param"] = o.param;
    j["runs"] = o.runs;
    j["trial_cap"] = o.trials;
    j["summary"] = table;
    j["wall_seconds"] = seconds;
    j["physics_steps"] = physics_steps;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s sweep, %d runs per value, trial cap %lld (runs that never learnt count as the cap)\n",
                o.param.c_str(), o.runs, o.trials);
    std::printf("%-24s %-28s %-28s\n", "value", "first full trial: mean+-sd", "greedy from all starts");
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::printf("%-24s %8.1f +- %-7.1f (%2d/%d)  %8.1f +- %-7.1f (%2d/%d)\n", values[i].c_str(), loose[i].mean,
                  loose[i].sd, loose[i].learnt, o.runs, strict[i].mean, strict[i].sd, strict[i].learnt, o.runs);
    }
    std::printf("%zu runs in %.1f s on %u threads, %.0f physics steps/s\n", cells.size(), seconds,
                std::min<unsigned>(jobs, static_cast<unsigned>(cells.size())),
                static_cast<double>(physics_steps) / seconds);
  }
  return exit_ok;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  static SweepOptions o;
  auto* c = app.add_subcommand("sweep", "Seeded training runs for each value of one learning parameter");
  std::string names;
  for (const auto& n : sweep_parameters()) names += (names.empty() ? "" : ", ") + n;
  c->add_option("--param", o.param, "one of " + names + " (docs/cli.md)")->required();
  c->add_option("--values", o.values, "comma-separated values, e.g. 0.01,0.1,0.2")->required();
  c->add_option("--runs", o.runs, "runs per value (default 20, as the thesis)");
  c->add_option("--jobs", o.jobs, "threads (default 0: all cores); results do not depend on it");
  c->add_option("--seed", o.seed, "seed of run 0; run r uses seed + r, the same for every value (default 1)");
  c->add_option("--trials", o.trials, "trial cap per run (default 1000)");
  c->add_option("--steps", o.steps, "actions per trial before it is cut off (default 600)");
  c->add_option("--set", o.settings, "NAME=VALUE for the other parameters (repeatable)");
  c->add_option("--csv", o.csv, "write every run here (columns in docs/learning.md)");
  c->add_option("--summary", o.summary, "write the per-value summary CSV here");
  c->add_option("--plot", o.plot, "write a PNG of trials to learn against the parameter (needs gnuplot)");
  c->add_option("--urdf", o.urdf, "board mechanism URDF (default: the shipped brio_board.urdf)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
