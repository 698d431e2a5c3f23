// brio sweep: R seeded training runs for each value of one learning parameter, over all cores (and over the ranks of
// an MPI job); a CSV of every run, a summary per value, and a plot of trials to learn against the parameter; shards
// for batch schedulers, a journal to resume from, and the merge of shards (docs/cluster.md)
#include "cli_support.hpp"
#include "file_lock.hpp"
#include "gnuplot.hpp"
#include "learning_error_names.hpp"
#include "run_folder.hpp"

#include "default_sets.hpp"
#include "parameters.hpp"
#include "sweep.hpp"
#include "sweep_ranks.hpp"
#include "sweep_records.hpp"
#include "sweep_report.hpp"
#include "task_record.hpp"

#include <brio/data_files.hpp>
#include <brio/version.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <numeric>
#include <nlohmann/json.hpp>
#include <set>

namespace brio::cli {
namespace {

struct SweepOptions {
  std::string param;
  std::string values;
  int runs = 20;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string csv, summary, plot, urdf, curves, measure = "stable", learner = "lasting", shard, journal, run_dir;
  std::vector<std::string> settings;
  long long trials = 1000;
  int steps = 600;
  int area = -1;
  bool record_curves = false;
  bool keep_going = false;
  bool fail_on_divergence = false;
  bool json = false;
};

struct MergeOptions {
  std::vector<std::string> parts;
  std::string csv, summary, plot, curves, run_dir;
  bool json = false;
};

// the plot's path, the parameter and its values can be drawn by gnuplot (no control characters); checked before the
// runs, and before any output of them is written
void require_plot_text(const std::string& path, const std::string& param, const std::vector<std::string>& values) {
  app::require_gnuplot_text("--plot", path);
  app::require_gnuplot_text("--param", param);
  for (const std::string& v : values) app::require_gnuplot_text("--values", v);
}

std::vector<std::string> split_values(const std::string& text) {
  const std::vector<std::string> out = split(text, ',');
  std::set<std::string> seen;
  for (const auto& v : out) {
    if (v.empty()) throw UsageError("--values: empty value in '" + text + "'");
    if (!seen.insert(v).second) throw UsageError("--values: '" + v + "' is given twice");
  }
  return out;
}

// what the outputs of a sweep (whole or merged) need: its plan's values and runs, and every run's result
struct SweepResults {
  learning::SweepIdentity id;
  learning::SweepPlan plan;  // param, values, runs and seed only, for the summaries
  std::vector<learning::SweepCell> cells;
};

learning::SweepPlan summary_plan(const learning::SweepIdentity& id) {
  learning::SweepPlan plan;
  plan.param = id.param();
  plan.values = id.values();
  plan.runs = id.runs();
  plan.seed = id.seed();
  return plan;
}

nlohmann::json summary_json(const SweepResults& r, const std::vector<learning::ValueSummary>& summary) {
  nlohmann::json j;
  j["param"] = r.id.param();
  j["runs"] = r.id.runs();
  j["trial_cap"] = r.id.trials();
  j["measure"] = r.id.plan.at("measure");
  j["learner"] = r.id.plan.at("learner");
  j["summary"] = learning::sweep_summary_json(summary, r.id.stable());
  return j;
}

// the files of a sweep's run folder (--run-dir)
const std::vector<std::string> run_folder_files{"runs.csv", "summary.csv", "curves.csv", "result.json"};

// writes the runs CSV, the summary, the curves, the plot and the run folder that were asked for; returns the
// per-value summary
std::vector<learning::ValueSummary> write_outputs(const SweepResults& r, const std::string& csv,
                                                  const std::string& summary_path, const std::string& curves,
                                                  const std::string& plot, const std::string& run_dir) {
  const bool stable = r.id.stable();
  const std::vector<learning::ValueSummary> summary = learning::summarise(r.plan, r.cells, r.id.trials());
  if (!run_dir.empty()) {
    // the runs, their summary and the curves (when the runs were evaluated for them) as one folder
    std::vector<app::FolderFile> files{{"runs.csv", learning::sweep_runs_csv(r.id.param(), r.cells, stable)},
                                       {"summary.csv", learning::sweep_summary_csv(summary, stable)},
                                       {"result.json", summary_json(r, summary).dump(2) + "\n"}};
    if (r.id.plan.value("curves", false)) {
      files.push_back({"curves.csv", learning::sweep_curves_csv(learning::summarise_curves(r.plan, r.cells))});
    }
    app::write_folder_atomically(run_dir, files);
  }
  if (!csv.empty()) write_file_atomically(csv, learning::sweep_runs_csv(r.id.param(), r.cells, stable));
  if (!summary_path.empty()) write_file_atomically(summary_path, learning::sweep_summary_csv(summary, stable));
  if (!curves.empty()) {
    write_file_atomically(curves, learning::sweep_curves_csv(learning::summarise_curves(r.plan, r.cells)));
  }
  if (!plot.empty()) learning::write_sweep_plot(plot, r.id.param(), summary, r.id.trials(), stable);
  return summary;
}

void print_summary_table(const SweepResults& r, const std::vector<learning::ValueSummary>& summary) {
  const bool stable = r.id.stable();
  std::printf("%s sweep, %d runs per value, trial cap %lld (runs that never learnt count as the cap)\n",
              r.id.param().c_str(), r.id.runs(), r.id.trials());
  std::printf("%-24s %-28s %-28s\n", "value", "first full trial: mean+-sd", "greedy from all starts");
  for (const auto& v : summary) {
    std::printf("%-24s %8.1f +- %-7.1f (%2d/%d)  %8.1f +- %-7.1f (%2d/%d)", v.value.c_str(), v.first_full.mean,
                v.first_full.sd, v.first_full.learnt, v.runs, v.greedy.mean, v.greedy.sd, v.greedy.learnt, v.runs);
    if (stable) std::printf("  stable %8.1f +- %-7.1f (%2d/%d)", v.stable.mean, v.stable.sd, v.stable.learnt, v.runs);
    if (v.diverged > 0) std::printf("  %d diverged", v.diverged);
    std::printf("\n");
  }
  const int diverged = std::accumulate(summary.begin(), summary.end(), 0,
                                       [](int n, const learning::ValueSummary& v) { return n + v.diverged; });
  if (diverged > 0) {
    std::printf(
        "%d run(s) diverged (the learner's values went non-finite): they count as never having learnt what "
        "they had not, and the runs CSV gives each one's trial and updates (diverged_trial, "
        "diverged_updates)\n",
        diverged);
  }
}

// a sweep made ready to run: its plan, what identifies it, which of its runs this process must still run
struct PreparedSweep {
  learning::SweepPlan plan;
  learning::SweepIdentity id;
  learning::Shard shard;
  std::vector<learning::SweepCell> cells;
  std::vector<std::size_t> todo;              // cells of the shard that no journal holds yet
  std::size_t resumed = 0;                    // cells of the shard read back from the journal
  std::optional<app::FileLock> journal_lock;  // held while the sweep appends to --journal
  bool journal_exists = false;
  std::size_t journal_bytes = 0;
  int journal_format = learning::records_format;
};

// the runs an existing --journal already holds, into p's cells and have (the journal's plan and shard must be p's)
void resume_from_journal(const SweepOptions& o, PreparedSweep& p, std::vector<bool>& have) {
  const learning::RecordsFile journal = learning::read_records(o.journal, true);
  if (const std::string d = learning::plan_difference(journal.id.plan, p.id.plan); !d.empty()) {
    throw UsageError("--journal " + o.journal + ": it records another sweep (" + d +
                     "); give a new file, or the command that started it");
  }
  if (journal.shard.index != p.shard.index || journal.shard.count != p.shard.count) {
    throw UsageError("--journal " + o.journal + ": it records shard " + std::to_string(journal.shard.index) + "/" +
                     std::to_string(journal.shard.count) + ", not " + std::to_string(p.shard.index) + "/" +
                     std::to_string(p.shard.count));
  }
  for (const learning::RecordedRun& r : journal.runs) {
    p.cells[r.cell].result = r.result.result;
    have[r.cell] = true;
    ++p.resumed;
  }
  p.journal_exists = true;
  p.journal_bytes = journal.complete_bytes;
  p.journal_format = journal.format;
}

PreparedSweep prepare(const SweepOptions& o, bool writes_outputs) {
  if (o.param.empty()) throw UsageError("--param is required (or run 'brio sweep merge')");
  if (o.values.empty()) throw UsageError("--values is required");
  if (o.runs < 1 || o.runs > 10000) throw UsageError("--runs: expected 1 to 10000");
  if (o.jobs < 0 || o.jobs > 1024) throw UsageError("--jobs: expected 0 (all cores) to 1024");
  if (!learning::find_parameter(o.param)) {
    throw UsageError("unknown parameter '" + o.param + "' (known: " + learning::parameter_names() + ")");
  }
  PreparedSweep p;
  if (!o.shard.empty()) {
    p.shard = learning::parse_shard(o.shard);
    if (o.csv.empty()) throw UsageError("--shard: give --csv PART to write the shard's runs to");
    for (const auto& [option, path] :
         {std::pair{"--summary", o.summary}, {"--plot", o.plot}, {"--curves", o.curves}, {"--run-dir", o.run_dir}}) {
      if (!path.empty()) {
        throw UsageError("--shard: " + std::string(option) +
                         " would cover one shard only; give it to 'brio sweep merge' (with --record-curves on the "
                         "shards for --curves)");
      }
    }
  }
  const std::vector<std::string> values = split_values(o.values);
  // the plot, drawn when the runs are done, names the parameter and its values: checked now
  if (!o.plot.empty()) require_plot_text(o.plot, o.param, values);
  // the default set of the runs' kind of task and learner (as brio train), the settings on top
  learning::RunSpec base =
      learning::default_run_spec(learning::task_kind(o.area, false), learning::learner_from_string(o.learner));
  base.max_trials = o.trials;
  base.max_steps = o.steps;
  learning::validate_run_limits(base);
  base.task.area = o.area;
  for (const std::string& kv : o.settings) {
    if (kv.rfind(o.param + "=", 0) == 0) {
      throw UsageError("--set " + kv + ": " + o.param + " is the swept parameter; its values come from --values");
    }
  }
  learning::apply_settings(base, o.settings);
  base.measure = learning::measure_from_string(o.measure);
  base.stop_when_learned = !o.keep_going;
  base.divergence_is_outcome = !o.fail_on_divergence;
  base.curve = !o.curves.empty() || o.record_curves;
  const std::filesystem::path urdf = resolve_mechanism_path(o.urdf);
  const BoardMechanism mechanism = load_board_mechanism(urdf);
  if (o.area < -1) throw UsageError("--area: expected an area index >= 0");
  p.plan = learning::plan_sweep(o.param, values, o.runs, o.seed, base, mechanism);

  nlohmann::json id;
  id["brio"] = brio::version();
  id["param"] = o.param;
  id["values"] = values;
  id["runs"] = o.runs;
  id["seed"] = o.seed;
  id["trials"] = o.trials;
  id["steps"] = o.steps;
  id["area"] = o.area;
  id["settings"] = o.settings;
  id["measure"] = o.measure;
  id["learner"] = o.learner;
  id["curves"] = base.curve;
  // only when set, so that journals and shards of earlier sweeps keep their identity
  if (o.keep_going) id["keep_going"] = true;
  for (const auto& [name, maze] : p.plan.mazes) id["mazes"][name] = learning::maze_hash(maze);
  id["urdf"] = learning::file_hash(urdf);
  p.id.plan = id;

  p.cells = learning::plan_cells(p.plan);
  if (writes_outputs) {
    require_writable_outputs({{"--csv", o.csv},
                              {"--summary", o.summary},
                              {"--plot", o.plot},
                              {"--curves", o.curves},
                              {"--journal", o.journal}});
    std::vector<app::NamedPath> inputs{{"--urdf", app::mechanism_input(o.urdf)}};
    for (const auto& [name, maze] : p.plan.mazes) {
      inputs.push_back({o.param == "maze" ? "--values" : "--set maze", resolve_maze_path(name).string()});
    }
    if (!o.run_dir.empty()) {
      std::vector<app::NamedPath> keep = inputs;
      for (const app::NamedPath& k : std::vector<app::NamedPath>{{"--csv", o.csv},
                                                                 {"--summary", o.summary},
                                                                 {"--plot", o.plot},
                                                                 {"--curves", o.curves},
                                                                 {"--journal", o.journal}}) {
        keep.push_back(k);
      }
      app::require_replaceable_folder("--run-dir", o.run_dir, run_folder_files, keep);
    }
    require_distinct_files(inputs, {{"--csv", o.csv},
                                    {"--summary", o.summary},
                                    {"--plot", o.plot},
                                    {"--curves", o.curves},
                                    {"--journal", o.journal}});
  }
  std::vector<bool> have(p.cells.size(), false);
  // held until the sweep ends: a second sweep on the same journal is refused before it reads it
  if (writes_outputs && !o.journal.empty()) p.journal_lock.emplace("--journal", o.journal);
  if (writes_outputs && !o.journal.empty() && std::filesystem::exists(o.journal)) resume_from_journal(o, p, have);
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    if (p.shard.holds(k) && !have[k]) p.todo.push_back(k);
  }
  return p;
}

// every rank checks the sweep; a rank that fails alone says why, a failure of every rank is said once by rank 0;
// the prepared sweep, or the exit code when any rank failed
std::optional<PreparedSweep> prepare_on_ranks(const SweepOptions& o, learning::SweepRanks& ranks, int& code) {
  std::optional<PreparedSweep> prepared;
  std::exception_ptr failure;
  try {
    prepared = prepare(o, ranks.root());
  } catch (...) {
    if (ranks.size() == 1) throw;
    failure = std::current_exception();
  }
  const bool root_ok = ranks.broadcast(failure ? 0 : 1) != 0;
  if (!ranks.all(!failure)) {
    // mpirun ends the job when a rank exits with an error: every rank waits until the message is out
    code = failure && (ranks.root() || root_ok) ? app::report_error("brio", named_by_flag(failure)) : exit_bad_input;
    ranks.barrier();
    return std::nullopt;
  }
  if (ranks.broadcast(prepared->id.plan.dump()) != prepared->id.plan.dump()) {
    std::cerr << "brio: error: rank " << ranks.rank() << ": the sweep differs from rank 0's (other files or "
              << "options on this machine)\n";
    ranks.abort(exit_bad_input);
  }
  if (!ranks.all(true)) {
    code = exit_bad_input;
    return std::nullopt;
  }
  return prepared;
}

// runs the sweep's missing runs on every rank, appending each to the journal; rank 0's verdict on the runs (0 when
// all ran), said once by rank 0
int run_on_ranks(const SweepOptions& o, learning::SweepRanks& ranks, PreparedSweep& p) {
  const bool journal = ranks.root() && !o.journal.empty();
  if (journal) {
    learning::start_journal(o.journal, p.id, p.shard, p.journal_exists, p.journal_bytes, p.journal_format);
    if (p.resumed > 0 && !o.json) {
      std::fprintf(stderr, "sweep: resuming from %s: %zu runs already done, %zu to run\n", o.journal.c_str(), p.resumed,
                   p.todo.size());
    }
  }
  Progress progress("sweep", ranks.root() && show_progress(o.json));
  std::optional<learning::RunFailure> run_failure;
  try {
    run_failure = ranks.run_cells(
        p.plan, p.cells, p.todo, static_cast<unsigned>(o.jobs),
        [&](std::size_t k) {
          if (journal) append_file_durably(o.journal, learning::record_row(p.id, p.cells[k]));
        },
        [&](std::size_t done, std::size_t total) {
          progress.update(static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(total, 1)));
        });
  } catch (const std::exception& e) {
    if (ranks.size() == 1) throw;
    std::cerr << "brio: error: rank " << ranks.rank() << ": " << e.what() << "\n";
    ranks.abort(exit_failure);
  }
  progress.finish();
  // every rank ends with rank 0's verdict on the runs
  const int verdict = ranks.broadcast(run_failure ? (run_failure->unstable ? exit_failure : exit_bad_input) : 0);
  if (!ranks.root()) {
    ranks.barrier();
    return verdict;
  }
  if (run_failure && ranks.size() == 1) learning::throw_run_failure(*run_failure);
  int code = 0;
  if (run_failure) {
    try {
      learning::throw_run_failure(*run_failure);
    } catch (...) {
      code = app::report_error("brio", named_by_flag(std::current_exception()));
    }
  }
  ranks.barrier();
  return code;
}

// what a sweep's runs cost: the runs this command ran (not those read back from the journal), their solver steps
void print_rate(const SweepOptions& o, const learning::SweepRanks& ranks, const PreparedSweep& p, double seconds,
                long long physics_steps) {
  const unsigned threads =
      learning::sweep_threads(static_cast<unsigned>(o.jobs), std::max<std::size_t>(p.todo.size(), 1));
  std::printf("%zu runs in %.1f s on %d rank%s x %u threads, %.0f physics steps/s\n", p.todo.size(), seconds,
              ranks.size(), ranks.size() > 1 ? "s" : "", threads,
              static_cast<double>(physics_steps) / std::max(seconds, 1e-9));
}

// --shard K/N: the shard's runs written as a part for brio sweep merge
void write_shard(const SweepOptions& o, const learning::SweepRanks& ranks, const PreparedSweep& p, double seconds,
                 long long physics_steps) {
  std::size_t shard_runs = 0;
  for (std::size_t k = 0; k < p.cells.size(); ++k) shard_runs += p.shard.holds(k) ? 1 : 0;
  std::string part = learning::records_header(p.id, p.shard);
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    if (p.shard.holds(k)) part += learning::record_row(p.id, p.cells[k]);
  }
  write_file_atomically(o.csv, part);
  if (o.json) {
    nlohmann::json j;
    j["param"] = o.param;
    j["shard"] = o.shard;
    j["runs_in_shard"] = shard_runs;
    j["runs_resumed"] = p.resumed;
    j["part"] = o.csv;
    j["wall_seconds"] = seconds;
    j["physics_steps"] = physics_steps;
    j["ranks"] = ranks.size();
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("shard %s: %zu of %zu runs written to %s (merge the parts with 'brio sweep merge')\n", o.shard.c_str(),
              shard_runs, p.cells.size(), o.csv.c_str());
  print_rate(o, ranks, p, seconds, physics_steps);
}

int run(const SweepOptions& o) {
  learning::SweepRanks ranks;
  int code = exit_ok;
  std::optional<PreparedSweep> prepared = prepare_on_ranks(o, ranks, code);
  if (!prepared) return code;
  PreparedSweep& p = *prepared;
  const auto start = std::chrono::steady_clock::now();
  code = run_on_ranks(o, ranks, p);
  if (!ranks.root() || code != 0) return code;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long long physics_steps = 0;
  for (std::size_t k : p.todo) physics_steps += p.cells[k].result.physics_steps;
  if (!o.shard.empty()) {
    write_shard(o, ranks, p, seconds, physics_steps);
    return exit_ok;
  }
  SweepResults results{p.id, summary_plan(p.id), p.cells};
  const auto summary = write_outputs(results, o.csv, o.summary, o.curves, o.plot, o.run_dir);
  if (o.json) {
    nlohmann::json j = summary_json(results, summary);
    j["wall_seconds"] = seconds;
    j["physics_steps"] = physics_steps;
    j["ranks"] = ranks.size();
    j["runs_resumed"] = p.resumed;
    std::cout << j.dump(2) << "\n";
  } else {
    print_summary_table(results, summary);
    print_rate(o, ranks, p, seconds, physics_steps);
  }
  return exit_ok;
}

// the run names of missing cells, for the merge's message: "alpha=0.1 run 3 (seed 4)", the first few and a count
std::string missing_runs(const learning::SweepIdentity& id, const std::vector<bool>& have) {
  std::string text;
  std::size_t missing = 0;
  const auto values = id.values();
  const std::size_t runs = static_cast<std::size_t>(id.runs());
  for (std::size_t k = 0; k < have.size(); ++k) {
    if (have[k]) continue;
    if (++missing <= 8) {
      text += (text.empty() ? "" : ", ") + id.param() + "=" + values[k / runs] + " run " + std::to_string(k % runs) +
              " (seed " + std::to_string(id.seed() + k % runs) + ")";
    }
  }
  if (missing > 8) text += " and " + std::to_string(missing - 8) + " more";
  return std::to_string(missing) + " of " + std::to_string(have.size()) + " runs are missing: " + text;
}

// which shards gave no part at all, when every part is a shard of the same N; else the likely causes
std::string missing_shards(const std::vector<learning::RecordsFile>& files, const std::vector<std::string>& parts) {
  const int n = files.front().shard.count;
  std::vector<bool> given(static_cast<std::size_t>(n) + 1, false);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const learning::Shard& shard = files[i].shard;
    if (shard.count != n) {
      return " (" + parts.front() + " is shard " + std::to_string(files.front().shard.index) + "/" + std::to_string(n) +
             " but " + parts[i] + " is " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
             ": a shard not given, or not finished)";
    }
    given[static_cast<std::size_t>(shard.index)] = true;
  }
  std::string absent;
  for (int k = 1; k <= n; ++k) {
    if (!given[static_cast<std::size_t>(k)])
      absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  }
  if (absent.empty()) {
    std::string names;
    for (const std::string& part : parts) names += (names.empty() ? "" : ", ") + part;
    return " (" + names + ": the records of a sweep that has not finished)";
  }
  return " (no part of shard " + absent + " was given)";
}

int merge(const MergeOptions& o) {
  if (o.parts.empty()) throw UsageError("merge: give the part files of the shards");
  if (o.csv.empty() && o.summary.empty() && o.plot.empty() && o.curves.empty() && o.run_dir.empty() && !o.json) {
    throw UsageError("merge: nothing to write: give --csv, --summary, --curves, --plot, --run-dir or --json");
  }
  require_writable_outputs({{"--csv", o.csv}, {"--summary", o.summary}, {"--plot", o.plot}, {"--curves", o.curves}});
  std::vector<app::NamedPath> inputs;
  for (const auto& part : o.parts) inputs.push_back({"a part", part});
  if (!o.run_dir.empty()) {
    std::vector<app::NamedPath> keep = inputs;
    for (const app::NamedPath& k : std::vector<app::NamedPath>{
             {"--csv", o.csv}, {"--summary", o.summary}, {"--plot", o.plot}, {"--curves", o.curves}}) {
      keep.push_back(k);
    }
    app::require_replaceable_folder("--run-dir", o.run_dir, run_folder_files, keep);
  }
  require_distinct_files(inputs,
                         {{"--csv", o.csv}, {"--summary", o.summary}, {"--plot", o.plot}, {"--curves", o.curves}});
  std::vector<learning::RecordsFile> files;
  for (const auto& part : o.parts) files.push_back(learning::read_records(part, false));
  const learning::SweepIdentity& id = files.front().id;
  for (std::size_t i = 1; i < files.size(); ++i) {
    if (const std::string d = learning::plan_difference(files.front().id.plan, files[i].id.plan); !d.empty()) {
      throw UsageError(o.parts[i] + ": a shard of another sweep than " + o.parts.front() + " (" + d + ")");
    }
  }
  if (!o.curves.empty() && !id.curves()) {
    throw UsageError("--curves: the shards kept no curves (run them with --record-curves)");
  }
  // the plot names the parameter and its values: checked before anything is written, as a sweep does before its runs
  if (!o.plot.empty()) require_plot_text(o.plot, id.param(), id.values());
  SweepResults results{id, summary_plan(id), {}};
  results.cells = learning::plan_cells(results.plan);
  std::vector<bool> have(results.cells.size(), false);
  std::vector<std::pair<std::size_t, int>> where(results.cells.size());  // file index and line of each run
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (const learning::RecordedRun& r : files[i].runs) {
      if (have[r.cell]) {
        const auto [file, line] = where[r.cell];
        throw UsageError(o.parts[i] + ":" + std::to_string(r.line) + ": run " + std::to_string(r.result.run) + " of " +
                         id.param() + "=" + r.result.value + " is also in " + o.parts[file] + ":" +
                         std::to_string(line) + " (overlapping shards)");
      }
      have[r.cell] = true;
      where[r.cell] = {i, r.line};
      results.cells[r.cell].result = r.result.result;
    }
  }
  if (std::find(have.begin(), have.end(), false) != have.end()) {
    throw UsageError("merge: " + missing_runs(id, have) + missing_shards(files, o.parts));
  }
  const auto summary = write_outputs(results, o.csv, o.summary, o.curves, o.plot, o.run_dir);
  if (o.json) {
    nlohmann::json j = summary_json(results, summary);
    j["parts"] = o.parts.size();
    std::cout << j.dump(2) << "\n";
  } else {
    print_summary_table(results, summary);
    std::printf("%zu runs merged from %zu parts\n", results.cells.size(), o.parts.size());
  }
  return exit_ok;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  static SweepOptions o;
  static MergeOptions m;
  auto* c = app.add_subcommand("sweep", "Seeded training runs for each value of one learning parameter");
  c->add_option("--param", o.param, "one of " + learning::parameter_names() + " (listed below); required");
  c->add_option("--values", o.values, "comma-separated values, e.g. 0.01,0.1,0.2; required");
  c->add_option("--runs", o.runs, "runs per value (default 20, as the thesis)");
  c->add_option("--jobs", o.jobs, "threads (of each MPI rank; default 0: all cores); results do not depend on it");
  c->add_option("--seed", o.seed, "seed of run 0; run r uses seed + r, the same for every value (default 1)")
      ->check(app::seed_validator());
  c->add_option("--trials", o.trials, "trial cap per run (default 1000)");
  c->add_option("--area", o.area, "area index of the maze to train on (default: the whole field, no subgoal)");
  c->add_option("--steps", o.steps, "actions per trial before it is cut off (default 600)");
  c->add_option("--set", o.settings, "NAME=VALUE for the other parameters (repeatable)");
  c->add_option("--csv", o.csv, "write every run here (columns in docs/learning.md); with --shard, the part file");
  c->add_option("--summary", o.summary, "write the per-value summary CSV here");
  c->add_option("--plot", o.plot, "write a PNG of trials to learn against the parameter (needs gnuplot)");
  c->add_option("--measure", o.measure, "stable (default) or first-pass: what learnt means (docs/learning.md)");
  c->add_option("--learner", o.learner,
                "lasting (default) or thesis: the learning settings --set and --param start from (docs/learning.md)");
  c->add_flag("--fail-on-divergence", o.fail_on_divergence,
              "stop the sweep with exit 1 at the first run whose learner diverges (by default such a run is recorded "
              "as diverged, in the runs CSV's diverged_trial column and the summary's count, and the sweep goes on)");
  c->add_flag("--keep-going", o.keep_going,
              "train every run to the trial cap even after it has learnt (curves over the whole budget, as the "
              "thesis's Figures 4.7 and 4.8)");
  c->add_option("--curves", o.curves, "evaluate every 10th trial of every run and write the curves averaged per value");
  c->add_flag("--record-curves", o.record_curves,
              "evaluate every 10th trial of every run and keep each run's curve in --journal and shard parts");
  c->add_option("--shard", o.shard,
                "K/N: run only the cells k with k % N == K - 1 and write them to --csv as a part "
                "for 'brio sweep merge' (docs/cluster.md)");
  c->add_option("--journal", o.journal,
                "record every finished run here as it ends, and resume from it when it "
                "exists (same command: only the missing runs run)");
  c->add_option("--run-dir", o.run_dir,
                "write runs.csv, summary.csv, result.json (and curves.csv with --curves) into this folder, all or "
                "none (it replaces a folder an earlier --run-dir wrote, and nothing else)");
  c->add_option("--urdf", o.urdf,
                "board mechanism: a URDF file, or thesis (the default: +-3 deg, 60 deg/s) or real (the real board: +-8 "
                "deg, XL330-M077-T servos; docs/physics.md)");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->footer(learning::parameters_help());

  auto* mc = c->add_subcommand("merge", "Merge the parts of a sharded sweep into the outputs of one sweep");
  mc->add_option("parts", m.parts, "the part files (--shard K/N --csv PART), or journals, in any order")->required();
  mc->add_option("--csv", m.csv, "write every run here, as one sweep's --csv");
  mc->add_option("--summary", m.summary, "write the per-value summary CSV here");
  mc->add_option("--curves", m.curves, "write the curves averaged per value (the shards ran with --record-curves)");
  mc->add_option("--plot", m.plot, "write a PNG of trials to learn against the parameter (needs gnuplot)");
  mc->add_option("--run-dir", m.run_dir, "write the merged sweep's run folder here, as one sweep's --run-dir");
  mc->add_flag("--json", m.json, "print one JSON object instead of text");
  mc->footer("The parts' format and the checks made on them: docs/cluster.md");
  mc->callback([&exit_code] { exit_code = merge(m); });
  c->callback([&exit_code, c, mc] {
    if (c->got_subcommand(mc)) return;
    exit_code = run(o);
  });
}

}  // namespace brio::cli
