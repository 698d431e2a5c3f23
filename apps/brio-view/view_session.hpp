#pragma once
// what both front ends load from the options: the maze, the board, the physics, and the agent when one is asked for

#include "camera.hpp"
#include "episodes.hpp"
#include "committee_training.hpp"
#include "task_record.hpp"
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
  ModelPtr model;  // maze, mechanism and physics together, for simulations
  // with --agent: the agent and the task it replays (its record, with the options given as overrides)
  std::shared_ptr<const learning::ReplayAgent> replay;
  // with --agent naming a committee (brio train --all-areas): it plays the whole board from start to goal
  std::shared_ptr<const learning::ReplayCommittee> committee;
  learning::BoardPlayConfig board;  // its episodes' seed and length
};

// loads the maze and board, and with --agent the agent and its recorded task (warnings go to stderr); throws
// brio::Error or UsageError
ViewSession load_session(const ViewOptions& options);
// the agent's greedy episodes for --agent: the plays of brio eval with the same seed; throws UsageError without one
std::unique_ptr<AgentEpisode> make_agent_episode(const ViewSession& session);
// the initial camera: --camera, --top, else one that frames the board
OrbitCamera initial_camera(const ViewSession& session, const ViewOptions& options);
// what a trace replayed on this session's board may hold (its field, frame, speed limit and joints)
TraceBounds trace_bounds(const ViewSession& session);
// a still frame from --tilt and --ball (the maze's start by default)
ViewState still_view(const ViewSession& session, const ViewOptions& options);

}  // namespace brio::view
