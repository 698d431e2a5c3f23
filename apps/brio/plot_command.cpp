// brio plot: learning curves drawn like the thesis's Figures 4.7 and 4.8: steps per greedy play against training
// trials, for plays that ended in a hole and plays that succeeded, mean and spread over runs, and the success rate.
#include "cli_support.hpp"

#include "gnuplot.hpp"

#include <filesystem>
#include <map>
#include <sstream>

namespace brio::cli {
namespace {

struct PlotOptions {
  std::string curves, png, title;
  std::vector<std::string> values;
};

// the curve file's rows as name -> text, with its header's columns checked
std::vector<std::map<std::string, std::string>> read_rows(const std::string& path, bool& aggregated) {
  const std::string text = read_text_file(path, 64u << 20);
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size()) {
      throw UsageError(path + ":" + std::to_string(number) + ": expected " + std::to_string(header.size()) +
                       " columns, got " + std::to_string(cells.size()));
    }
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(std::move(row));
  }
  auto has = [&](const char* c) { return std::find(header.begin(), header.end(), c) != header.end(); };
  aggregated = has("success_steps_mean");
  const bool single = has("success_mean_steps");
  if (!aggregated && !single) {
    throw UsageError(path + ":1: not a learning curve (brio train --curve or brio sweep --curves)");
  }
  if (rows.empty()) throw UsageError(path + ": the curve has no rows");
  return rows;
}

double number_in(const std::map<std::string, std::string>& row, const std::string& column, const std::string& path) {
  const auto v = parse_finite(row.at(column));
  if (!v) throw UsageError(path + ": column '" + column + "': '" + row.at(column) + "' is not a finite number");
  return *v;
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
  for (const auto& row : rows) {
    const std::string value = aggregated ? row.at("value") : "run";
    if (!o.values.empty() && std::find(o.values.begin(), o.values.end(), value) == o.values.end()) continue;
    if (!data.count(value)) order.push_back(value);
    const double trial = number_in(row, "trial", o.curves);
    char line[300];
    if (aggregated) {
      const bool holes = number_in(row, "hole_runs", o.curves) > 0, wins = number_in(row, "success_runs", o.curves) > 0;
      std::snprintf(line, sizeof line, "%g %s %s %s %s %g %g\n", trial,
                    holes ? row.at("hole_steps_mean").c_str() : "NaN", holes ? row.at("hole_steps_sd").c_str() : "NaN",
                    wins ? row.at("success_steps_mean").c_str() : "NaN",
                    wins ? row.at("success_steps_sd").c_str() : "NaN", number_in(row, "success_rate_mean", o.curves),
                    number_in(row, "success_rate_sd", o.curves));
    } else {
      const bool holes = number_in(row, "hole_plays", o.curves) > 0,
                 wins = number_in(row, "success_plays", o.curves) > 0;
      std::snprintf(line, sizeof line, "%g %s 0 %s 0 %g 0\n", trial, holes ? row.at("hole_mean_steps").c_str() : "NaN",
                    wins ? row.at("success_mean_steps").c_str() : "NaN", number_in(row, "success_rate", o.curves));
    }
    data[value] += line;
  }
  if (order.empty()) throw UsageError("--value: no such value in " + o.curves);
  for (const std::string& v : order) app::require_gnuplot_text(o.curves + ": a value in its value column", v);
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
