#include "sweep_report.hpp"

#include "file_io.hpp"
#include "gnuplot.hpp"
#include "text_values.hpp"
#include "learning_errors.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace brio::learning {
namespace {

// a numeric axis unless the values are not numbers or crowd together on it (then evenly spaced labels)
bool numeric_axis(const std::vector<ValueSummary>& summary) {
  bool numeric = true;
  std::vector<double> xs;
  for (const auto& v : summary) {
    const auto x = app::parse_finite(v.value);
    numeric = numeric && x.has_value();
    if (x) xs.push_back(*x);
  }
  if (numeric && xs.size() >= 2) {
    std::sort(xs.begin(), xs.end());
    double gap = xs.back() - xs.front();
    for (std::size_t k = 1; k < xs.size(); ++k) gap = std::min(gap, xs[k] - xs[k - 1]);
    numeric = gap >= 0.03 * (xs.back() - xs.front());
  }
  return numeric;
}

// whether any value had a diverged run: then the summary CSV and JSON count them
bool any_diverged(const std::vector<ValueSummary>& summary) {
  return std::any_of(summary.begin(), summary.end(), [](const ValueSummary& v) { return v.diverged > 0; });
}

// ",LEARNT,MEAN,SD,MEDIAN" of one measure, as the summary CSV writes it
std::string stats_cells(const Stats& st) {
  char cells[120];
  std::snprintf(cells, sizeof cells, ",%d,%.2f,%.2f,%.1f", st.learnt, st.mean, st.sd, st.median);
  return cells;
}

}  // namespace

std::string sweep_runs_columns(bool stable, bool diverged) {
  return std::string("param,value,run,seed,first_full_trial,greedy_learned_trial,trials,actions,physics_steps") +
         (stable ? ",stable_learned_trial" : "") + (diverged ? ",diverged_trial,diverged_updates" : "");
}

std::string sweep_run_row(const std::string& param, const SweepCell& c, bool stable, bool diverged) {
  const RunResult& r = c.result;
  const auto when = [](long long t) { return t > 0 ? std::to_string(t) : std::string(); };
  return param + "," + c.value + "," + std::to_string(c.run) + "," + std::to_string(c.seed) + "," +
         when(r.first_full_trial) + "," + when(r.greedy_learned) + "," + std::to_string(r.trials) + "," +
         std::to_string(r.actions) + "," + std::to_string(r.physics_steps) +
         (stable ? "," + when(r.stable_learned) : std::string()) +
         (diverged ? "," + when(r.diverged_trial) + "," +
                         (r.diverged_updates >= 0 ? std::to_string(r.diverged_updates) : std::string())
                   : std::string());
}

bool any_diverged(const std::vector<SweepCell>& cells) {
  return std::any_of(cells.begin(), cells.end(), [](const SweepCell& c) { return c.result.diverged_trial > 0; });
}

std::string sweep_runs_csv(const std::string& param, const std::vector<SweepCell>& cells, bool stable) {
  const bool diverged = any_diverged(cells);
  std::string csv = sweep_runs_columns(stable, diverged) + "\n";
  for (const SweepCell& c : cells) csv += sweep_run_row(param, c, stable, diverged) + "\n";
  return csv;
}

std::string sweep_curves_csv(const std::vector<CurveSummary>& curves) {
  std::string out =
      "value,trial,runs,success_rate_mean,success_rate_sd,hole_runs,hole_steps_mean,hole_steps_sd,success_runs,"
      "success_steps_mean,success_steps_sd\n";
  for (const CurveSummary& c : curves) {
    char line[400];
    std::snprintf(line, sizeof line, "%s,%lld,%d,%.4f,%.4f,%d,%.2f,%.2f,%d,%.2f,%.2f\n", c.value.c_str(), c.trial,
                  c.runs, c.success_rate, c.success_rate_sd, c.hole_runs, c.hole_steps, c.hole_steps_sd, c.success_runs,
                  c.success_steps, c.success_steps_sd);
    out += line;
  }
  return out;
}

std::string sweep_summary_csv(const std::vector<ValueSummary>& summary, bool stable) {
  std::string out =
      std::string(
          "value,runs,first_full_learnt,first_full_mean,first_full_sd,first_full_median,greedy_learnt,greedy_mean,"
          "greedy_sd,greedy_median") +
      (stable ? ",stable_learnt,stable_mean,stable_sd,stable_median" : "");
  const bool diverged = any_diverged(summary);
  out += diverged ? ",diverged\n" : "\n";
  for (const ValueSummary& v : summary) {
    out += v.value + "," + std::to_string(v.runs) + stats_cells(v.first_full) + stats_cells(v.greedy) +
           (stable ? stats_cells(v.stable) : std::string()) + (diverged ? "," + std::to_string(v.diverged) : "") + "\n";
  }
  return out;
}

nlohmann::json sweep_summary_json(const std::vector<ValueSummary>& summary, bool stable) {
  nlohmann::json table = nlohmann::json::array();
  for (const ValueSummary& v : summary) {
    table.push_back(
        {{"value", v.value},
         {"runs", v.runs},
         {"first_full",
          {{"learnt", v.first_full.learnt},
           {"mean", v.first_full.mean},
           {"sd", v.first_full.sd},
           {"median", v.first_full.median}}},
         {"greedy",
          {{"learnt", v.greedy.learnt}, {"mean", v.greedy.mean}, {"sd", v.greedy.sd}, {"median", v.greedy.median}}}});
  }
  if (stable) {
    for (std::size_t i = 0; i < summary.size(); ++i) {
      const Stats& st = summary[i].stable;
      table[i]["stable"] = {{"learnt", st.learnt}, {"mean", st.mean}, {"sd", st.sd}, {"median", st.median}};
    }
  }
  // diverged runs are counted where any run diverged (a sweep without one writes what it always wrote)
  if (any_diverged(summary)) {
    for (std::size_t i = 0; i < summary.size(); ++i) table[i]["diverged"] = summary[i].diverged;
  }
  return table;
}

void write_sweep_plot(const std::string& path, const std::string& param, const std::vector<ValueSummary>& summary,
                      long long cap, bool stable) {
  const bool numeric = numeric_axis(summary);
  const auto dir = app::temporary_beside(std::filesystem::temp_directory_path() / "brio-plot");
  std::filesystem::create_directories(dir);
  // a value that is a file (a maze) is labelled by its name alone
  std::vector<std::string> labels, xs;
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const std::string& v = summary[i].value;
    labels.push_back(v.find('/') != std::string::npos || v.ends_with(".maze") ? std::filesystem::path(v).stem().string()
                                                                              : v);
    // a value with diverged runs says so under its point (they count as the cap, never having learnt)
    if (summary[i].diverged > 0) labels.back() += " (" + std::to_string(summary[i].diverged) + " diverged)";
    char x[32];
    std::snprintf(x, sizeof x, "%.17g", numeric ? *app::parse_finite(v) : static_cast<double>(i));
    xs.push_back(x);
  }
  std::string data;
  for (std::size_t i = 0; i < summary.size(); ++i) {
    data += std::to_string(i) + " " + xs[i] + " " + std::to_string(summary[i].first_full.mean) + " " +
            std::to_string(summary[i].first_full.sd) + " " + std::to_string(summary[i].greedy.mean) + " " +
            std::to_string(summary[i].greedy.sd) +
            (stable ? " " + std::to_string(summary[i].stable.mean) + " " + std::to_string(summary[i].stable.sd)
                    : std::string()) +
            "\n";
  }
  app::write_file_atomically(dir / "data.txt", data);
  const std::filesystem::path temp_png = app::temporary_beside(path).string() + ".png";
  std::string script =
      "set terminal pngcairo size 900,560 enhanced font 'DejaVu Sans,11'\n"
      "set output " +
      app::gnuplot_single_quoted(temp_png.string()) +
      "\n"
      "set title " +
      app::gnuplot_single_quoted("Trials to learn against " + param + " (mean +- sd over runs; capped at " +
                                 std::to_string(cap) + ")") +
      "\n"
      "set xlabel " +
      app::gnuplot_single_quoted(param) +
      "\nset ylabel 'training trials'\nset grid\n"
      "set key outside top center horizontal\nset yrange [0:*]\nset xtics (";
  for (std::size_t i = 0; i < summary.size(); ++i)
    script += (i ? ", " : "") + app::gnuplot_single_quoted(labels[i]) + " " + xs[i];
  script += ")\n";
  // long labels (schedules) would run into each other: slant them
  std::size_t longest = 0;
  for (const auto& l : labels) longest = std::max(longest, l.size());
  if (longest * summary.size() > 90) {
    script += "set xtics rotate by -20 left\nset bmargin 8\nset rmargin 12\nset xlabel offset 0,-1\n";
  }
  if (numeric) {
    script += "set offsets graph 0.05, graph 0.05, 0, 0\n";
  } else {
    script += "set xrange [-0.5:" + std::to_string(static_cast<double>(summary.size()) - 0.5) + "]\n";
  }
  script += "plot " + app::gnuplot_single_quoted((dir / "data.txt").string()) +
            " using 2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'first trial lasting the full trial', "
            "'' using 2:5:6 with yerrorlines lw 2 pt 5 lc rgb '#d62728' title 'greedy policy from all starts'" +
            std::string(stable ? ", '' using 2:7:8 with yerrorlines lw 2 pt 9 lc rgb '#2ca02c' title 'stable (learnt "
                                 "and kept)'"
                               : "") +
            "\n";
  app::write_file_atomically(dir / "plot.gp", script);
  app::finish_gnuplot_png(dir, temp_png, path, "the sweep plot " + path);
}

}  // namespace brio::learning
