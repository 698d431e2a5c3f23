#include "brio/data_files.hpp"

#include "brio/error.hpp"
#include "brio/maze_format.hpp"
#include "data_locations.hpp"

#include <algorithm>
#include <cstdlib>

namespace brio {
namespace {

bool has_data(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "mazes", ec);
}

}  // namespace

std::filesystem::path data_directory() {
  if (const char* env = std::getenv("BRIO_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!has_data(env)) {
      throw Error(std::string("BRIO_DATA_DIR=") + env + ": error: no mazes/ folder there");
    }
    return env;
  }
  for (const char* dir : {detail::install_data_dir, detail::source_data_dir}) {
    if (has_data(dir)) return dir;
  }
  throw Error(std::string("error: brio's data folder was not found (looked in ") + detail::install_data_dir + " and " +
              detail::source_data_dir + "); set BRIO_DATA_DIR");
}

const std::vector<std::string>& builtin_maze_names() {
  static const std::vector<std::string> names{"classic", "medium", "easy", "two-holes"};
  return names;
}

namespace {

// whether path_or_name names something on disk (then it is a path, not a built-in name); a link that leads nowhere
// (a loop, a dangling target) exists as a link: brio::Error says so, not "no such file"
bool names_a_file(const std::string& path_or_name) {
  std::error_code ec;
  if (std::filesystem::exists(path_or_name, ec)) return true;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path_or_name, ec))) {
    [[maybe_unused]] const auto target = std::filesystem::status(path_or_name, ec);
    throw Error(path_or_name + ": error: a symbolic link that cannot be followed: " +
                (ec ? ec.message() : std::string("its target does not exist")));
  }
  return false;
}

// "no such file, and not a built-in <what> (built-ins: a, b, ...)" for path_or_name
[[noreturn]] void no_such(const std::string& path_or_name, const std::string& what,
                          const std::vector<std::string>& names) {
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(path_or_name + ": error: no such file, and not a built-in " + what + " (built-ins: " + known + ")");
}

}  // namespace

std::filesystem::path resolve_maze_path(const std::string& path_or_name) {
  if (names_a_file(path_or_name)) return path_or_name;
  const auto& names = builtin_maze_names();
  if (std::find(names.begin(), names.end(), path_or_name) != names.end()) {
    return data_directory() / "mazes" / (path_or_name + ".maze");
  }
  no_such(path_or_name, "maze", names);
}

Maze load_maze_by_name(const std::string& path_or_name) { return load_maze(resolve_maze_path(path_or_name)); }

std::filesystem::path default_board_urdf_path() { return data_directory() / "brio_board.urdf"; }

const std::vector<std::string>& builtin_mechanism_names() {
  static const std::vector<std::string> names{"thesis", "real"};
  return names;
}

std::filesystem::path resolve_mechanism_path(const std::string& path_or_name) {
  if (path_or_name.empty() || path_or_name == "thesis") return default_board_urdf_path();
  if (names_a_file(path_or_name)) return path_or_name;
  if (path_or_name == "real") return data_directory() / "brio_board_real.urdf";
  no_such(path_or_name, "mechanism", builtin_mechanism_names());
}

}  // namespace brio
