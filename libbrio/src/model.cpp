#include "brio/model.hpp"

#include <utility>

namespace brio {

Model::Model(Maze maze, BoardMechanism mechanism, PhysicsParams physics)
    : maze_(std::move(maze)), mechanism_(std::move(mechanism)), physics_(physics) {
  physics_.validate();
  validate_mechanism(mechanism_);
}

ModelPtr make_model(Maze maze, BoardMechanism mechanism, PhysicsParams physics) {
  return std::make_shared<const Model>(std::move(maze), std::move(mechanism), physics);
}

}  // namespace brio
