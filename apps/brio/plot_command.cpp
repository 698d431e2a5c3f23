// brio plot: learning curves drawn like the thesis's Figures 4.7 and 4.8: steps per greedy play against training
// trials, for plays that ended in a hole and plays that succeeded, mean and spread over runs, and the success rate.
#include "cli_support.hpp"

#include "gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace brio::cli {
namespace {

struct PlotOptions {
  std::string curves, png, title;
  std::vector<std::string> values;
};

// one point of a curve file: a greedy evaluation of one run, or the mean and spread over a value's runs
struct CurveRow {
  std::string value = "run";  // the sweep's value; a single run's curve is one series
  double trial = 0.0;
  double success_rate = 0.0, success_rate_sd = 0.0;
  bool holes = false, wins = false;  // plays (runs) that ended in a hole, that succeeded
  double hole_steps = 0.0, hole_sd = 0.0, win_steps = 0.0, win_sd = 0.0;
};

// the columns of brio train --curve and of brio sweep --curves (docs/cli.md), in order
const std::vector<std::string> single_columns = {
    "trial",           "starts",        "successes",          "success_rate", "hole_plays",
    "hole_mean_steps", "success_plays", "success_mean_steps", "other_plays",  "other_mean_steps"};
const std::vector<std::string> sweep_columns = {
    "value",           "trial",         "runs",         "success_rate_mean",  "success_rate_sd", "hole_runs",
    "hole_steps_mean", "hole_steps_sd", "success_runs", "success_steps_mean", "success_steps_sd"};

// reads one line's cells by column name, each checked against its range, naming file, line and column
class CurveCells {
public:
  CurveCells(const std::vector<std::string>& header, const std::vector<std::string>& cells, const std::string& where)
      : header_(header), cells_(cells), where_(where) {}
  const std::string& text(const std::string& column) const {
    return cells_[static_cast<std::size_t>(std::find(header_.begin(), header_.end(), column) - header_.begin())];
  }
  // a finite number in [lo, hi]
  double number(const std::string& column, double lo, double hi) const {
    const auto v = parse_finite(text(column));
    if (!v || *v < lo || *v > hi) {
      throw UsageError(where_ + ": column '" + column + "': expected a number in [" + app::shortest_text(lo) + ", " +
                       app::shortest_text(hi) + "], got '" + text(column) + "'");
    }
    return *v;
  }
  // a whole number in [lo, hi]
  double count(const std::string& column, double lo, double hi) const {
    const double v = number(column, lo, hi);
    if (v != std::floor(v)) throw UsageError(where_ + ": column '" + column + "': '" + text(column) + "' is not whole");
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const { throw UsageError(where_ + ": " + what); }
  const std::string& where() const { return where_; }

private:
  const std::vector<std::string>& header_;
  const std::vector<std::string>& cells_;
  const std::string& where_;
};

constexpr double most_trials = 1e6, most_steps = 1e6, most_plays = 1e5;

CurveRow single_row(const CurveCells& c) {
  CurveRow r;
  r.trial = c.count("trial", 0, most_trials);
  const double starts = c.count("starts", 1, most_plays);
  const double successes = c.count("successes", 0, starts);
  r.success_rate = c.number("success_rate", 0, 1);
  const double holes = c.count("hole_plays", 0, starts), wins = c.count("success_plays", 0, starts),
               others = c.count("other_plays", 0, starts);
  if (holes + wins + others != starts) c.fail("hole, success and other plays do not add up to the starts");
  if (successes != wins) c.fail("columns 'successes' and 'success_plays' differ");
  // the rate is written with 4 decimals
  if (std::abs(r.success_rate - successes / starts) > 5e-5) c.fail("column 'success_rate' is not successes / starts");
  r.holes = holes > 0;
  r.wins = wins > 0;
  r.hole_steps = c.number("hole_mean_steps", 0, most_steps);
  r.win_steps = c.number("success_mean_steps", 0, most_steps);
  (void)c.number("other_mean_steps", 0, most_steps);
  return r;
}

CurveRow sweep_row(const CurveCells& c) {
  CurveRow r;
  r.value = c.text("value");
  if (r.value.empty()) c.fail("column 'value' is empty");
  app::require_gnuplot_text(c.where() + ": column 'value'", r.value);
  r.trial = c.count("trial", 0, most_trials);
  const double runs = c.count("runs", 1, most_plays);
  r.success_rate = c.number("success_rate_mean", 0, 1);
  r.success_rate_sd = c.number("success_rate_sd", 0, 1);
  r.holes = c.count("hole_runs", 0, runs) > 0;
  r.hole_steps = c.number("hole_steps_mean", 0, most_steps);
  r.hole_sd = c.number("hole_steps_sd", 0, most_steps);
  r.wins = c.count("success_runs", 0, runs) > 0;
  r.win_steps = c.number("success_steps_mean", 0, most_steps);
  r.win_sd = c.number("success_steps_sd", 0, most_steps);
  return r;
}

// the curve file's rows, every column of its kind checked, trials rising within each series
std::vector<CurveRow> read_rows(const std::string& path, bool& aggregated) {
  const std::string text = read_text_file(path, 64u << 20);
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<CurveRow> rows;
  std::map<std::string, double> last_trial;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    const std::string where = path + ":" + std::to_string(number);
    if (header.empty()) {
      header = cells;
      aggregated = header == sweep_columns;
      if (!aggregated && header != single_columns) {
        throw UsageError(where +
                         ": not a learning curve (brio train --curve or brio sweep --curves): expected the "
                         "columns of docs/cli.md");
      }
      continue;
    }
    if (cells.size() != header.size()) {
      throw UsageError(where + ": expected " + std::to_string(header.size()) + " columns, got " +
                       std::to_string(cells.size()));
    }
    const CurveCells c(header, cells, where);
    CurveRow row = aggregated ? sweep_row(c) : single_row(c);
    const auto [it, first] = last_trial.emplace(row.value, row.trial);
    if (!first && row.trial <= it->second) c.fail("column 'trial': the trials of a series must rise");
    it->second = row.trial;
    rows.push_back(std::move(row));
  }
  if (header.empty()) throw UsageError(path + ":1: not a learning curve (the file is empty)");
  if (rows.empty()) throw UsageError(path + ": the curve has no rows");
  return rows;
}

int run(const PlotOptions& o) {
  if (o.png.empty()) throw UsageError("--png: the picture to write is required");
  require_writable_outputs({{"--png", o.png}});
  app::require_gnuplot_text("--title", o.title);
  app::require_gnuplot_text("--png", o.png);
  require_distinct_files({{"--curves", o.curves}}, {{"--png", o.png}});
  bool aggregated = false;
  const auto rows = read_rows(o.curves, aggregated);
  // one series per value (a single run's curve is one series)
  std::vector<std::string> order;
  std::map<std::string, std::string> data;
  for (const CurveRow& row : rows) {
    if (!o.values.empty() && std::find(o.values.begin(), o.values.end(), row.value) == o.values.end()) continue;
    if (!data.count(row.value)) order.push_back(row.value);
    const auto cell = [](bool present, double v) { return present ? app::shortest_text(v) : std::string("NaN"); };
    data[row.value] += app::shortest_text(row.trial) + " " + cell(row.holes, row.hole_steps) + " " +
                       cell(row.holes, row.hole_sd) + " " + cell(row.wins, row.win_steps) + " " +
                       cell(row.wins, row.win_sd) + " " + app::shortest_text(row.success_rate) + " " +
                       app::shortest_text(row.success_rate_sd) + "\n";
  }
  if (order.empty()) throw UsageError("--value: no such value in " + o.curves);
  const auto dir = app::temporary_beside(std::filesystem::temp_directory_path() / "brio-curves");
  std::filesystem::create_directories(dir);
  const std::filesystem::path temp_png = app::temporary_beside(o.png).string() + ".png";
  const std::string title = o.title.empty() ? "Greedy plays every 10th trial" : o.title;
  std::string script = "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'\nset output " +
                       app::gnuplot_single_quoted(temp_png.string()) + "\nset title " +
                       app::gnuplot_single_quoted(title) +
                       "\nset xlabel 'training trials'\nset ylabel 'steps per play (actions)'\n"
                       "set y2label 'plays that succeed (fraction)'\nset yrange [0:650]\nset y2range [0:1.05]\n"
                       "set ytics nomirror\nset y2tics 0.2\nset grid\nset key outside bottom center horizontal\n"
                       "set datafile missing 'NaN'\nset style fill transparent solid 0.15 noborder\nplot ";
  static const char* colours[][3] = {{"#d62728", "#2ca02c", "#1f77b4"},
                                     {"#ff9896", "#98df8a", "#aec7e8"},
                                     {"#8c564b", "#17becf", "#9467bd"},
                                     {"#e377c2", "#bcbd22", "#7f7f7f"}};
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::string file = (dir / ("series" + std::to_string(k) + ".txt")).string();
    write_file_atomically(file, data[order[k]]);
    const auto& c = colours[k % 4];
    const std::string name = order.size() > 1 || aggregated ? " (" + order[k] + ")" : "";
    const std::string f = app::gnuplot_single_quoted(file);
    script += std::string(k ? ", " : "") + f + " using 1:($2-$3):($2+$3) with filledcurves lc rgb '" + c[0] +
              "' notitle, " + f + " using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb '" + c[0] + "' title " +
              app::gnuplot_single_quoted("Terminal = hole" + name) + ", " + f +
              " using 1:($4-$5):($4+$5) with filledcurves lc rgb '" + c[1] + "' notitle, " + f +
              " using 1:4 with linespoints lw 2 pt 5 ps 0.6 lc rgb '" + c[1] + "' title " +
              app::gnuplot_single_quoted("Terminal = success" + name) + ", " + f +
              " using 1:6 axes x1y2 with lines dt 2 lw 1.5 lc rgb '" + c[2] + "' title " +
              app::gnuplot_single_quoted("success rate" + name);
  }
  script += "\n";
  write_file_atomically(dir / "plot.gp", script);
  app::finish_gnuplot_png(dir, temp_png, o.png, "--png");
  return exit_ok;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  static PlotOptions o;
  auto* c = app.add_subcommand("plot", "Draw learning curves like the thesis's Figures 4.7 and 4.8 (needs gnuplot)");
  c->add_option("--curves", o.curves, "a curve CSV of brio train --curve or brio sweep --curves")->required();
  c->add_option("--png", o.png, "the PNG to write")->required();
  c->add_option("--value", o.values, "with a sweep's curves: draw only these values (repeatable)");
  c->add_option("--title", o.title, "the plot's title");
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
