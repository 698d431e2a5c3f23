#pragma once
// what both front ends load from the options: the maze, the board, the physics, and the agent when one is asked for

#include "camera.hpp"
#include "episodes.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>
#include <brio/physics_params.hpp>

#include <memory>
#include <string>

namespace brio::view {

// bad options or input files: reported with exit status 2
using app::UsageError;

struct ViewSession {
  std::unique_ptr<Maze> maze;
  std::filesystem::path maze_file;
  BoardMechanism mechanism;
  PhysicsParams physics;
};

// loads the maze and board; throws brio::Error or UsageError
ViewSession load_session(const ViewOptions& options);
// the agent episode for --agent; throws qcon::Error, brio::Error or UsageError
std::unique_ptr<AgentEpisode> make_agent_episode(const ViewSession& session, const ViewOptions& options);
// the initial camera: --camera, --top, else one that frames the board
OrbitCamera initial_camera(const ViewSession& session, const ViewOptions& options);
// a still frame from --tilt and --ball (the maze's start by default)
ViewState still_view(const ViewSession& session, const ViewOptions& options);

}  // namespace brio::view
