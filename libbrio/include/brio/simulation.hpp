#pragma once
/// @file simulation.hpp  The ODE simulation of a ball on a tilting labyrinth board.

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>
#include <brio/model.hpp>
#include <brio/physics_params.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

namespace brio {

/// What ended (or did not end) a run: the ball fell into a hole, reached the goal, left the board, or the state
/// became unstable (NaN or a speed above PhysicsParams::max_speed).
enum class Event { none, hole, goal, left_board, unstable };

/// Lowercase name of an event: "none", "hole", "goal", "left_board", "unstable".
const char* to_string(Event event) noexcept;

/// The complete mutable state of a simulation, world frame (the board frame when the board is level).
struct SimState {
  double time = 0.0;                                        ///< simulated time (s)
  std::uint64_t steps = 0;                                  ///< time steps elapsed: time = steps * time_step
  Eigen::Vector3d ball_position{0.0, 0.0, 0.0};             ///< ball centre (m, world)
  Eigen::Quaterniond ball_orientation{1.0, 0.0, 0.0, 0.0};  ///< ball orientation (unit quaternion, world)
  Eigen::Vector3d ball_velocity{0.0, 0.0, 0.0};             ///< ball centre velocity (m/s, world)
  Eigen::Vector3d ball_angular_velocity{0.0, 0.0, 0.0};     ///< ball angular velocity (rad/s, world)
  double roll = 0.0;                                        ///< roll joint angle (rad)
  double pitch = 0.0;                                       ///< pitch joint angle (rad)
  double roll_command = 0.0;                                ///< commanded roll angle (rad), within the joint limits
  double pitch_command = 0.0;                               ///< commanded pitch angle (rad), within the joint limits
  double roll_rate = 0.0;                                   ///< roll joint rate during the last step (rad/s)
  double pitch_rate = 0.0;                                  ///< pitch joint rate during the last step (rad/s)
  Event event = Event::none;                                ///< the terminal event, none while running
  int hole = -1;                                            ///< index of the hole the ball fell into, else -1
};

/// The ball as seen on the board: centre position and velocity relative to the board, board frame.
struct BallOnBoard {
  Eigen::Vector3d position{0.0, 0.0, 0.0};  ///< centre (m, board frame; z = radius when resting on the floor)
  Eigen::Vector3d velocity{0.0, 0.0, 0.0};  ///< velocity relative to the board surface (m/s, board frame)
};

/// How to place the ball at a reset: on the floor at position, rolling without slipping at velocity.
struct BallStart {
  Vec2 position{0.0, 0.0};  ///< centre on the floor (m, board frame)
  Vec2 velocity{0.0, 0.0};  ///< velocity along the floor (m/s, board frame)
};

/// Per-trial variation of the ball and floor, as factors on the model's values (1: unchanged).
struct PhysicsVariation {
  double friction = 1.0;  ///< scales floor friction and rolling resistance (> 0)
  double density = 1.0;   ///< scales the ball's density, hence its mass (> 0)
};

/// A ball on a labyrinth board in ODE: owns all mutable state, shares the immutable model it was built from.
class Simulation {
public:
  /// Builds the ODE scene for model; the ball starts at the maze's start on a level board. Throws brio::Error on a
  /// null model.
  explicit Simulation(ModelPtr model);
  /// Builds a model of copies of the parts and the scene for it (see make_model).
  Simulation(const Maze& maze, const BoardMechanism& mechanism, const PhysicsParams& params = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Puts the ball on the floor as described, the board at the given joint angles (rad, clamped to the limits)
  /// and commanded to stay there; time restarts at 0. Throws brio::Error if the ball would overlap a wall.
  void reset(const BallStart& ball, double roll = 0.0, double pitch = 0.0);

  /// Commands the servos to the given joint angles (rad); they are clamped to the joint limits and reached at
  /// the joints' velocity limits.
  void command(double roll, double pitch);

  /// Advances one physics step of PhysicsParams::time_step; returns the event (none while running). After an
  /// event the state is frozen and step() returns the same event.
  Event step();

  /// Advances one solver step spanning 1 to steps time steps (at least 1): exactly one under the fixed scheme
  /// (PhysicsParams::max_time_step 0), else as many as the ball's speed and its distance to the nearest wall,
  /// hole rim and goal allow (docs/physics.md, "adaptive steps"); returns the event. Throws brio::Error on 0.
  Event step_at_most(std::uint64_t steps);

  /// Steps until seconds have passed (adaptively under an adaptive scheme) or an event happens; returns the event.
  Event run_for(double seconds);

  /// The complete state.
  const SimState& state() const noexcept;

  /// Restores a state taken from state(); the continuation is bit-identical to the original one (under the same
  /// variation).
  void set_state(const SimState& state);

  /// Applies a per-trial variation of friction and mass to the model's values (not cumulative); throws
  /// brio::Error on factors that are not finite and positive or that leave the physics invalid.
  void set_variation(const PhysicsVariation& variation);
  /// The variation in force.
  const PhysicsVariation& variation() const noexcept;

  /// The ball in the board frame.
  BallOnBoard ball() const;

  /// Total mechanical energy of the ball (J): translational and rotational kinetic plus gravitational potential
  /// (height in the world frame, zero at the level floor's surface).
  double ball_energy() const;

  /// Messages ODE's solver raised during this simulation's steps (such as a degenerate contact LCP, from which it
  /// recovers); counted instead of printed.
  std::uint64_t solver_warnings() const noexcept;
  /// Solver steps taken during this simulation's life, over all resets (fewer than the time steps under the
  /// adaptive scheme).
  std::uint64_t solver_steps() const noexcept;

  /// The shared model.
  const ModelPtr& model() const noexcept;
  /// The maze being simulated.
  const Maze& maze() const noexcept;
  /// The board mechanism.
  const BoardMechanism& mechanism() const noexcept;
  /// The physical parameters in force: the model's, with the variation applied.
  const PhysicsParams& params() const noexcept;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brio
