#pragma once
// the three things the viewer can show moving: a trained agent playing, a recorded trace, and a person playing
// with the arrow keys or the mouse; each gives the frame's ViewState and HUD

#include <brio/maze_path.hpp>
#include "board_frames.hpp"
#include "view_state.hpp"

#include "board_play.hpp"
#include "greedy_play.hpp"

#include <brio/learning_task.hpp>
#include <brio/simulation.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace brio::view {

// a state between two (t in [0, 1]): angles and position linear, orientation spherical
ViewState blend(const ViewState& a, const ViewState& b, double t);

// a trained agent playing its task greedily (learning::GreedyPlay: the starts and choices of brio eval), or a
// committee playing the whole board from start to goal (learning::BoardPlay: the episodes of brio play), one action
// per action period; each new episode starts from the next start
class AgentEpisode {
public:
  explicit AgentEpisode(std::unique_ptr<learning::GreedyPlay> play);
  explicit AgentEpisode(std::unique_ptr<learning::BoardPlay> board);
  // starts the next episode
  void reset();
  // takes one greedy action; false once the episode has ended (hole, subgoal, left the area or max_actions)
  bool step();
  bool ended() const noexcept { return board_ ? board_->ended() : play_->ended(); }
  ViewState view() const;
  HudInfo hud() const;
  // seconds between actions
  double action_period() const noexcept { return task().config().action_period; }
  int actions() const noexcept { return board_ ? board_->episode().actions : play_->actions(); }
  int episode() const noexcept { return board_ ? board_->episode_number() : play_->episode(); }
  TaskEnd end() const noexcept { return board_ ? board_->episode().end : play_->end(); }
  // true for a committee playing the whole board
  bool whole_board() const noexcept { return board_ != nullptr; }
  // appends a play-log row (learning/play_log.hpp) to log after every action from now on (null: stop); single
  // agents only (brio play --trace logs a committee's episodes)
  void record_to(std::string* log) noexcept { log_ = log; }

private:
  const LearningTask& task() const { return board_ ? board_->task() : play_->task(); }
  HudInfo board_hud() const;

  std::unique_ptr<learning::GreedyPlay> play_;
  std::unique_ptr<learning::BoardPlay> board_;
  std::string* log_ = nullptr;
};

// what a trace of brio sim can hold on a board: the limits of the simulation that would have written it
struct TraceBounds {
  double field_x = 0, field_y = 0;  // the maze's field (m)
  double frame = 0;                 // the frame's thickness (m): a running ball stays within the field plus it
  double max_speed = 0;             // the simulation's speed limit (m/s)
  TiltJoint roll, pitch;            // the joints' limits (rad)
};

// a trace CSV of brio sim (its columns exactly, docs/cli.md), replayed against time
class TraceReplay {
public:
  // reads the file and checks every row against the bounds: the ball inside the running region (on the board,
  // above the floor, below the speed limit) until the last row, which may hold the event that ended the run, joint
  // angles within their limits, times from 0 and increasing, the ball moving between rows no faster than the speed
  // limit (but into an unstable end); throws brio::ParseError naming file, line and column
  TraceReplay(const std::filesystem::path& file, const TraceBounds& bounds);
  // the state at time t (s), between the recorded rows
  ViewState view_at(double t, double ball_radius) const;
  HudInfo hud_at(double t) const;
  double duration() const noexcept { return rows_.empty() ? 0.0 : rows_.back().time; }
  std::size_t rows() const noexcept { return rows_.size(); }

private:
  struct Row {
    double time, x, y, z, roll, pitch;  // s, m (board frame), rad
    std::string event;
  };
  std::size_t index_at(double t) const;
  std::string name_;
  std::vector<Row> rows_;
};

// a person at the knobs: commands move at a knob speed while keys are held, or follow a mouse drag; real time
class HumanGame {
public:
  explicit HumanGame(ModelPtr model);
  // the ball back at the start, the board level, the clock at 0
  void restart();
  // knob input for the coming interval: each in [-1, 1] (full speed one way or the other)
  void turn_knobs(double roll_input, double pitch_input, double seconds);
  // sets both commands directly (rad; clamped to the joint limits), as a mouse drag does
  void set_command(double roll, double pitch);
  // advances the physics by seconds of real time (whole 1 ms steps, the rest carried over)
  void advance(double seconds);
  ViewState view() const;
  HudInfo hud() const;
  const Simulation& simulation() const noexcept { return sim_; }
  double elapsed() const noexcept { return sim_.state().time; }
  double progress() const noexcept { return progress_.best(); }
  // knob speed (rad/s) at full input
  static constexpr double knob_speed = 0.0349;

private:
  Simulation sim_;
  PathProgress progress_;
  double roll_command_ = 0.0, pitch_command_ = 0.0;
  double carry_ = 0.0;
};

}  // namespace brio::view
