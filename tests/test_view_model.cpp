// The viewer's model layer without GL: a scripted editor session saved to a file identical to one written by
// hand from the maze format, refused edits, undo and redo; camera projection; trace parsing.
#include "check.hpp"

#include "camera.hpp"
#include "episodes.hpp"
#include "maze_editor.hpp"

#include <brio/brio.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const brio::view::EditResult& r, const std::string& phrase) {
  return r && r->find(phrase) != std::string::npos;
}

// the expected maze (the executable's argument) and a scratch folder of this process, set by main
std::filesystem::path expected_maze;
std::filesystem::path scratch;

TEST_CASE(editor_session) {
  const std::filesystem::path& expected = expected_maze;
  const std::filesystem::path out = scratch / "edited.maze";
  using brio::Vec2;
  using brio::view::Pick;
  brio::MazeDef start;
  start.name = "edited";
  start.field = {0.16, 0.08};
  start.start = {0.03125, 0.03125};
  // a grid of 1/128 m, so that every cell centre is exact in binary and prints exactly
  const double c = 0.0078125;
  brio::view::MazeEditor e(start, c, 0.0075);

  CHECK(!e.toggle_wall_cell(10, 5));  // wall 1 at cell (10, 5)
  CHECK(!e.toggle_wall_cell(11, 5));  // wall 2 beside it
  CHECK(!e.toggle_wall_cell(10, 5));  // the first one toggled away again
  CHECK(e.maze().walls.size() == 1);
  CHECK(!e.toggle_hole_cell(4, 2));
  CHECK(e.maze().holes.size() == 1);

  // refused edits leave the maze as it was and say why
  const brio::MazeDef before = e.maze();
  CHECK(contains(e.add_hole({0.08984375, 0.04296875}, 0.005), "cuts through wall 1"));
  CHECK(contains(e.set_start({0.03515625, 0.01953125}), "inside hole 1"));
  const auto [sc, sr] = e.cell_at(e.maze().start);
  CHECK(contains(e.toggle_hole_cell(sc, sr), "start"));
  CHECK(contains(e.set_goal({0.2, 0.05}), "outside the playing field"));
  CHECK(contains(e.add_wall({0.0, 0.03625}, {0.05, 0.03625}), "leaves no room for the ball"));
  CHECK(e.maze() == before);

  CHECK(!e.set_goal({0.140625, 0.0625}, 0.01));
  CHECK(!e.add_waypoint({0.03125, 0.03125}));
  CHECK(!e.add_waypoint({0.0625, 0.0625}));
  CHECK(!e.add_waypoint({0.140625, 0.0625}));
  CHECK(!e.add_area("left", {0.078125, 0.078125}, {0.0, 0.0}));  // corners in either order

  // select the hole by a point on it and drag it one cell to +x; undo, redo
  const Pick hole = e.pick({0.036, 0.0195});
  CHECK(hole.kind == Pick::Kind::hole && hole.index == 0);
  CHECK(!e.move(hole, {c, 0.0}));
  CHECK(e.maze().holes[0].centre.x() == 0.04296875);
  CHECK(e.undo());
  CHECK(e.maze().holes[0].centre.x() == 0.03515625);
  CHECK(e.redo());
  CHECK(e.maze().holes[0].centre.x() == 0.04296875);
  CHECK(!e.redo());

  const Pick middle = e.pick({0.0625, 0.0625});
  CHECK(middle.kind == Pick::Kind::waypoint && middle.index == 1);
  CHECK(!e.remove(middle));
  CHECK(contains(e.remove(e.pick(e.maze().start)), "cannot be deleted"));

  CHECK(e.modified());
  e.save(out);
  CHECK(!e.modified());
  const std::string written = slurp(out);
  if (written != slurp(expected))
    test::fail(__FILE__, __LINE__, "saved maze differs from the expected file:\n" + written);
  // and brio's own reader accepts it
  CHECK(brio::load_maze(out).def() == e.maze());
}

TEST_CASE(camera) {
  brio::view::OrbitCamera cam = brio::view::framing_camera(0.276, 0.231);
  cam.lens_shift = 0.0;
  // the target is at the image centre; a pixel's ray projects back to that pixel
  const Eigen::Vector3d centre = cam.project(cam.target, 800, 600);
  CHECK_NEAR(centre.x(), 400.0, 1e-9);
  CHECK_NEAR(centre.y(), 300.0, 1e-9);
  const auto [o, d] = cam.ray(123.0, 456.0, 800, 600);
  const Eigen::Vector3d back = cam.project(o + 0.3 * d, 800, 600);
  CHECK_NEAR(back.x(), 123.0, 1e-6);
  CHECK_NEAR(back.y(), 456.0, 1e-6);
  // looking down from above the field's centre, +x is to the right and +y up the image
  cam.elevation = 1.5707963267948966;
  const Eigen::Vector3d right = cam.project(cam.target + Eigen::Vector3d(0.01, 0.0, 0.0), 800, 600);
  const Eigen::Vector3d up = cam.project(cam.target + Eigen::Vector3d(0.0, 0.01, 0.0), 800, 600);
  CHECK(right.x() > 400.0 + 1.0 && std::abs(right.y() - 300.0) < 1e-6);
  CHECK(up.y() < 300.0 - 1.0 && std::abs(up.x() - 400.0) < 1e-6);
}

// a trace is read against the limits of the simulation that wrote it: field 0.3 x 0.2 m, frame 0.01 m, speed limit
// 5 m/s, joints of +-3 deg
brio::view::TraceBounds test_bounds() {
  brio::view::TraceBounds b;
  b.field_x = 0.3;
  b.field_y = 0.2;
  b.frame = 0.01;
  b.max_speed = 5.0;
  return b;
}

const char* trace_header = "time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event\n";

// the trace of header and rows is refused at line:column with the phrase in its message
void expect_bad_trace(const std::filesystem::path& dir, const std::string& rows, int line, int column,
                      const std::string& phrase) {
  const auto file = dir / "bad-trace.csv";
  std::ofstream(file) << trace_header << rows;
  try {
    const brio::view::TraceReplay r(file, test_bounds());
    test::fail(__FILE__, __LINE__, "accepted a bad trace, expected '" + phrase + "'");
  } catch (const brio::ParseError& e) {
    const std::string what = e.what();
    if (e.line() != line || e.column() != column || what.find(phrase) == std::string::npos) {
      test::fail(__FILE__, __LINE__,
                 "expected line " + std::to_string(line) + " column " + std::to_string(column) + " and '" + phrase +
                     "', got: " + what);
    }
  }
}

TEST_CASE(traces) {
  const std::filesystem::path& dir = scratch;
  const auto good = dir / "good.csv";
  std::ofstream(good) << trace_header
                      << "0,0.1,0.05,0.00635,0,0,0,0,0,none\n"
                         "1,0.2,0.05,0.00635,0,0,0,0,2,hole\n";
  const brio::view::TraceReplay t(good, test_bounds());
  CHECK(t.rows() == 2);
  CHECK_NEAR(t.duration(), 1.0, 0.0);
  const auto v = t.view_at(0.25, 0.00635);
  CHECK_NEAR(v.ball.x(), 0.125, 1e-12);
  CHECK_NEAR(v.pitch, 0.5 * 3.141592653589793 / 180.0, 1e-12);
  CHECK(t.hud_at(1.0).banner == "hole");

  const std::string ok = "0,0.1,0.05,0.00635,0,0,0,0,0,none\n";
  expect_bad_trace(dir, ok + "0.1,0.1,abc,0.00635,0,0,0,0,0,none\n", 3, 3, "'abc' is not a finite number");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,0,0,0,90,0,none\n", 2, 8, "outside the roll joint's limits");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,0,0,0,0,-3.5,none\n", 2, 9, "outside the pitch joint's limits");
  expect_bad_trace(dir, "0,1e308,0.05,0.00635,0,0,0,0,0,none\n", 2, 2, "outside the field and its frame");
  expect_bad_trace(dir, "0,0.1,0.05,-0.002,0,0,0,0,0,none\n", 2, 4, "the running ball's height");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,6,0,0,0,0,none\n", 2, 5, "above the simulation's limit");
  expect_bad_trace(dir, "-1,0.1,0.05,0.00635,0,0,0,0,0,none\n", 2, 1, "is negative");
  expect_bad_trace(dir, ok + ok, 3, 1, "does not come after the previous row's time");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,0,0,0,0,0,exploded\n", 2, 10, "'exploded' is not one of");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,0,0,0,0,0,none,7\n", 2, 1, "expected 10 columns, got 11");
  expect_bad_trace(dir, "0,0.1,0.05,0.00635,0,0,0,0,0,hole\n0.1,0.1,0.05,0.00635,0,0,0,0,0,none\n", 3, 1,
                   "after the row of the event");
  expect_bad_trace(dir, "0,0.1,0.05,-1,0,0,0,0,0,hole\n", 2, 4, "the heights a run can end at");
  const auto extra = dir / "extra-column.csv";
  std::ofstream(extra) << "time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event,mine\n" << ok;
  CHECK_THROWS(brio::ParseError, brio::view::TraceReplay(extra, test_bounds()));
  const auto headless = dir / "headless.csv";
  std::ofstream(headless) << "a,b\n1,2\n";
  CHECK_THROWS(brio::ParseError, brio::view::TraceReplay(headless, test_bounds()));
}

}  // namespace

int main(int argc, char** argv) {
  const test::Options options = test::options(argc, argv);
  if (options.args.empty() && !options.list) {
    std::fprintf(stderr, "usage: test_view_model [--case NAME] EXPECTED_MAZE\n");
    return 2;
  }
  if (!options.args.empty()) expected_maze = options.args[0];
  scratch = std::filesystem::temp_directory_path() / ("brio_view_model_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  const int result = test::run_cases("test_view_model", options);
  std::filesystem::remove_all(scratch);
  return result;
}
