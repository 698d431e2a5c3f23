#pragma once
/// @file board_task.hpp  The whole board start to goal as one learning problem, as CyberRunner poses it (Bi and
/// D'Andrea, ICRA 2024): the ball, the plate angles, the next path points and the progress observed; tilt-rate
/// commands (or the thesis's four actions) at a chosen control rate; a reward for progress along the marked path;
/// a step whose progress jumps too far ahead is a shortcut and ends the episode without success.

#include <brio/maze_path.hpp>
#include <brio/model.hpp>
#include <brio/simulation.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace brio {

/// What a whole-board learner observes.
enum class BoardObservation {
  thesis,      ///< the thesis's 6 values: ball position from the field's centre and velocity (times 10), motors (deg)
  cyberrunner  ///< 17 values in SI units: ball position and velocity, the plate angles, the next path points, progress
};
/// How it acts.
enum class BoardActions {
  discrete,  ///< the thesis's four actions, each turning both motor commands by action_step_deg
  rate       ///< two continuous tilt-rate commands in [-1, 1]: pitch, then roll, times each servo's rate
};

/// Lowercase name: "thesis", "cyberrunner".
const char* to_string(BoardObservation observation) noexcept;
/// Lowercase name: "discrete", "rate".
const char* to_string(BoardActions actions) noexcept;
/// The observation named name, or nullopt.
std::optional<BoardObservation> board_observation_from_string(const std::string& name);
/// The actions named name, or nullopt.
std::optional<BoardActions> board_actions_from_string(const std::string& name);

/// The path points the cyberrunner observation holds ahead of the ball.
inline constexpr int board_path_points = 5;
/// Length of the thesis observation.
inline constexpr int board_thesis_size = 6;
/// Length of the cyberrunner observation: x, y, vx, vy, pitch, roll, 5 path points (x, y), progress.
inline constexpr int board_cyberrunner_size = 6 + 2 * board_path_points + 1;

/// How the whole-board task is set up.
struct BoardTaskConfig {
  double control_period = 1.0 / 55.0;  ///< seconds per action (CyberRunner: 55 Hz); whole physics time steps
  BoardObservation observation = BoardObservation::cyberrunner;  ///< what is observed
  BoardActions actions = BoardActions::rate;                     ///< how the board is moved
  double action_step_deg = 0.1;      ///< the discrete actions' turn of each motor command (deg)
  double path_point_spacing = 0.02;  ///< arc length (m) between the observed path points, the first this far ahead
  double progress_reward = 100.0;    ///< reward per metre the ball's path point moves forward (negative back)
  double hole_reward = 0.0;          ///< added when the ball falls into a hole
  double goal_reward = 0.0;          ///< added when it reaches the goal
  double step_reward = 0.0;          ///< added on every step that does not end in a shortcut (a price on time)
  double shortcut_jump = 0.057;      ///< a step whose path point moves more than this far ahead (m) is a shortcut
  double path_reach = 0.2;           ///< the path point is searched up to this far ahead of the last one (m)
  double path_back = 0.03;           ///< and up to this far behind it (m)
  double start_noise = 0.001;        ///< standard deviation (m) of the start along each axis from the maze's start
  int max_steps = 13200;             ///< steps before an episode is truncated (13200 at 55 Hz: 240 s)
  /// Throws brio::Error naming the first invalid field.
  void validate() const;
};

/// Why a step ended an episode.
enum class BoardEnd {
  none,        ///< still running
  goal,        ///< the ball reached the goal along the path
  hole,        ///< it fell into a hole
  left_board,  ///< it left the board
  unstable,    ///< the simulation became unstable
  shortcut,    ///< its path point jumped more than shortcut_jump ahead in one step, or it reached the goal more
               ///< than that short of the goal's path point (not a success)
  timeout      ///< max_steps were taken (truncated, not terminated)
};
/// Lowercase name: "none", "goal", "hole", "left_board", "unstable", "shortcut", "timeout".
const char* to_string(BoardEnd end) noexcept;

/// One step's outcome.
struct BoardStep {
  double reward = 0.0;  ///< progress reward plus the step reward and the hole or goal reward
  BoardEnd end = BoardEnd::none;
  int hole = -1;         ///< the hole the ball fell into (0-based), else -1
  double advance = 0.0;  ///< how far the ball's path point moved this step (m; negative back)
  bool terminated() const noexcept { return end != BoardEnd::none && end != BoardEnd::timeout; }
  bool truncated() const noexcept { return end == BoardEnd::timeout; }
};

/// Everything an episode of a BoardTask is at one moment, to return to (a planner's rollouts start from it).
struct BoardTaskSnapshot {
  SimState simulation;            ///< the simulation's complete state
  double roll_command = 0.0;      ///< the roll command (rad)
  double pitch_command = 0.0;     ///< the pitch command (rad)
  double along = 0.0;             ///< the path point (m of arc length)
  double best = 0.0;              ///< the farthest path point (m)
  int steps = 0;                  ///< steps taken
  BoardEnd end = BoardEnd::none;  ///< how the episode has ended (none while it runs)
};

/// The whole board as one episode from the maze's start to its goal; owns its simulation, shares the model.
class BoardTask {
public:
  /// Sets up the task on model; throws brio::Error on a bad config, a maze without a path of two points and a
  /// goal, or a control period that is not a whole number of the model's time steps.
  BoardTask(ModelPtr model, const BoardTaskConfig& config);

  /// Length of the observation (6 or 17).
  int observation_size() const noexcept;
  /// Values per action: 1 (an index 0 to 3) for discrete actions, 2 for rate commands.
  int action_size() const noexcept { return config_.actions == BoardActions::rate ? 2 : 1; }
  /// The lowest and highest value of each observed value, in the observation's order and units.
  std::pair<std::vector<double>, std::vector<double>> observation_bounds() const;

  /// Starts an episode: the ball at the maze's start moved by Gaussian noise drawn from seed (kept free of walls and
  /// holes), the board level.
  void reset(std::uint64_t seed);
  /// One discrete action (0 to 3, the thesis's a0 to a3) for one control period; throws brio::Error otherwise or
  /// after the episode ended.
  BoardStep step(int action);
  /// One rate command for one control period: pitch and roll rates as fractions in [-1, 1] of each servo's rate;
  /// throws brio::Error on values outside it (NaN included) or after the episode ended.
  BoardStep step(double pitch_rate, double roll_rate);
  /// Writes the observation now into out (observation_size() values).
  void observe(double* out) const;
  /// The episode as it is now.
  BoardTaskSnapshot snapshot() const;
  /// Returns to a snapshot of this task's episodes; the steps that follow are bit for bit those that followed it.
  void restore(const BoardTaskSnapshot& snapshot);

  /// True once a step ended the episode (reset starts the next).
  bool ended() const noexcept { return end_ != BoardEnd::none; }
  /// How the episode ended (none while it runs).
  BoardEnd end() const noexcept { return end_; }
  /// Steps taken this episode.
  int steps() const noexcept { return steps_; }
  /// The ball's path point as arc length (m) along the marked path.
  double along() const noexcept { return tracker_->along(); }
  /// The farthest path point reached this episode as a fraction of the path's length.
  double progress() const noexcept { return tracker_->best() / path_.length(); }
  /// Physics time steps per action.
  int steps_per_action() const noexcept { return substeps_; }
  /// The marked path.
  const MazePath& path() const noexcept { return path_; }
  /// The configuration.
  const BoardTaskConfig& config() const noexcept { return config_; }
  /// The shared model.
  const ModelPtr& model() const noexcept { return model_; }
  /// The simulation (its state, the ball).
  const Simulation& simulation() const noexcept { return *sim_; }

private:
  BoardStep advance();
  double uniform();

  ModelPtr model_;
  BoardTaskConfig config_;
  std::unique_ptr<Simulation> sim_;
  MazePath path_;
  int substeps_ = 1;
  std::uint64_t random_state_ = 0;
  double roll_command_ = 0.0;
  double pitch_command_ = 0.0;
  std::optional<PathTracker> tracker_;
  int steps_ = 0;
  BoardEnd end_ = BoardEnd::timeout;
};

}  // namespace brio
