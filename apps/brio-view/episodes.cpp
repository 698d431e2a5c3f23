#include "episodes.hpp"

#include "text_values.hpp"

#include <brio/error.hpp>
#include "file_io.hpp"
#include "board_records.hpp"
#include "play_log.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

namespace brio::view {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

std::string format(const char* f, double a) {
  char b[96];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string format(const char* f, double a, double b2) {
  char b[96];
  std::snprintf(b, sizeof b, f, a, b2);
  return b;
}

// the board's records beside the clock: "to beat: human record 15.41 s, CyberRunner 14.48 s"
void add_record_line(HudInfo& h, const std::string& maze) {
  if (const std::string records = learning::records_text(maze); !records.empty())
    h.lines.push_back("to beat: " + records);
}

}  // namespace

ViewState blend(const ViewState& a, const ViewState& b, double t) {
  ViewState v = b;
  v.roll = a.roll + (b.roll - a.roll) * t;
  v.pitch = a.pitch + (b.pitch - a.pitch) * t;
  v.ball = a.ball + (b.ball - a.ball) * t;
  v.ball_orientation = a.ball_orientation.slerp(t, b.ball_orientation);
  return v;
}

AgentEpisode::AgentEpisode(std::unique_ptr<learning::GreedyPlay> play) : play_(std::move(play)) {}

AgentEpisode::AgentEpisode(std::unique_ptr<learning::BoardPlay> board) : board_(std::move(board)) {}

void AgentEpisode::reset() {
  if (board_) {
    board_->begin();
  } else {
    play_->begin();
  }
}

bool AgentEpisode::step() {
  if (board_) return board_->step();
  if (play_->ended()) return false;
  const bool running = play_->step();
  if (log_) *log_ += learning::play_log_row(*play_);
  return running;
}

ViewState AgentEpisode::view() const {
  if (board_) return view_of(board_->task().simulation(), board_->active_area());
  return view_of(play_->task().simulation(), play_->task().config().area);
}

HudInfo AgentEpisode::board_hud() const {
  HudInfo h;
  const Maze& maze = board_->task().model()->maze();
  const SimState& s = board_->task().simulation().state();
  const learning::BoardEpisode& e = board_->episode();
  const int area = board_->active_area();
  h.lines.push_back("committee on " + maze.name() + ", area " +
                    (area >= 0 ? maze.areas()[static_cast<std::size_t>(area)].name + " (" + std::to_string(area + 1) +
                                     " of " + std::to_string(maze.areas().size()) + ")"
                               : std::string("-")));
  h.lines.push_back("episode " + std::to_string(board_->episode_number()) + "   action " + std::to_string(e.actions) +
                    " / " + std::to_string(board_->config().max_actions));
  h.lines.push_back(format("time %6.2f s   path %5.1f %%", s.time, 100.0 * e.progress));
  add_record_line(h, maze.name());
  h.lines.push_back(format("motors  P1 %+5.2f deg  P2 %+5.2f deg", s.pitch * deg, s.roll * deg));
  h.q_values = board_->q_values();
  h.chosen_action = board_->chosen_action();
  if (e.shortcut) {
    h.banner = "shortcut: not a goal";
  } else if (e.end == TaskEnd::hole) {
    h.banner = "hole " + std::to_string(e.hole + 1);
  } else if (e.end == TaskEnd::subgoal) {
    h.banner = format("goal! %.2f s", e.time_s);
  } else if (board_->ended()) {
    h.banner = "time is up";
  }
  return h;
}

HudInfo AgentEpisode::hud() const {
  if (board_) return board_hud();
  HudInfo h;
  const LearningTask& task = play_->task();
  const Maze& maze = task.model()->maze();
  const SimState& s = task.simulation().state();
  h.lines.push_back("agent on " + maze.name() +
                    (task.config().area >= 0
                         ? ", area " + maze.areas()[static_cast<std::size_t>(task.config().area)].name
                         : std::string()));
  h.lines.push_back("episode " + std::to_string(play_->episode()) + "   action " + std::to_string(play_->actions()) +
                    " / " + std::to_string(play_->max_actions()));
  h.lines.push_back(format("time %6.2f s", s.time));
  h.lines.push_back(format("motors  P1 %+5.2f deg  P2 %+5.2f deg", s.pitch * deg, s.roll * deg));
  h.q_values = play_->q_values();
  h.chosen_action = play_->chosen_action();
  if (play_->end() == TaskEnd::hole) {
    h.banner = "hole " + std::to_string(play_->hole() + 1);
  } else if (play_->end() == TaskEnd::subgoal) {
    h.banner = "subgoal reached";
  } else if (play_->end() == TaskEnd::left_area) {
    h.banner = "left the area";
  } else if (play_->ended()) {
    h.banner = "lasted " + std::to_string(play_->actions()) + " actions";
  }
  return h;
}

TraceReplay::TraceReplay(const std::filesystem::path& file, const TraceBounds& bounds)
    : name_(file.filename().string()) {
  const std::string text = brio::app::read_text_file(file, 256u << 20);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto fail = [&](int col, const std::string& what) {
    throw brio::ParseError(
        file.string() + ":" + std::to_string(number) + ":" + std::to_string(col) + ": error: " + what, file.string(),
        number, col);
  };
  static const std::vector<std::string> columns{"time_s", "x_m",    "y_m",      "z_m",       "vx_m_s",
                                                "vy_m_s", "vz_m_s", "roll_deg", "pitch_deg", "event"};
  static const std::vector<std::string> events{"none", "hole", "goal", "left_board", "unstable"};
  bool header = false;
  bool ended = false;  // a row with an event was read: it must be the last
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = brio::app::split(line, ',');
    if (!header) {
      if (cells != columns) {
        std::string expected;
        for (const auto& c : columns) expected += (expected.empty() ? "" : ",") + c;
        fail(1, "the header must be '" + expected + "' (a brio sim --trace file, docs/cli.md)");
      }
      header = true;
      continue;
    }
    if (cells.size() != columns.size())
      fail(1, "expected " + std::to_string(columns.size()) + " columns, got " + std::to_string(cells.size()));
    if (ended) fail(1, "a row after the row of the event that ended the run");
    std::vector<double> v(9);
    for (std::size_t k = 0; k < 9; ++k) {
      const std::optional<double> x = brio::app::parse_finite(cells[k]);
      if (!x) fail(static_cast<int>(k) + 1, "column '" + columns[k] + "': '" + cells[k] + "' is not a finite number");
      v[k] = *x;
    }
    const std::string& event = cells[9];
    if (std::find(events.begin(), events.end(), event) == events.end())
      fail(10, "column 'event': '" + event + "' is not one of none, hole, goal, left_board, unstable");
    ended = event != "none";
    const auto beyond = [&](std::size_t k, double lo, double hi, const std::string& what) {
      constexpr double printed = 1e-6;  // the trace's 9 significant digits
      if (v[k] < lo - printed * std::max(1.0, std::abs(lo)) || v[k] > hi + printed * std::max(1.0, std::abs(hi))) {
        fail(static_cast<int>(k) + 1, "column '" + columns[k] + "': " + cells[k] + " is outside " + what);
      }
    };
    if (v[0] < 0.0) fail(1, "column 'time_s': " + cells[0] + " is negative");
    if (rows_.empty() && v[0] != 0.0)
      fail(1, "column 'time_s': a trace starts at 0 s (brio sim's first row), got " + cells[0]);
    if (!rows_.empty() && v[0] <= rows_.back().time)
      fail(1, "column 'time_s': " + cells[0] + " does not come after the previous row's time");
    // between two rows the ball moves no faster than the simulation's limit (an unstable run's last row excepted)
    if (!rows_.empty() && event != "unstable") {
      const Row& b = rows_.back();
      const double travel = std::hypot(v[1] - b.x, v[2] - b.y, v[3] - b.z);
      const double reach = bounds.max_speed * (v[0] - b.time) * (1 + 1e-6) + 1e-6;
      if (travel > reach) {
        fail(2, "the ball moves " + brio::app::shortest_text(travel) + " m in " +
                    brio::app::shortest_text(v[0] - b.time) +
                    " s since the previous row, faster than the "
                    "simulation's limit of " +
                    brio::app::shortest_text(bounds.max_speed) + " m/s");
      }
    }
    beyond(7, bounds.roll.lower * deg, bounds.roll.upper * deg, "the roll joint's limits");
    beyond(8, bounds.pitch.lower * deg, bounds.pitch.upper * deg, "the pitch joint's limits");
    if (event == "none" || event == "goal") {
      // a running ball: on the board within its frame, above the floor, slower than the simulation's limit
      beyond(1, -bounds.frame, bounds.field_x + bounds.frame, "the field and its frame");
      beyond(2, -bounds.frame, bounds.field_y + bounds.frame, "the field and its frame");
      beyond(3, 0.0, 0.1, "the running ball's height (0 to 0.1 m above the floor)");
      const double speed = std::hypot(v[4], v[5], v[6]);
      if (speed > bounds.max_speed * (1 + 1e-6)) {
        fail(5, "the ball's speed " + brio::app::shortest_text(speed) + " m/s is above the simulation's limit of " +
                    brio::app::shortest_text(bounds.max_speed) + " m/s");
      }
    } else {
      // the row of the event: at most one step beyond the running region
      const double margin = 0.01;
      beyond(1, -bounds.frame - margin, bounds.field_x + bounds.frame + margin, "the field, frame and one step");
      beyond(2, -bounds.frame - margin, bounds.field_y + bounds.frame + margin, "the field, frame and one step");
      beyond(3, -0.05 - margin, 0.1 + margin, "the heights a run can end at");
    }
    rows_.push_back({v[0], v[1], v[2], v[3], v[7] / deg, v[8] / deg, event == "none" ? std::string() : event});
  }
  if (!header) throw brio::ParseError(file.string() + ": error: the trace is empty", file.string(), 0, 0);
  if (rows_.empty()) throw brio::ParseError(file.string() + ": error: the trace has no rows", file.string(), 0, 0);
}

std::size_t TraceReplay::index_at(double t) const {
  const auto it = std::upper_bound(rows_.begin(), rows_.end(), t, [](double v, const Row& r) { return v < r.time; });
  return it == rows_.begin() ? 0 : static_cast<std::size_t>(it - rows_.begin() - 1);
}

ViewState TraceReplay::view_at(double t, double ball_radius) const {
  const std::size_t i = index_at(t);
  const Row& a = rows_[i];
  const Row& b = rows_[std::min(i + 1, rows_.size() - 1)];
  const double u = b.time > a.time ? std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0) : 0.0;
  ViewState v;
  v.roll = a.roll + (b.roll - a.roll) * u;
  v.pitch = a.pitch + (b.pitch - a.pitch) * u;
  v.ball = Eigen::Vector3d(a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.z + (b.z - a.z) * u);
  v.ball_radius = ball_radius;
  return v;
}

HudInfo TraceReplay::hud_at(double t) const {
  const Row& r = rows_[index_at(t)];
  HudInfo h;
  h.lines.push_back("trace " + name_);
  h.lines.push_back(format("time %6.2f s of %.2f s", std::min(t, duration()), duration()));
  h.lines.push_back(format("motors  P1 %+5.2f deg  P2 %+5.2f deg", r.pitch * deg, r.roll * deg));
  if (!r.event.empty() && r.event != "none") h.banner = r.event;
  return h;
}

HumanGame::HumanGame(ModelPtr model) : sim_(std::move(model)), progress_(MazePath(sim_.maze().path())) { restart(); }

void HumanGame::restart() {
  sim_.reset(BallStart{sim_.maze().start(), {0.0, 0.0}}, 0.0, 0.0);
  roll_command_ = pitch_command_ = 0.0;
  carry_ = 0.0;
  progress_.reset();
  progress_.update(sim_.maze().start());
}

void HumanGame::turn_knobs(double roll_input, double pitch_input, double seconds) {
  const BoardMechanism& m = sim_.mechanism();
  pitch_command_ = clamp_to_limits(m.pitch, pitch_command_ + std::clamp(pitch_input, -1.0, 1.0) * knob_speed * seconds);
  roll_command_ = clamp_to_limits(m.roll, roll_command_ + std::clamp(roll_input, -1.0, 1.0) * knob_speed * seconds);
  sim_.command(roll_command_, pitch_command_);
}

void HumanGame::set_command(double roll, double pitch) {
  roll_command_ = clamp_to_limits(sim_.mechanism().roll, roll);
  pitch_command_ = clamp_to_limits(sim_.mechanism().pitch, pitch);
  sim_.command(roll_command_, pitch_command_);
}

void HumanGame::advance(double seconds) {
  if (sim_.state().event != Event::none) return;
  carry_ += std::clamp(seconds, 0.0, 0.1);
  const double dt = sim_.params().time_step;
  while (carry_ >= dt && sim_.state().event == Event::none) {
    sim_.step();
    carry_ -= dt;
  }
  const auto p = sim_.ball().position;
  if (p.z() > 0.0) progress_.update({p.x(), p.y()});
}

ViewState HumanGame::view() const { return view_of(sim_, -1); }

HudInfo HumanGame::hud() const {
  HudInfo h;
  const SimState& s = sim_.state();
  h.lines.push_back("play " + sim_.maze().name());
  h.lines.push_back(format("time %6.2f s", s.time));
  add_record_line(h, sim_.maze().name());
  h.lines.push_back(format("path %5.1f %% of %.0f cm", 100.0 * progress_.best(), 100.0 * progress_.length()));
  h.lines.push_back(format("knobs  pitch %+5.2f deg  roll %+5.2f deg", s.pitch * deg, s.roll * deg));
  if (s.event == Event::hole) {
    h.banner = "hole " + std::to_string(s.hole + 1) + format(" after %.1f s", s.time);
  } else if (s.event == Event::goal) {
    h.banner = format("goal in %.1f s!", s.time);
  } else if (s.event == Event::left_board) {
    h.banner = "off the board";
  }
  h.footer = "arrows / drag: tilt   R: restart   C: camera   right drag: orbit   wheel: zoom   Esc: quit";
  return h;
}

}  // namespace brio::view
