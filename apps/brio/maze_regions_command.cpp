// brio maze regions: the maze cut into learning areas along its path (or the areas its file gives), printed, as
// JSON, drawn over the board (gnuplot), or written into a copy of the maze file.
#include "cli_support.hpp"
#include "gnuplot.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_areas.hpp>
#include <brio/maze_format.hpp>
#include <brio/maze_path.hpp>

#include <cstdio>
#include <tuple>
#include <iostream>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

struct RegionsOptions {
  std::string maze;
  AreaOptions areas;
  bool from_file = false;
  bool json = false;
  std::string png;
  std::string out;
};

struct AreaReport {
  Area area;
  double from_m = 0.0, to_m = 0.0;  // the stretch of path (arc length); both 0 without an entry
  std::vector<int> holes;           // reachable holes, 0-based
};

std::vector<AreaReport> report(const Maze& maze, const std::vector<Area>& areas, const AreaOptions& o) {
  const MazePath path(maze.path());
  const auto holes = reachable_holes(maze, areas, o);
  std::vector<AreaReport> out;
  for (std::size_t k = 0; k < areas.size(); ++k) {
    const Area& a = areas[k];
    AreaReport r{a, 0.0, 0.0, holes[k]};
    if (const auto along = area_stretch(path, a)) std::tie(r.from_m, r.to_m) = *along;
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::json to_json(const Maze& maze, const std::string& file, const std::vector<AreaReport>& areas,
                       const RegionsOptions& o) {
  auto point = [](const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); };
  nlohmann::json j;
  j["file"] = file;
  j["maze"] = maze.name();
  j["source"] = o.from_file ? "file" : "computed";
  j["path_length_m"] = MazePath(maze.path()).length();
  j["options"] = {{"max_holes", o.areas.max_holes},
                  {"margin_m", o.areas.margin},
                  {"max_length_m", o.areas.max_length},
                  {"min_length_m", o.areas.min_length},
                  {"subgoal_clearance_m", o.areas.subgoal_clearance},
                  {"ball_radius_m", o.areas.ball_radius}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : areas) {
    nlohmann::json holes = nlohmann::json::array();
    for (int h : r.holes) holes.push_back(h + 1);
    list.push_back({{"name", r.area.name},
                    {"min_m", point(r.area.min)},
                    {"max_m", point(r.area.max)},
                    {"entry_m", r.area.entry ? point(*r.area.entry) : nlohmann::json(nullptr)},
                    {"subgoal_m", point(r.area.subgoal)},
                    {"path_from_m", r.from_m},
                    {"path_to_m", r.to_m},
                    {"holes", holes}});
  }
  j["areas"] = list;
  return j;
}

void print_text(const Maze& maze, const std::vector<AreaReport>& areas, const RegionsOptions& o) {
  std::printf("maze '%s': %zu areas (%s), path %.3f m\n", maze.name().c_str(), areas.size(),
              o.from_file ? "from the file" : "computed", MazePath(maze.path()).length());
  std::printf("%-8s %-15s %-33s %-17s %-17s %s\n", "area", "path (m)", "rectangle (m)", "entry (m)", "subgoal (m)",
              "reachable holes");
  for (const auto& r : areas) {
    char stretch[40], rect[80], entry[40], subgoal[40];
    std::snprintf(stretch, sizeof stretch, "%.3f-%.3f", r.from_m, r.to_m);
    std::snprintf(rect, sizeof rect, "(%.4f,%.4f)-(%.4f,%.4f)", r.area.min.x(), r.area.min.y(), r.area.max.x(),
                  r.area.max.y());
    if (r.area.entry) {
      std::snprintf(entry, sizeof entry, "(%.4f,%.4f)", r.area.entry->x(), r.area.entry->y());
    } else {
      std::snprintf(entry, sizeof entry, "-");
    }
    std::snprintf(subgoal, sizeof subgoal, "(%.4f,%.4f)", r.area.subgoal.x(), r.area.subgoal.y());
    std::string holes;
    for (int h : r.holes) holes += (holes.empty() ? "" : ", ") + std::to_string(h + 1);
    std::printf("%-8s %-15s %-33s %-17s %-17s %zu%s%s\n", r.area.name.c_str(), stretch, rect, entry, subgoal,
                r.holes.size(), holes.empty() ? "" : ": ", holes.c_str());
  }
}

void draw(const Maze& maze, const std::vector<AreaReport>& areas, const std::string& png) {
  app::require_gnuplot_text("--png", png);
  app::require_gnuplot_text("maze name", maze.name());
  for (const AreaReport& a : areas) app::require_gnuplot_text("area name", a.area.name);
  const auto dir = app::temporary_beside(std::filesystem::temp_directory_path() / "brio-regions");
  std::filesystem::create_directories(dir);
  const std::filesystem::path temp_png = app::temporary_beside(png).string() + ".png";
  const double fx = maze.field().x(), fy = maze.field().y();
  char buf[400];
  std::string s = "set terminal pngcairo size 1200,1040 enhanced font 'DejaVu Sans,11'\nset output " +
                  app::gnuplot_single_quoted(temp_png.string()) + "\nset title " +
                  app::gnuplot_single_quoted("maze '" + maze.name() + "': " + std::to_string(areas.size()) +
                                             " areas (subgoal: star, entry: triangle)") +
                  "\nset size ratio -1\nunset key\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n";
  std::snprintf(buf, sizeof buf, "set xrange [-0.005:%g]\nset yrange [-0.005:%g]\n", fx + 0.005, fy + 0.005);
  s += buf;
  std::snprintf(buf, sizeof buf,
                "set object 1 rect from 0,0 to %g,%g back fc rgb '#f3e3c3' fs solid 1.0 border lc rgb '#8b6b3e' lw 2\n",
                fx, fy);
  s += buf;
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                  "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  int object = 2;
  for (std::size_t k = 0; k < areas.size(); ++k) {
    const Area& a = areas[k].area;
    std::snprintf(buf, sizeof buf,
                  "set object %d rect from %g,%g to %g,%g fc rgb '%s' fs transparent solid 0.12 border lc rgb '%s' "
                  "lw 2\n",
                  object++, a.min.x(), a.min.y(), a.max.x(), a.max.y(), colours[k % 8], colours[k % 8]);
    s += buf;
    std::snprintf(buf, sizeof buf, "set label %zu %s at %g,%g front tc rgb '%s' font 'DejaVu Sans Bold,12'\n", k + 1,
                  app::gnuplot_single_quoted(a.name).c_str(), a.min.x() + 0.002, a.max.y() - 0.005, colours[k % 8]);
    s += buf;
  }
  for (const Wall& w : maze.walls()) {
    const auto c = wall_corners(w);
    std::snprintf(buf, sizeof buf,
                  "set object %d polygon from %g,%g to %g,%g to %g,%g to %g,%g to %g,%g front fc rgb '#8b6b3e' fs "
                  "solid 1.0 noborder\n",
                  object++, c[0].x(), c[0].y(), c[1].x(), c[1].y(), c[2].x(), c[2].y(), c[3].x(), c[3].y(), c[0].x(),
                  c[0].y());
    s += buf;
  }
  for (const Hole& h : maze.holes()) {
    std::snprintf(buf, sizeof buf, "set object %d circle at %g,%g size %g front fc rgb '#3b2f2a' fs solid 1.0\n",
                  object++, h.centre.x(), h.centre.y(), h.radius);
    s += buf;
  }
  // the path, the entries and the subgoals as data
  std::string path_data, marks;
  for (const Vec2& p : maze.path()) {
    std::snprintf(buf, sizeof buf, "%g %g\n", p.x(), p.y());
    path_data += buf;
  }
  for (std::size_t k = 0; k < areas.size(); ++k) {
    const Area& a = areas[k].area;
    const Vec2 e = a.entry.value_or(a.subgoal);
    std::snprintf(buf, sizeof buf, "%g %g %g %g %zu\n", e.x(), e.y(), a.subgoal.x(), a.subgoal.y(), k % 8);
    marks += buf;
  }
  write_file_atomically(dir / "path.txt", path_data.empty() ? "NaN NaN\n" : path_data);
  write_file_atomically(dir / "marks.txt", marks.empty() ? "NaN NaN NaN NaN 0\n" : marks);
  std::string palette = "set palette defined (";
  for (int k = 0; k < 8; ++k) palette += std::string(k ? ", " : "") + std::to_string(k) + " '" + colours[k] + "'";
  s += palette + ")\nset cbrange [0:7]\nunset colorbox\n";
  const std::string path_file = app::gnuplot_single_quoted((dir / "path.txt").string());
  const std::string marks_file = app::gnuplot_single_quoted((dir / "marks.txt").string());
  s += "plot " + path_file + " using 1:2 with lines lw 2 dt 2 lc rgb '#555555', " + marks_file +
       " using 1:2:5 with points pt 9 ps 2 lc palette, " + marks_file +
       " using 3:4:5 with points pt 3 ps 3 lw 2 lc palette\n";
  write_file_atomically(dir / "plot.gp", s);
  app::finish_gnuplot_png(dir, temp_png, png, "--png");
}

// the maze file's own text (its comments kept) with its area lines replaced by areas; checked by parsing it back
void write_with_areas(const std::filesystem::path& file, const Maze& maze, const std::vector<Area>& areas,
                      const AreaOptions& o, const std::string& out) {
  const std::string text = read_text_file(file, 64u << 20);
  std::string kept;
  for (const auto& line : split(text, '\n')) {
    const auto first = line.find_first_not_of(" \t");
    const bool area_line = first != std::string::npos && line.compare(first, 5, "area ") == 0;
    const bool area_comment = line.rfind("# areas", 0) == 0;
    if (!area_line && !area_comment) kept += line + "\n";
  }
  while (kept.size() >= 2 && kept[kept.size() - 1] == '\n' && kept[kept.size() - 2] == '\n') kept.pop_back();
  char head[300];
  std::snprintf(head, sizeof head,
                "\n# areas computed by brio maze regions (at most %d reachable holes, margin %g-%g m, stretches %g-%g "
                "m): name x0 y0 x1 y1 subgoal_x subgoal_y entry_x entry_y\n",
                o.max_holes, o.min_margin, o.margin, o.min_length, o.max_length);
  MazeDef def = maze.def();
  def.areas = areas;
  // format_maze writes numbers exactly; its area lines are the ones to append
  const std::string formatted = format_maze(Maze(def));
  std::string lines;
  for (const auto& line : split(formatted, '\n')) {
    if (line.rfind("area ", 0) == 0) lines += line + "\n";
  }
  const std::string result = kept + head + lines;
  if (!(parse_maze(result, out).def() == def)) throw Error("maze regions: the written maze does not read back equal");
  write_file_atomically(out, result);
}

int run(const RegionsOptions& o) {
  o.areas.validate();
  require_writable_outputs({{"--png", o.png}, {"--out", o.out}});
  const auto file = resolve_maze_path(o.maze);
  require_distinct_files({{"maze", file.string()}}, {{"--png", o.png}, {"--out", o.out}});
  const Maze maze = load_maze(file);
  std::vector<Area> areas;
  if (o.from_file) {
    if (maze.areas().empty())
      throw UsageError("--from-file: maze '" + maze.name() + "' has no areas in " + file.string());
    areas = maze.areas();
  } else {
    try {
      areas = compute_areas(maze, o.areas);
    } catch (const Error& e) {
      throw UsageError(file.string() + ": " + e.what());
    }
  }
  const auto reports = report(maze, areas, o.areas);
  if (o.json) {
    std::cout << to_json(maze, file.string(), reports, o).dump(2) << "\n";
  } else {
    print_text(maze, reports, o);
  }
  if (!o.png.empty()) draw(maze, reports, o.png);
  if (!o.out.empty()) write_with_areas(file, maze, areas, o.areas, o.out);
  return exit_ok;
}

}  // namespace

void add_maze_regions_command(CLI::App& maze, int& exit_code) {
  static RegionsOptions o;
  auto* c = maze.add_subcommand("regions",
                                "Cut a maze into learning areas along its marked path (at most --max-holes reachable "
                                "holes each), print them, draw them (--png), write them into a maze file (--out)");
  c->add_option("maze", o.maze, "maze file or built-in name")->required();
  c->add_option("--max-holes", o.areas.max_holes, "most holes the ball can reach in one area (default 2)")
      ->check(CLI::Range(0, 1000));
  c->add_option("--margin", o.areas.margin, "how far an area reaches around its stretch of path (m, default 0.02)");
  c->add_option("--max-length", o.areas.max_length, "longest stretch of path in one area (m, default 0.12)");
  c->add_option("--min-length", o.areas.min_length, "shortest stretch of path an area may have (m, default 0.01)");
  c->add_flag("--from-file", o.from_file, "report the areas the maze file gives instead of computing them");
  c->add_flag("--json", o.json, "print one JSON object instead of text");
  c->add_option("--png", o.png, "draw the areas over the board into this PNG (gnuplot)");
  c->add_option("--out", o.out, "write the maze with the computed areas to this .maze file");
  c->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
