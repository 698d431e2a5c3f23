#pragma once
/// @file model.hpp  The immutable model of a labyrinth: the validated maze, the board mechanism and the physical
/// parameters together, shared by every simulation and task that uses it (as MuJoCo's mjModel).

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>
#include <brio/physics_params.hpp>

#include <memory>

namespace brio {

/// What is loaded once and never changes during a run; built validated, shared as a ModelPtr.
class Model {
public:
  /// Takes the parts; throws brio::Error when the physics or the mechanism's limits are invalid.
  Model(Maze maze, BoardMechanism mechanism, PhysicsParams physics = {});
  /// The maze (board frame, m).
  const Maze& maze() const noexcept { return maze_; }
  /// The tilt mechanism (joint axes, limits in rad, servo rates in rad/s).
  const BoardMechanism& mechanism() const noexcept { return mechanism_; }
  /// The physical parameters (SI).
  const PhysicsParams& physics() const noexcept { return physics_; }

private:
  Maze maze_;
  BoardMechanism mechanism_;
  PhysicsParams physics_;
};

/// A shared, immutable model.
using ModelPtr = std::shared_ptr<const Model>;

/// Builds a shared model from its parts (see Model's constructor).
ModelPtr make_model(Maze maze, BoardMechanism mechanism, PhysicsParams physics = {});

}  // namespace brio
