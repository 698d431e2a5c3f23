#pragma once
// what a sweep writes: the runs CSV, the summary CSV, the JSON summary and the plot (columns in docs/learning.md)

#include "sweep_stats.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace brio::learning {

// the runs CSV's column line (no newline); with diverged, the two columns of diverged runs at its end
std::string sweep_runs_columns(bool stable, bool diverged);
// one run's row of the runs CSV (no newline), as sweep_runs_columns(stable, diverged) names its fields
std::string sweep_run_row(const std::string& param, const SweepCell& cell, bool stable, bool diverged);
// whether any run diverged (its learner's values went non-finite: RunResult::diverged_trial)
bool any_diverged(const std::vector<SweepCell>& cells);
// one row per run: param,value,run,seed,first_full_trial,greedy_learned_trial,trials,actions,physics_steps,
// stable_learned_trial when the runs used the stable measure, and diverged_trial,diverged_updates (empty for a run
// that did not) when any run diverged; a sweep without a diverged run writes the columns it always wrote
std::string sweep_runs_csv(const std::string& param, const std::vector<SweepCell>& cells, bool stable);
// one row per value with each measure's learnt count, mean, sd and median, and its diverged runs (a last column,
// when any run diverged)
std::string sweep_summary_csv(const std::vector<ValueSummary>& summary, bool stable);
// the summary as a JSON array
nlohmann::json sweep_summary_json(const std::vector<ValueSummary>& summary, bool stable);
// the runs' learning curves averaged per value and evaluation trial (columns in docs/learning.md)
std::string sweep_curves_csv(const std::vector<CurveSummary>& curves);
// a PNG of both measures (mean +- sd) against the parameter, drawn by gnuplot and moved into place when complete;
// its text is checked by the front end first (app::require_gnuplot_text); throws when gnuplot fails
void write_sweep_plot(const std::string& path, const std::string& param, const std::vector<ValueSummary>& summary,
                      long long cap, bool stable);

}  // namespace brio::learning
