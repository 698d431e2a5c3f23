// brio sim: roll the ball on a board held at a fixed tilt and report what happens.
#include "cli_support.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>
#include <brio/simulation.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

namespace brio::cli {
namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double max_seconds = 3600.0;

struct SimOptions {
  std::string maze;
  std::string tilt;
  std::string start;
  std::string urdf;
  double seconds = 0.0;
  std::string trace;
  double trace_interval = 0.01;
  bool json = false;
};

void check_tilt(const TiltJoint& joint, double angle_deg) {
  if (angle_deg * deg < joint.lower - 1e-12 || angle_deg * deg > joint.upper + 1e-12) {
    throw UsageError("--tilt: " + app::shortest_text(angle_deg) + " deg is outside the " + joint.name + " limits [" +
                     app::shortest_text(joint.lower / deg) + ", " + app::shortest_text(joint.upper / deg) + "] deg");
  }
}

void append_row(std::string& csv, const Simulation& sim) {
  const auto b = sim.ball();
  const auto& s = sim.state();
  char row[320];
  std::snprintf(row, sizeof row, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", s.time, b.position.x(),
                b.position.y(), b.position.z(), b.velocity.x(), b.velocity.y(), b.velocity.z(), s.roll / deg,
                s.pitch / deg, to_string(s.event));
  csv += row;
}

int run(const SimOptions& o) {
  if (!(o.seconds > 0.0) || o.seconds > max_seconds) {
    throw UsageError("--seconds: must be greater than 0 and at most " + app::shortest_text(max_seconds));
  }
  if (!(o.trace_interval > 0.0) || !std::isfinite(o.trace_interval)) {
    throw UsageError("--trace-interval: must be a positive number of seconds");
  }
  const auto maze_path = resolve_maze_path(o.maze);
  require_writable_outputs({{"--trace", o.trace}});
  require_distinct_files({{"--maze", maze_path.string()}, {"--urdf", app::mechanism_input(o.urdf)}},
                         {{"--trace", o.trace}});
  const Maze maze = load_maze(maze_path);
  const BoardMechanism mechanism = load_board_mechanism(resolve_mechanism_path(o.urdf));
  const auto tilt = parse_pair(o.tilt, "--tilt");
  check_tilt(mechanism.roll, tilt[0]);
  check_tilt(mechanism.pitch, tilt[1]);
  Vec2 start = maze.start();
  if (!o.start.empty()) {
    const auto s = parse_pair(o.start, "--start");
    start = {s[0], s[1]};
  }

  Simulation sim(maze, mechanism);
  sim.reset({start, {0.0, 0.0}}, tilt[0] * deg, tilt[1] * deg);

  std::string csv;
  const bool tracing = !o.trace.empty();
  if (tracing) {
    csv = "time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,event\n";
    append_row(csv, sim);
  }
  const auto total_steps = static_cast<std::uint64_t>(std::llround(o.seconds / sim.params().time_step));
  const auto trace_every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.trace_interval / sim.params().time_step)));
  Progress progress("sim", show_progress(o.json) && total_steps > 200000);
  Event event = Event::none;
  for (std::uint64_t i = 1; i <= total_steps && event == Event::none; ++i) {
    event = sim.step();
    if (tracing && (i % trace_every == 0 || event != Event::none || i == total_steps)) append_row(csv, sim);
    if ((i & 1023) == 0) progress.update(static_cast<double>(i) / static_cast<double>(total_steps));
  }
  progress.finish();
  if (tracing) write_file_atomically(o.trace, csv);

  const auto b = sim.ball();
  const auto& s = sim.state();
  if (o.json) {
    nlohmann::json j;
    j["maze"] = maze.name();
    j["tilt_deg"] = {tilt[0], tilt[1]};
    j["start_m"] = {start.x(), start.y()};
    j["seconds_requested"] = o.seconds;
    j["time_s"] = s.time;
    j["steps"] = s.steps;
    j["event"] = to_string(s.event);
    j["hole"] = s.hole >= 0 ? nlohmann::json(s.hole + 1) : nlohmann::json(nullptr);
    j["position_m"] = {b.position.x(), b.position.y(), b.position.z()};
    j["velocity_m_s"] = {b.velocity.x(), b.velocity.y(), b.velocity.z()};
    j["solver_warnings"] = sim.solver_warnings();
    if (tracing) j["trace"] = o.trace;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("maze %s, tilt (%g, %g) deg, start (%g, %g) m\n", maze.name().c_str(), tilt[0], tilt[1], start.x(),
                start.y());
    std::printf("after %.3f s (%llu steps): ", s.time, static_cast<unsigned long long>(s.steps));
    const double speed = std::hypot(b.velocity.x(), b.velocity.y());
    if (s.event == Event::hole) {
      const Hole& h = maze.holes()[static_cast<std::size_t>(s.hole)];
      std::printf("fell into hole %d at (%.4f, %.4f)\n", s.hole + 1, h.centre.x(), h.centre.y());
    } else if (s.event == Event::none) {
      std::printf(speed < 1e-4 ? "no event, the ball is at rest\n" : "no event, the ball is still rolling\n");
    } else {
      std::printf("%s\n", to_string(s.event));
    }
    std::printf("ball at (%.4f, %.4f) m, speed %.4f m/s\n", b.position.x(), b.position.y(), speed);
    if (tracing) std::printf("trace written to %s\n", o.trace.c_str());
  }
  return s.event == Event::unstable ? exit_failure : exit_ok;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
  static SimOptions o;
  auto* sim = app.add_subcommand("sim", "Simulate the ball on a board held at a fixed tilt");
  sim->add_option("--maze", o.maze, "maze file or built-in name")->required();
  sim->add_option("--tilt", o.tilt, "board tilt ROLL_DEG,PITCH_DEG (roll about x, pitch about y)")->required();
  sim->add_option("--start", o.start, "ball start X,Y in metres (default: the maze's start)");
  sim->add_option("--seconds", o.seconds, "simulated time limit in seconds")->required();
  sim->add_option("--trace", o.trace, "write a CSV trace here (columns in docs/cli.md)");
  sim->add_option("--trace-interval", o.trace_interval, "seconds between trace rows (default 0.01)");
  sim->add_option("--urdf", o.urdf,
                  "board mechanism: a URDF file, or thesis (the default: +-3 deg, 60 deg/s) or real (the real board: "
                  "+-8 deg, XL330-M077-T servos; docs/physics.md)");
  sim->add_flag("--json", o.json, "print one JSON object instead of text");
  sim->callback([&exit_code] { exit_code = run(o); });
}

}  // namespace brio::cli
