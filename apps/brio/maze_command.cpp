// brio maze check | info: validate a maze file and describe it.
#include "cli_support.hpp"

#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>
#include <brio/maze_path.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

namespace brio::cli {
namespace {

nlohmann::json describe(const Maze& maze, const std::string& file) {
  auto point = [](const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); };
  nlohmann::json j;
  j["file"] = file;
  j["name"] = maze.name();
  j["source"] = maze.def().source;
  j["field_m"] = point(maze.field());
  j["frame"] = {{"thickness_m", maze.frame().thickness}, {"height_m", maze.frame().height}};
  j["walls"] = maze.walls().size();
  j["holes"] = maze.holes().size();
  j["start_m"] = point(maze.start());
  if (maze.goal()) {
    j["goal"] = {{"centre_m", point(maze.goal()->centre)}, {"radius_m", maze.goal()->radius}};
  } else {
    j["goal"] = nullptr;
  }
  j["path_waypoints"] = maze.path().size();
  j["path_length_m"] = MazePath(maze.path()).length();
  nlohmann::json areas = nlohmann::json::array();
  for (const auto& a : maze.areas()) {
    areas.push_back(
        {{"name", a.name}, {"min_m", point(a.min)}, {"max_m", point(a.max)}, {"subgoal_m", point(a.subgoal)}});
  }
  j["areas"] = areas;
  return j;
}

}  // namespace

void add_maze_commands(CLI::App& app, int& exit_code) {
  auto* maze = app.add_subcommand("maze", "Check and describe maze files");
  maze->require_subcommand(1);
  add_maze_regions_command(*maze, exit_code);

  static std::string check_target;
  auto* check = maze->add_subcommand("check", "Validate a maze file or built-in maze; exit 2 on any problem");
  check->add_option("maze", check_target, "maze file or built-in name (classic, medium, easy, two-holes)")->required();
  check->callback([&exit_code] {
    const auto path = resolve_maze_path(check_target);
    const Maze m = load_maze(path);
    std::cout << path.string() << ": ok: maze '" << m.name() << "', " << m.walls().size() << " walls, "
              << m.holes().size() << " holes, " << m.path().size() << " path waypoints, " << m.areas().size()
              << " areas\n";
    exit_code = exit_ok;
  });

  static std::string info_target;
  static bool info_json = false;
  auto* info = maze->add_subcommand("info", "Describe a maze: field, walls, holes, start, goal, path, areas");
  info->add_option("maze", info_target, "maze file or built-in name")->required();
  info->add_flag("--json", info_json, "print one JSON object instead of text");
  info->callback([&exit_code] {
    const auto path = resolve_maze_path(info_target);
    const Maze m = load_maze(path);
    const auto j = describe(m, path.string());
    if (info_json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "maze        " << m.name() << " (" << path.string() << ")\n";
      if (!m.def().source.empty()) std::cout << "source      " << m.def().source << "\n";
      std::cout << "field       " << m.field().x() << " x " << m.field().y() << " m\n";
      std::cout << "walls       " << m.walls().size() << " (plus a frame " << m.frame().thickness << " m thick)\n";
      std::cout << "holes       " << m.holes().size() << "\n";
      std::cout << "start       (" << m.start().x() << ", " << m.start().y() << ") m\n";
      if (m.goal()) {
        std::cout << "goal        (" << m.goal()->centre.x() << ", " << m.goal()->centre.y() << ") m, radius "
                  << m.goal()->radius << " m\n";
      } else {
        std::cout << "goal        none\n";
      }
      std::cout << "path        " << m.path().size() << " waypoints, " << MazePath(m.path()).length() << " m long\n";
      std::cout << "areas       " << m.areas().size() << "\n";
    }
    exit_code = exit_ok;
  });
}

}  // namespace brio::cli
