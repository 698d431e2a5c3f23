#pragma once
/// @file learning_task.hpp  The labyrinth as the thesis's learning problem: a 6-value state, four relative motor
/// actions, rewards and terminal events, for one area of a maze (or the whole field). Knows nothing of nets.

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>
#include <brio/maze_path.hpp>
#include <brio/model.hpp>
#include <brio/physics_params.hpp>
#include <brio/simulation.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace brio {

/// The state s = (x, y, Vx, Vy, P1, P2): ball position and velocity relative to the area's centre in the board
/// frame, multiplied by state_scale (10, as the thesis: metres become decimetres), and the motor positions P1 =
/// pitch (tilts about y, moves the ball along x) and P2 = roll (about x, moves it along -y), in degrees.
using TaskState = std::array<double, 6>;

/// What the learner observes besides the state s.
enum class StateInputs {
  thesis,  ///< the state s alone (the thesis)
  path     ///< s and the path inputs of the area's stretch of path (PathInputs)
};

/// Lowercase name: "thesis", "path".
const char* to_string(StateInputs inputs) noexcept;
/// The inputs named name ("thesis" or "path"), or nullopt.
std::optional<StateInputs> state_inputs_from_string(const std::string& name);

/// The path inputs (f, Cx, Cy, Hx, Hy): f the fraction of the area's stretch of path the ball's nearest point of it
/// has come (0 at the entry, 1 at the subgoal), C the offset from the ball to the path path_lookahead further on,
/// and H the offset to the nearest hole's centre, its length capped at hole_input_reach; offsets in the board frame
/// times state_scale.
using PathInputs = std::array<double, 5>;

/// How far ahead of the ball's nearest point the path inputs' C looks along the path (m).
inline constexpr double path_lookahead = 0.02;
/// The path inputs' offset to the nearest hole is at most this long (m): farther holes all read as this far.
inline constexpr double hole_input_reach = 0.05;

/// The path inputs of a ball at p (m, board frame) whose nearest point of a stretch of path lies at arc length along
/// (m), for the stretch [from, to] (m) of path on maze, offsets times scale.
PathInputs path_inputs(const Maze& maze, const MazePath& path, std::pair<double, double> stretch, double along,
                       const Vec2& p, double scale);

/// How far beyond the field's edges (m) a ball's centre may be observed: the simulation ends an episode once the
/// ball is beyond the frame's side, and one step at the top speed covers at most 5 cm more.
inline constexpr double board_margin = 0.1;

/// Why a step ended a trial.
enum class TaskEnd {
  none,          ///< still running
  hole,          ///< the ball fell into a hole
  subgoal,       ///< the ball reached the area's subgoal (or the maze's goal)
  left_area,     ///< the ball rolled out of the area
  left_board,    ///< the ball left the board
  unstable,      ///< the simulation became unstable
  handover_lost  ///< the ball reached the subgoal in a state the next area turned down (LearningTask::refuse_handover)
};

/// Lowercase name: "none", "hole", "subgoal", "left_area", "left_board", "unstable", "handover_lost".
const char* to_string(TaskEnd end) noexcept;

/// Rewards of a step by how it ended (the thesis: two holes -1 in a hole, 0 otherwise; areas -0.5 in a hole, +1 at
/// the subgoal, 0 otherwise).
struct TaskRewards {
  double hole = -1.0;      ///< falling into a hole
  double subgoal = 1.0;    ///< reaching the subgoal
  double left_area = 0.0;  ///< rolling out of the area
  double step = 0.0;       ///< any other step
  /// On an area's stretch of path: added each step, this times the fraction of the stretch the ball came forward
  /// along it (negative going back), so that the whole stretch is worth this much on the way to the subgoal.
  double progress = 0.0;
};

/// Optional realism for sim-to-real work; all off by default.
struct TaskRealism {
  double observation_noise = 0.0;  ///< standard deviation of Gaussian noise on each observed (scaled) state value
  int action_delay = 0;            ///< actions take effect this many action periods late (0 to 100)
  double friction_spread = 0.0;    ///< per trial, floor friction and rolling resistance scaled by 1 + U(-f, f)
  double mass_spread = 0.0;        ///< per trial, ball density scaled by 1 + U(-m, m)
};

/// On an area's stretch of path, coming to its end reaches the subgoal only this near it (m): not from across a wall.
inline constexpr double subgoal_line_reach = 0.03;

/// A state a trial may start from, as a neighbouring area's policy hands the ball over.
struct TaskStart {
  Vec2 position{0.0, 0.0};  ///< ball centre (m, board frame)
  Vec2 velocity{0.0, 0.0};  ///< ball velocity (m/s, board frame)
  double roll = 0.0;        ///< roll command (rad), clamped to the joint's limits
  double pitch = 0.0;       ///< pitch command (rad), clamped to the joint's limits
};

/// How the task is set up.
struct TaskConfig {
  int area = -1;                 ///< index into the maze's areas; -1: the whole field, no subgoal (two holes)
  double action_period = 0.05;   ///< seconds between actions (the thesis's "motor frequency"); physics steps between
  double action_step_deg = 0.1;  ///< size of each motor offset (deg)
  double state_scale = 10.0;     ///< position and velocity scale of the state (thesis: 10)
  double motor_scale = 1.0;      ///< scale of the state's motor positions, which are in degrees times this (thesis: 1)
  double subgoal_radius = 0.01;  ///< the subgoal is reached within this distance of its point (m), or on an area's
                                 ///< stretch of path by coming to its end (within 3 cm of the subgoal)
  bool random_start = false;     ///< start anywhere in the area (else at the fixed start)
  double start_span = 1.0;       ///< random starts come from this central fraction of the area's extent (0, 1];
                                 ///< on an area's stretch of path, from this first fraction of the stretch
  double start_speed = 0.0;      ///< random starts on a stretch of path roll along it at U(0, start_speed) (m/s)
  double start_tilt_deg = 0.0;   ///< random starts begin with each motor at U(-t, t) degrees (within its limits)
  double path_start_offset = 0.004;  ///< random starts on a stretch of path lie up to this far to either side (m)
  /// When set, random starts (not the handed-over ones) are drawn again until braking by the task's actions keeps
  /// the ball's centre this far (m) from every hole's rim for 3 s (keeps_clear_of_holes).
  std::optional<double> start_stop_margin;
  double leave_margin = 0.0;  ///< the ball has left its area once its centre is this far outside the rectangle (m)
  /// Up to this far beyond a side (m), a ball pressed against a wall or the frame beyond that side has not left its
  /// area (area_holds): the wall keeps it in; 0: the rectangle alone.
  double wall_hold = 0.0;
  StateInputs inputs = StateInputs::thesis;  ///< what is observed besides s; path needs an area on the maze's path
  /// The subgoal counts only for a ball at most this fast (m/s) with both motors within handover_tilt_deg of level,
  /// so that the next area gets the ball in a state it can take over; a faster or tilted ball rolls on.
  double handover_speed = std::numeric_limits<double>::infinity();
  double handover_tilt_deg = std::numeric_limits<double>::infinity();  ///< see handover_speed (deg)
  /// When set, the subgoal counts only for a ball that braking by the task's actions stops before its centre comes
  /// within this far (m) of a hole's rim (stops_clear_of_holes); a ball that cannot be stopped in time rolls on.
  std::optional<double> handover_stop_margin;
  /// When true, an area's subgoal counts only for a ball the next area holds (area_holds, under leave_margin and
  /// wall_hold), so that the next area does not lose it at once; the last area's goal is not affected.
  bool handover_inside_next = false;
  std::vector<TaskStart> handed_over;  ///< random starts take one of these in handed_over_share of the trials
  double handed_over_share = 0.5;      ///< the share of random starts drawn from handed_over, in [0, 1]
  std::optional<Vec2> start;  ///< fixed start (m, board frame); default: the maze's start, else the area centre
  TaskRewards rewards{};      ///< rewards by outcome
  TaskRealism realism{};      ///< noise, delay, randomised physics (off)
  /// Throws brio::Error naming the first invalid field.
  void validate() const;
};

/// True when sim's ball reaches subgoal (m, board frame) under config: within subgoal_radius of it, or within
/// subgoal_line_reach of it once past_stretch_end (its nearest path point at or past the subgoal's arc length), and
/// within the hand-over bounds (no faster than handover_speed, both joints within handover_tilt_deg of level).
bool reaches_subgoal(const TaskConfig& config, const Simulation& sim, const Vec2& subgoal, bool past_stretch_end);

/// True unless config.handover_inside_next asks that the area after area (an index into maze's areas) hold a ball
/// of radius r (m) centred at p (m, board frame) and it does not (area_holds, under leave_margin and wall_hold);
/// the last area has none after it, so its goal is not affected.
bool next_area_takes(const Maze& maze, const TaskConfig& config, int area, const Vec2& p, double r);

/// True when braking by config's actions (every action_period both joints turned by action_step_deg, each against
/// the ball's velocity along its axis, within the joints' limits, at the servos' rates) stops a ball at p rolling
/// at v (m, m/s, board frame), the joints commanded to roll and pitch (rad), before its centre comes within margin
/// (m) of any hole's rim: the rolling law a = 5/7 g sin(tilt) on each axis (positive pitch towards +x, positive roll
/// towards -y), rolling resistance left out; a ball that reaches a wall first counts as stopped there.
bool stops_clear_of_holes(const Model& model, const TaskConfig& config, const Vec2& p, const Vec2& v, double roll,
                          double pitch, double margin);

/// True when the braking rule of stops_clear_of_holes, held for its whole horizon of 3 s (not ended once the
/// velocity turns against v), keeps the centre of a ball at p rolling at v (m, m/s, board frame), the joints
/// commanded to roll and pitch (rad), at least margin (m) from every hole's rim: a ball at rest on a board tilted
/// towards a hole is not clear because it has not yet moved.
bool keeps_clear_of_holes(const Model& model, const TaskConfig& config, const Vec2& p, const Vec2& v, double roll,
                          double pitch, double margin);

/// One action's outcome.
struct TaskStep {
  TaskState state{};                      ///< the observed next state
  double reward = 0.0;                    ///< reward of the step
  TaskEnd end = TaskEnd::none;            ///< why the trial ended, none while it runs
  int hole = -1;                          ///< the hole the ball fell into (0-based), else -1
  std::optional<double> progress_reward;  ///< the part of reward for progress along the area's stretch, when given
};

/// One action: how far it turns each command, in units of TaskConfig::action_step_deg (-1, 0 or 1).
struct ActionOffset {
  int roll = 0;   ///< steps of the roll command
  int pitch = 0;  ///< steps of the pitch command
  friend bool operator==(const ActionOffset&, const ActionOffset&) = default;
};

/// The learning problem over one area of a maze; owns its simulation, shares the immutable model.
class LearningTask {
public:
  /// The four actions as offsets of the roll and pitch commands in units of action_step_deg: the thesis's a0 to a3
  /// (Table 4.3), which it writes as (P1 = pitch, P2 = roll) pairs (-,+), (-,-), (+,+), (+,-).
  static constexpr std::array<ActionOffset, 4> actions{
      {{.roll = 1, .pitch = -1}, {.roll = -1, .pitch = -1}, {.roll = 1, .pitch = 1}, {.roll = -1, .pitch = 1}}};
  /// The index into actions of the action turning the roll command by roll and the pitch command by pitch steps
  /// (each 1 or -1; any other value counts as -1).
  static constexpr int action_towards(int roll, int pitch) noexcept {
    return (pitch == 1 ? 2 : 0) + (roll == 1 ? 0 : 1);
  }
  /// Length of the state s.
  static constexpr int state_size = 6;
  /// Length of the observation: s, followed by the path inputs when config().inputs is path.
  int input_count() const noexcept { return input_count_for(config_); }
  /// The observation's length under config: 6, or 11 with the path inputs.
  static int input_count_for(const TaskConfig& config) noexcept {
    return state_size + (config.inputs == StateInputs::path ? static_cast<int>(PathInputs{}.size()) : 0);
  }

  /// Sets up the task on model; throws brio::Error on a bad config or an area index the maze lacks.
  LearningTask(ModelPtr model, const TaskConfig& config);
  /// Sets up the task on a model of copies of the parts (see make_model).
  LearningTask(const Maze& maze, const BoardMechanism& mechanism, const PhysicsParams& physics,
               const TaskConfig& config);

  /// Starts a trial from a level board; seed drives the random start and the realism draws of this trial.
  TaskState reset(std::uint64_t seed);
  /// Applies action 0..3 for one action period and returns the outcome.
  TaskStep step(int action);
  /// The ball (position and velocity, m and m/s, board frame) and the motor commands (rad) as a neighbouring area
  /// takes them over now.
  TaskStart handover_state() const;
  /// A step that reached the subgoal, re-scored as a hand-over the next area turned down: it ends as handover_lost
  /// at the hole's reward (plus its progress reward). Which hand-overs count is the caller's (a committee's) choice.
  TaskStep refuse_handover(TaskStep reached) const;

  /// The area's rectangle lower and upper corners (m, board frame): the area, or the whole field.
  std::pair<Vec2, Vec2> bounds() const noexcept { return {lo_, hi_}; }
  /// The area's centre (m, board frame), the origin of the state's positions.
  Vec2 centre() const noexcept { return (lo_ + hi_) / 2.0; }
  /// The area's stretch of path as arc lengths (m) along the maze's path, when random starts run along it.
  const std::optional<std::pair<double, double>>& stretch() const noexcept { return stretch_; }
  /// The subgoal (m, board frame), if the task has one.
  const std::optional<Vec2>& subgoal() const noexcept { return subgoal_; }
  /// The shared model.
  const ModelPtr& model() const noexcept { return model_; }
  /// The simulation (its state, the ball).
  const Simulation& simulation() const noexcept { return *sim_; }
  /// Time steps of PhysicsParams::time_step per action (fewer solver steps under adaptive steps).
  int steps_per_action() const noexcept { return substeps_; }
  /// The configuration.
  const TaskConfig& config() const noexcept { return config_; }
  /// The lowest and highest value of each observed value (input_count() of them, in the observation's order and
  /// scale): positions on the field (and board_margin beyond it), speeds up to PhysicsParams::max_speed, the motors
  /// within their limits, the path inputs' ranges; all infinite when observation noise is on.
  std::pair<std::vector<double>, std::vector<double>> observation_bounds() const;
  /// The state of the ball and motors now, without noise.
  TaskState true_state() const;
  /// The path inputs observed with the last reset or step (with their noise), when config().inputs is path.
  const PathInputs& observed_path_inputs() const noexcept { return observed_path_; }
  /// The path inputs of the ball now, without noise; zeros unless config().inputs is path.
  PathInputs true_path_inputs() const;

private:
  void observe_path_inputs();
  Vec2 random_start();
  Vec2 random_path_start();
  double uniform();
  double gaussian();

  ModelPtr model_;
  const Maze& maze_;
  const BoardMechanism& mechanism_;
  const PhysicsParams& physics_;
  TaskConfig config_;
  Vec2 lo_, hi_;
  std::optional<Vec2> subgoal_;
  MazePath path_;
  std::optional<std::pair<double, double>> stretch_;  // arc lengths (m) of the area's entry and subgoal
  Vec2 start_velocity_{0.0, 0.0};                     // of the trial being set up (m/s)
  double along_ = 0.0;                                // arc length (m) of the ball's nearest point of the stretch
  PathInputs observed_path_{};
  int substeps_ = 1;
  std::unique_ptr<Simulation> sim_;
  std::uint64_t random_state_ = 0;
  std::deque<int> pending_;                          // actions chosen but not yet applied (realism.action_delay)
  double pitch_command_ = 0.0, roll_command_ = 0.0;  // rad
};

// action_towards agrees with the table of actions
static_assert([] {
  for (int a = 0; a < 4; ++a) {
    const ActionOffset& o = LearningTask::actions[static_cast<std::size_t>(a)];
    if (LearningTask::action_towards(o.roll, o.pitch) != a) return false;
  }
  return true;
}());

}  // namespace brio
