// The maze model and text format: round trips of every built-in maze, and a clear, located error for each kind
// of bad input.
#include "check.hpp"

#include <brio/brio.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

const std::string header = "brio-maze 1\nname t\nfield 0.2 0.1\nstart 0.1 0.05\n";

// parses text expected to be rejected; checks the first problem's line and that the message holds a phrase
void expect_error(const std::string& text, int line, const std::string& phrase) {
  try {
    brio::parse_maze(text, "bad.maze");
    test::fail(__FILE__, __LINE__, "accepted bad input expected to fail with '" + phrase + "'");
  } catch (const brio::ParseError& e) {
    const std::string what = e.what();
    if (e.file() != "bad.maze" || e.line() != line || what.find(phrase) == std::string::npos ||
        what.find("bad.maze:" + std::to_string(line) + ":") != 0) {
      test::fail(__FILE__, __LINE__,
                 "expected line " + std::to_string(line) + " and '" + phrase + "', got line " +
                     std::to_string(e.line()) + ": " + what);
    }
  }
}

TEST_CASE(builtins_round_trip) {
  for (const std::string& name : brio::builtin_maze_names()) {
    const brio::Maze maze = brio::load_maze_by_name(name);
    const std::string text = brio::format_maze(maze);
    const brio::Maze again = brio::parse_maze(text, name + " (formatted)");
    CHECK(again.def() == maze.def());
    CHECK(brio::format_maze(again) == text);
  }
  // the real boards keep their measured counts and their attribution
  const brio::Maze classic = brio::load_maze_by_name("classic");
  CHECK(classic.holes().size() == 40);
  CHECK(brio::load_maze_by_name("medium").holes().size() == 16);
  CHECK(brio::load_maze_by_name("easy").holes().size() == 8);
  CHECK(!classic.def().source.empty());
  CHECK(classic.path().size() > 10);
  const brio::Maze two = brio::load_maze_by_name("two-holes");
  CHECK(two.holes().size() == 2);
  CHECK_NEAR(two.field().x(), 0.16, 1e-12);
  CHECK_NEAR(two.field().y(), 0.032, 1e-12);
}

TEST_CASE(save_and_load_a_file) {
  const auto dir = std::filesystem::temp_directory_path() / "brio_test_maze_format";
  std::filesystem::create_directories(dir);
  const auto file = dir / "classic copy.maze";
  const brio::Maze classic = brio::load_maze_by_name("classic");
  brio::save_maze(classic, file);
  CHECK(brio::load_maze(file).def() == classic.def());
  // a path that exists wins over a built-in name
  CHECK(brio::load_maze_by_name(file.string()).def() == classic.def());
  CHECK_THROWS(brio::Error, brio::load_maze_by_name("no-such-maze"));
  CHECK_THROWS(brio::Error, brio::load_maze(dir / "missing.maze"));
  // saving into a folder that does not exist fails and leaves nothing behind
  CHECK_THROWS(brio::Error, brio::save_maze(classic, dir / "nope" / "x.maze"));
  CHECK(!std::filesystem::exists(dir / "nope"));
  // an absurdly large file is refused before it is read whole
  const auto big = dir / "big.maze";
  {
    std::ofstream out(big);
    out << header;
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 1200; ++i) out << comment;
  }
  CHECK_THROWS(brio::Error, brio::load_maze(big));
  std::filesystem::remove_all(dir);
}

TEST_CASE(bad_inputs_are_located) {
  // the format is UTF-8: a byte-order mark is named, a byte that is not UTF-8 is located; UTF-8 in a comment is fine
  expect_error(
      "\xEF\xBB\xBF"
      "brio-maze 1\n",
      1, "byte-order mark");
  expect_error("brio-maze 1\nname caf\xE9\n", 2, "byte 0xE9 is not valid UTF-8");
  expect_error("brio-maze 1\n# ok \xC3\xA9\nname \xC0\xAF\n", 3, "byte 0xC0 is not valid UTF-8");
  expect_error("brio-maze 1\nname \xED\xA0\x80\n", 2, "not valid UTF-8");
  // a terminal escape in a name is refused, not echoed raw by whatever prints the name; tabs and CRLF stay fine
  expect_error("brio-maze 1\nname evil\x1b[31mred\n", 2, "control character 0x1B");
  expect_error("brio-maze 1\nsource a\x7f\n", 2, "control character 0x7F");
  const brio::Maze named = brio::parse_maze(
      brio::format_maze(brio::load_maze_by_name("easy")) + "# caf\xC3\xA9 \xF0\x9F\x8E\xB2\n", "ok.maze");
  CHECK(named.name() == "easy");
  // whatever the simulation refuses, the maze check refuses first: a start with no room for BRIO's 6.35 mm ball
  // beside the frame or a wall (the simulation's ball radius), and a field smaller than the ball
  expect_error("brio-maze 1\nname t\nfield 0.2 0.1\nstart 0.003 0.05\n", 4, "leaves no room for the ball");
  expect_error(header + "wall 0.105 0.0 0.105 0.1\n", 4, "it overlaps wall 1");
  expect_error("brio-maze 1\nname t\nfield 0.002 0.002\nstart 0.001 0.001\n", 3, "the field must hold the ball");
  CHECK(brio::parse_maze(header + "wall 0.11 0.0 0.11 0.1\n", "ok.maze").walls().size() == 1);
  // syntax and structure
  expect_error("", 1, "empty");
  expect_error("brio-maze 2\n", 1, "unsupported format version");
  expect_error("maze 1\n", 1, "header");
  expect_error(header + "wal 0 0 1 1\n", 5, "unknown keyword 'wal'");
  expect_error(header + "wall 0.01 0.01 0.05\n", 5, "wrong number of values");
  expect_error(header + "field 0.2 0.1\n", 5, "given twice");
  expect_error("brio-maze 1\nname t\nstart 0.1 0.05\n", 3, "missing required line 'field");
  // wrong types and values
  expect_error(header + "hole 0.05 abc\n", 5, "expected a number");
  expect_error(header + "hole 0.05 nan\n", 5, "finite");
  expect_error(header + "hole 0.05 inf\n", 5, "finite");
  expect_error(header + "hole 0.05 1e999\n", 5, "out of range");
  expect_error("brio-maze 1\nname t\nfield 0 0.1\nstart 0.1 0.05\n", 3, "field");
  expect_error("brio-maze 1\nname t\nfield -0.2 0.1\nstart 0.1 0.05\n", 3, "field");
  expect_error(header + "hole 0.05 0.05 -0.01\n", 5, "radius");
  expect_error(header + "wall 0.05 0.02 0.05 0.02\n", 5, "length");
  // geometry
  expect_error(header + "hole 0.3 0.05\n", 5, "outside");
  expect_error(header + "wall 0.01 0.01 0.5 0.01\n", 5, "outside");
  expect_error(header + "hole 0.1 0.05\n", 4, "start");
  expect_error(header + "wall 0.05 0.05 0.15 0.05\n", 4, "start");
  expect_error("brio-maze 1\nname t\nfield 20 0.1\nstart 0.1 0.05\n", 3, "field");
  // every problem is reported, not only the first
  try {
    brio::parse_maze(header + "hole 0.05 abc\nwal 1\nhole 0.3 0.05\n", "bad.maze");
    test::fail(__FILE__, __LINE__, "accepted three bad lines");
  } catch (const brio::ParseError& e) {
    const std::string what = e.what();
    CHECK(what.find("bad.maze:5:") != std::string::npos);
    CHECK(what.find("bad.maze:6:") != std::string::npos);
  }
  // absurd counts stop at the limit with an error instead of allocating without bound
  std::string many = header;
  for (std::size_t i = 0; i <= brio::MazeLimits::max_holes; ++i) many += "hole 0.15 0.05 0.001\n";
  try {
    brio::parse_maze(many, "bad.maze");
    test::fail(__FILE__, __LINE__, "accepted too many holes");
  } catch (const brio::ParseError& e) {
    CHECK(std::string(e.what()).find("too many holes") != std::string::npos);
  }
  expect_error(std::string("brio-maze 1\nname t\0x\n", 21), 2, "NUL");
}

// sizes below what is physically a labyrinth (the hostile run's 1e-320 m walls let the ball through), points the
// ball is meant to reach inside holes or walls, and a path through a wall or over a hole are refused where they are
TEST_CASE(physical_bounds_and_paths) {
  // a wall lower than BRIO's ball's radius (6.35 mm) lets it roll over; the frame is a wall too
  expect_error(header + "wall 0.15 0.0 0.15 0.05 0.005 1e-320\n", 5, "wall height 1e-320 m is below 0.00635 m");
  expect_error(header + "wall 0.15 0.0 0.15 0.05 0.005 0.006\n", 5, "lets it roll over");
  CHECK(brio::parse_maze(header + "wall 0.15 0.0 0.15 0.05 0.005 0.00635\n", "ok.maze").walls().size() == 1);
  expect_error(header + "frame 0.01 0.003\n", 5, "frame height 0.003 m is below 0.00635 m");
  expect_error(header + "wall 0.15 0.0 0.15 0.05 0.0001 0.012\n", 5, "wall thickness 1e-04 m is below 5e-04 m");
  expect_error(header + "hole 0.05 0.05 0.0005\n", 5, "hole radius 5e-04 m is below 0.001 m");
  expect_error(header + "goal 0.18 0.05 1e-9\n", 5, "goal radius 1e-09 m is below 0.001 m");
  // an area's subgoal or entry in a hole or a wall: the area cannot be finished, or lies inside the wall
  const std::string holed = header + "hole 0.05 0.05\nwall 0.15 0.0 0.15 0.06\n";
  expect_error(holed + "area a 0.0 0.0 0.1 0.1 0.05 0.05\n", 7, "area 'a': subgoal (0.05, 0.05) lies inside hole 1");
  expect_error(holed + "area a 0.14 0.0 0.16 0.05 0.15 0.02\n", 7, "subgoal (0.15, 0.02) lies inside wall 1");
  expect_error(holed + "area a 0.0 0.0 0.1 0.1 0.02 0.02 0.05 0.05\n", 7,
               "area 'a': entry (0.05, 0.05) lies inside hole 1");
  // the path between waypoints: through a wall, or over a hole, is refused on the line of the segment's end
  expect_error(holed + "path 0.1 0.02\npath 0.19 0.02\n", 8,
               "path segment from (0.1, 0.02) to (0.19, 0.02) crosses wall 1");
  expect_error(holed + "path 0.02 0.05\npath 0.1 0.05\n", 8, "runs over hole 1");
  // beside a hole, around a wall's end and along a wall's face is a path
  const brio::Maze ok = brio::parse_maze(
      holed + "path 0.02 0.02\npath 0.1 0.02\npath 0.1 0.09\npath 0.19 0.09\npath 0.19 0.02\n", "ok.maze");
  CHECK(ok.path().size() == 5);
}

TEST_CASE(model_validation) {
  brio::MazeDef d;
  d.name = "m";
  d.field = {0.2, 0.1};
  d.start = {0.1, 0.05};
  CHECK(brio::find_maze_problems(d).empty());
  d.holes.push_back({{0.1, 0.05}, 0.01});
  CHECK(!brio::find_maze_problems(d).empty());
  CHECK_THROWS(brio::Error, brio::Maze{d});
  d.holes.clear();
  d.goal = brio::Goal{{0.5, 0.05}, 0.01};
  CHECK_THROWS(brio::Error, brio::Maze{d});
}

}  // namespace

TEST_MAIN("test_maze_format")
