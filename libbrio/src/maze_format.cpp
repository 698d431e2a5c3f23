#include "brio/maze_format.hpp"

#include "brio/error.hpp"
#include "brio/file_output.hpp"
#include "file_io.hpp"
#include "number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace brio {
namespace {

constexpr std::size_t max_line_length = 4096;
constexpr std::size_t max_reported = 50;

struct Token {
  std::string_view text;
  int column;  // 1-based
};

struct Diagnostic {
  int line;
  int column;
  std::string message;
};

// one optional value per wall/hole that may fall back to a file-wide default
struct PendingWall {
  Wall wall;
  bool explicit_size;
};
struct PendingHole {
  Hole hole;
  bool explicit_radius;
};

class Parser {
public:
  Parser(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  Maze run() {
    std::size_t pos = 0;
    int line = 0;
    while (pos <= text_.size() && diagnostics_.size() < max_reported) {
      const std::size_t end = std::min(text_.find('\n', pos), text_.size());
      ++line;
      std::string_view row = text_.substr(pos, end - pos);
      if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
      if (row.size() > max_line_length) {
        error(line, 1, "line is longer than " + std::to_string(max_line_length) + " characters");
      } else {
        parse_line(row, line);
      }
      if (end == text_.size()) break;
      pos = end + 1;
    }
    if (!seen_header_ && diagnostics_.empty()) {
      error(1, 1, "expected the header 'brio-maze " + std::to_string(maze_format_version) + "', the file is empty");
    }
    require("name", "name NAME");
    require("field", "field WIDTH DEPTH");
    require("start", "start X Y");
    fail();
    return build();
  }

private:
  void error(int line, int column, std::string message) {
    if (diagnostics_.size() < max_reported) diagnostics_.push_back({line, column, std::move(message)});
  }

  void require(const std::string& keyword, const std::string& usage) {
    if (seen_header_ && !singletons_.count(keyword)) {
      error(last_line_ > 0 ? last_line_ : 1, 1, "missing required line '" + usage + "'");
    }
  }

  [[noreturn]] void throw_all() {
    std::string message;
    for (const auto& d : diagnostics_) {
      if (!message.empty()) message += '\n';
      message += source_ + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": error: " + d.message;
    }
    const auto& first = diagnostics_.front();
    throw ParseError(message, source_, first.line, first.column);
  }

  void fail() {
    if (!diagnostics_.empty()) throw_all();
  }

  static std::vector<Token> split(std::string_view row) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < row.size()) {
      while (i < row.size() && (row[i] == ' ' || row[i] == '\t')) ++i;
      if (i >= row.size() || row[i] == '#') break;
      const std::size_t start = i;
      while (i < row.size() && row[i] != ' ' && row[i] != '\t') ++i;
      tokens.push_back({row.substr(start, i - start), static_cast<int>(start + 1)});
    }
    return tokens;
  }

  std::optional<double> number(const Token& t, int line, const std::string& what) {
    double value = 0.0;
    const char* first = t.text.data();
    const char* last = first + t.text.size();
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range) {
      error(line, t.column, what + " is out of range: '" + std::string(t.text) + "'");
      return std::nullopt;
    }
    if (ec != std::errc() || ptr != last) {
      error(line, t.column, "expected a number for " + what + ", got '" + std::string(t.text) + "'");
      return std::nullopt;
    }
    if (!std::isfinite(value)) {
      error(line, t.column, what + " must be a finite number, got '" + std::string(t.text) + "'");
      return std::nullopt;
    }
    return value;
  }

  // reads tokens[1..] as numbers named by names; count must be one of the allowed counts
  std::optional<std::vector<double>> numbers(const std::vector<Token>& tokens, std::size_t first, int line,
                                             const std::vector<std::string>& names,
                                             std::initializer_list<std::size_t> allowed, const std::string& usage) {
    const std::size_t given = tokens.size() - first;
    bool ok = false;
    for (std::size_t n : allowed) ok = ok || n == given;
    if (!ok) {
      const int column = given > names.size() ? tokens[first + names.size()].column : tokens[0].column;
      error(line, column, "wrong number of values, expected '" + usage + "'");
      return std::nullopt;
    }
    std::vector<double> values;
    bool good = true;
    for (std::size_t i = 0; i < given; ++i) {
      auto v = number(tokens[first + i], line,
                      tokens[0].text == std::string_view("area") ? std::string(names[i])
                                                                 : std::string(tokens[0].text) + " " + names[i]);
      good = good && v.has_value();
      values.push_back(v.value_or(0.0));
    }
    if (!good) return std::nullopt;
    return values;
  }

  bool once(const std::string& keyword, int line, int column) {
    auto [it, inserted] = singletons_.emplace(keyword, line);
    if (!inserted) {
      error(line, column, "'" + keyword + "' given twice (first on line " + std::to_string(it->second) + ")");
    }
    return inserted;
  }

  static std::string_view rest_of_line(std::string_view row, const Token& keyword) {
    std::size_t start = static_cast<std::size_t>(keyword.column - 1) + keyword.text.size();
    std::string_view rest = row.substr(std::min(start, row.size()));
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    return rest;
  }

  bool room(std::size_t count, std::size_t limit, int line, const std::string& what) {
    if (count < limit) return true;
    if (count == limit) error(line, 1, "too many " + what + " (limit " + std::to_string(limit) + ")");
    return false;
  }

  void parse_line(std::string_view row, int line) {
    const auto tokens = split(row);
    if (tokens.empty()) return;
    last_line_ = line;
    const std::string keyword(tokens[0].text);
    const int col = tokens[0].column;
    if (!seen_header_) {
      if (keyword != "brio-maze") {
        error(line, col,
              "expected the header 'brio-maze " + std::to_string(maze_format_version) +
                  "' before anything else, got '" + keyword + "'");
        seen_header_ = true;
        return;
      }
      seen_header_ = true;
      if (tokens.size() != 2) {
        error(line, col, "expected 'brio-maze " + std::to_string(maze_format_version) + "'");
      } else if (tokens[1].text != std::to_string(maze_format_version)) {
        error(line, tokens[1].column,
              "unsupported format version '" + std::string(tokens[1].text) + "', this library reads version " +
                  std::to_string(maze_format_version));
      }
      return;
    }
    if (keyword == "brio-maze") {
      error(line, col, "the header 'brio-maze' may appear only once, on the first line");
    } else if (keyword == "name") {
      if (!once(keyword, line, col)) return;
      if (tokens.size() != 2) {
        error(line, col, "expected 'name NAME' with a one-word name");
        return;
      }
      def_.name = std::string(tokens[1].text);
    } else if (keyword == "source") {
      if (!once(keyword, line, col)) return;
      def_.source = std::string(rest_of_line(row, tokens[0]));
    } else if (keyword == "field") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"width", "depth"}, {2}, "field WIDTH DEPTH")) {
        def_.field = {(*v)[0], (*v)[1]};
      }
    } else if (keyword == "frame") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"thickness", "height"}, {2}, "frame THICKNESS HEIGHT")) {
        def_.frame = {(*v)[0], (*v)[1]};
      }
    } else if (keyword == "wall-size") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"thickness", "height"}, {2}, "wall-size THICKNESS HEIGHT")) {
        wall_size_ = {(*v)[0], (*v)[1]};
      }
    } else if (keyword == "hole-radius") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"radius"}, {1}, "hole-radius RADIUS")) hole_radius_ = (*v)[0];
    } else if (keyword == "start") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"x", "y"}, {2}, "start X Y")) def_.start = {(*v)[0], (*v)[1]};
    } else if (keyword == "goal") {
      if (!once(keyword, line, col)) return;
      if (auto v = numbers(tokens, 1, line, {"x", "y", "radius"}, {3}, "goal X Y RADIUS")) {
        def_.goal = Goal{{(*v)[0], (*v)[1]}, (*v)[2]};
      }
    } else if (keyword == "wall") {
      if (!room(walls_.size(), MazeLimits::max_walls, line, "walls")) return;
      if (auto v = numbers(tokens, 1, line, {"x0", "y0", "x1", "y1", "thickness", "height"}, {4, 6},
                           "wall X0 Y0 X1 Y1 [THICKNESS HEIGHT]")) {
        Wall w{{(*v)[0], (*v)[1]}, {(*v)[2], (*v)[3]}, 0.0, 0.0};
        if (v->size() == 6) {
          w.thickness = (*v)[4];
          w.height = (*v)[5];
        }
        walls_.push_back({w, v->size() == 6});
        wall_lines_.push_back(line);
      }
    } else if (keyword == "hole") {
      if (!room(holes_.size(), MazeLimits::max_holes, line, "holes")) return;
      if (auto v = numbers(tokens, 1, line, {"x", "y", "radius"}, {2, 3}, "hole X Y [RADIUS]")) {
        holes_.push_back({{{(*v)[0], (*v)[1]}, v->size() == 3 ? (*v)[2] : 0.0}, v->size() == 3});
        hole_lines_.push_back(line);
      }
    } else if (keyword == "path") {
      if (!room(def_.path.size(), MazeLimits::max_path, line, "path waypoints")) return;
      if (auto v = numbers(tokens, 1, line, {"x", "y"}, {2}, "path X Y")) {
        def_.path.emplace_back((*v)[0], (*v)[1]);
        path_lines_.push_back(line);
      }
    } else if (keyword == "area") {
      if (!room(def_.areas.size(), MazeLimits::max_areas, line, "areas")) return;
      if (tokens.size() < 2) {
        error(line, col, "expected 'area NAME X0 Y0 X1 Y1 SUBGOAL_X SUBGOAL_Y [ENTRY_X ENTRY_Y]'");
        return;
      }
      if (auto v = numbers(tokens, 2, line,
                           {"area x0", "area y0", "area x1", "area y1", "subgoal x", "subgoal y", "entry x", "entry y"},
                           {6, 8}, "area NAME X0 Y0 X1 Y1 SUBGOAL_X SUBGOAL_Y [ENTRY_X ENTRY_Y]")) {
        Area a{std::string(tokens[1].text), {(*v)[0], (*v)[1]}, {(*v)[2], (*v)[3]}, {(*v)[4], (*v)[5]}, std::nullopt};
        if (v->size() == 8) a.entry = Vec2((*v)[6], (*v)[7]);
        def_.areas.push_back(std::move(a));
        area_lines_.push_back(line);
      }
    } else {
      error(line, col,
            "unknown keyword '" + keyword +
                "'; expected one of name, source, field, frame, wall-size, hole-radius, start, goal, "
                "wall, hole, path, area");
    }
  }

  int line_of(const MazeProblem& p) const {
    auto at = [&](const std::vector<int>& lines) {
      return p.index < lines.size() ? lines[p.index] : (lines.empty() ? 1 : lines.back());
    };
    auto single = [&](const char* keyword) {
      auto it = singletons_.find(keyword);
      return it == singletons_.end() ? 1 : it->second;
    };
    switch (p.element) {
      case MazeElement::name: return single("name");
      case MazeElement::field: return single("field");
      case MazeElement::frame: return single("frame");
      case MazeElement::wall: return at(wall_lines_);
      case MazeElement::hole: return at(hole_lines_);
      case MazeElement::start: return single("start");
      case MazeElement::goal: return single("goal");
      case MazeElement::path: return at(path_lines_);
      case MazeElement::area: return at(area_lines_);
    }
    return 1;
  }

  Maze build() {
    for (const auto& w : walls_) {
      Wall wall = w.wall;
      if (!w.explicit_size) {
        wall.thickness = wall_size_.thickness;
        wall.height = wall_size_.height;
      }
      def_.walls.push_back(wall);
    }
    for (const auto& h : holes_) {
      Hole hole = h.hole;
      if (!h.explicit_radius) hole.radius = hole_radius_;
      def_.holes.push_back(hole);
    }
    const auto problems = find_maze_problems(def_);
    for (const auto& p : problems) error(line_of(p), 1, p.message);
    fail();
    return Maze(std::move(def_));
  }

  std::string_view text_;
  std::string source_;
  std::vector<Diagnostic> diagnostics_;
  bool seen_header_ = false;
  int last_line_ = 0;
  std::map<std::string, int> singletons_;
  MazeDef def_;
  struct {
    double thickness = Wall{}.thickness;
    double height = Wall{}.height;
  } wall_size_;
  double hole_radius_ = Hole{}.radius;
  std::vector<PendingWall> walls_;
  std::vector<PendingHole> holes_;
  std::vector<int> wall_lines_, hole_lines_, path_lines_, area_lines_;
};

std::string num(double v) { return detail::number_text(v); }

template <class T, class Key>
Key most_common(const std::vector<T>& items, Key (*key)(const T&), Key fallback) {
  std::map<Key, std::size_t> counts;
  for (const auto& item : items) ++counts[key(item)];
  Key best = fallback;
  std::size_t best_count = 0;
  for (const auto& [k, n] : counts) {
    if (n > best_count) {
      best = k;
      best_count = n;
    }
  }
  return best;
}

}  // namespace

namespace {

// the format is printable UTF-8: the first byte that does not continue a valid sequence, or a control character
// other than a tab or a line end, is reported with its line and column; a byte-order mark is named as such
void check_utf8(std::string_view text, const std::string& source) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    throw ParseError(source + ":1:1: error: the file starts with a UTF-8 byte-order mark; save it without one", source,
                     1, 1);
  }
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    // overlong forms and code points beyond U+10FFFF or in the surrogate range are not UTF-8 either
    if (ok && length == 2) ok = c >= 0xC2;
    if (ok && length == 3) {
      const auto d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xE0 && d < 0xA0) && !(c == 0xED && d >= 0xA0);
    }
    if (ok && length == 4) {
      const auto d = static_cast<unsigned char>(text[i + 1]);
      ok = c <= 0xF4 && !(c == 0xF0 && d < 0x90) && !(c == 0xF4 && d >= 0x90);
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw ParseError(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: byte " + hex +
                           " is not valid UTF-8 (the format is UTF-8 text)",
                       source, line, column);
    }
    // control characters (a terminal escape in a name, say) would be echoed raw by every tool that prints the name
    if (length == 1 && ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7F)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw ParseError(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " +
                           (c == 0 ? std::string("a NUL byte; a maze file is plain text")
                                   : "control character " + std::string(hex) +
                                         " (the format allows printable text, tabs and line ends only)"),
                       source, line, column);
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace

Maze parse_maze(std::string_view text, const std::string& source) {
  if (text.size() > max_maze_file_bytes) {
    throw ParseError(
        source + ":0:0: error: file is larger than the limit of " + std::to_string(max_maze_file_bytes) + " bytes",
        source, 0, 0);
  }
  check_utf8(text, source);
  return Parser(text, source).run();
}

Maze load_maze(const std::filesystem::path& path) {
  return parse_maze(detail::read_file(path, max_maze_file_bytes), path.string());
}

std::string format_maze(const Maze& maze) {
  const MazeDef& d = maze.def();
  using Size = std::pair<double, double>;
  const Size wall_size = most_common<Wall, Size>(
      d.walls,
      [](const Wall& w) {
        return Size{w.thickness, w.height};
      },
      Size{Wall{}.thickness, Wall{}.height});
  const double hole_radius = most_common<Hole, double>(
      d.holes, [](const Hole& h) { return h.radius; }, Hole{}.radius);

  std::ostringstream out;
  out << "brio-maze " << maze_format_version << "\n";
  out << "name " << d.name << "\n";
  if (!d.source.empty()) out << "source " << d.source << "\n";
  out << "field " << num(d.field.x()) << " " << num(d.field.y()) << "\n";
  out << "frame " << num(d.frame.thickness) << " " << num(d.frame.height) << "\n";
  out << "wall-size " << num(wall_size.first) << " " << num(wall_size.second) << "\n";
  out << "hole-radius " << num(hole_radius) << "\n";
  out << "start " << num(d.start.x()) << " " << num(d.start.y()) << "\n";
  if (d.goal) {
    out << "goal " << num(d.goal->centre.x()) << " " << num(d.goal->centre.y()) << " " << num(d.goal->radius) << "\n";
  }
  if (!d.walls.empty()) out << "\n# walls: x0 y0 x1 y1 [thickness height]\n";
  for (const auto& w : d.walls) {
    out << "wall " << num(w.a.x()) << " " << num(w.a.y()) << " " << num(w.b.x()) << " " << num(w.b.y());
    if (w.thickness != wall_size.first || w.height != wall_size.second) {
      out << " " << num(w.thickness) << " " << num(w.height);
    }
    out << "\n";
  }
  if (!d.holes.empty()) out << "\n# holes: x y [radius]\n";
  for (const auto& h : d.holes) {
    out << "hole " << num(h.centre.x()) << " " << num(h.centre.y());
    if (h.radius != hole_radius) out << " " << num(h.radius);
    out << "\n";
  }
  if (!d.path.empty()) out << "\n# the marked path, start to finish\n";
  for (const auto& p : d.path) out << "path " << num(p.x()) << " " << num(p.y()) << "\n";
  if (!d.areas.empty()) out << "\n# areas: name x0 y0 x1 y1 subgoal_x subgoal_y [entry_x entry_y]\n";
  for (const auto& a : d.areas) {
    out << "area " << a.name << " " << num(a.min.x()) << " " << num(a.min.y()) << " " << num(a.max.x()) << " "
        << num(a.max.y()) << " " << num(a.subgoal.x()) << " " << num(a.subgoal.y());
    if (a.entry) out << " " << num(a.entry->x()) << " " << num(a.entry->y());
    out << "\n";
  }
  return out.str();
}

void save_maze(const Maze& maze, const std::filesystem::path& path) { write_file_atomically(path, format_maze(maze)); }

}  // namespace brio
