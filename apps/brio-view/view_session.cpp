#include "view_session.hpp"

#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>
#include <qcon/agent_file.hpp>

#include <numbers>

namespace brio::view {

ViewSession load_session(const ViewOptions& options) {
  ViewSession s;
  const std::string name = !options.maze.empty() ? options.maze : (!options.agent.empty() ? "two-holes" : "classic");
  s.maze_file = resolve_maze_path(name);
  s.maze = std::make_unique<Maze>(load_maze(s.maze_file));
  s.mechanism = load_board_mechanism(options.urdf.empty() ? default_board_urdf_path()
                                                          : std::filesystem::path(options.urdf));
  if (options.area >= static_cast<int>(s.maze->areas().size())) {
    throw UsageError("--area " + std::to_string(options.area) + ": maze '" + s.maze->name() + "' has " +
                     std::to_string(s.maze->areas().size()) + " areas (0-based)");
  }
  return s;
}

std::unique_ptr<AgentEpisode> make_agent_episode(const ViewSession& session, const ViewOptions& options) {
  if (qcon::load_agent_file_kind(options.agent) != qcon::AgentFileKind::qcon) {
    throw UsageError(options.agent + ": a committee file; brio-view plays single QCON agents (a whole-board "
                                     "committee player is not built yet)");
  }
  TaskConfig task;
  task.area = options.area;
  task.action_period = options.period;
  task.random_start = options.area >= 0;
  task.validate();
  return std::make_unique<AgentEpisode>(*session.maze, session.mechanism, session.physics, task,
                                        qcon::load_agent(options.agent), options.seed, options.max_actions);
}

OrbitCamera initial_camera(const ViewSession& session, const ViewOptions& options) {
  OrbitCamera c = framing_camera(session.maze->field().x(), session.maze->field().y());
  if (options.top) c.elevation = std::numbers::pi / 2.0;
  if (options.camera) {
    c.yaw = (*options.camera)[0] * std::numbers::pi / 180.0;
    c.elevation = (*options.camera)[1] * std::numbers::pi / 180.0;
    c.distance = (*options.camera)[2];
  }
  return c;
}

ViewState still_view(const ViewSession& session, const ViewOptions& options) {
  ViewState v;
  const double r = session.physics.ball_radius;
  const Vec2 p = options.ball.value_or(session.maze->start());
  v.ball = Eigen::Vector3d(p.x(), p.y(), r);
  v.ball_radius = r;
  if (options.tilt_deg) {
    v.roll = (*options.tilt_deg)[0] * std::numbers::pi / 180.0;
    v.pitch = (*options.tilt_deg)[1] * std::numbers::pi / 180.0;
    if (clamp_to_limits(session.mechanism.roll, v.roll) != v.roll ||
        clamp_to_limits(session.mechanism.pitch, v.pitch) != v.pitch) {
      throw UsageError("--tilt: the angles lie outside the board's joint limits (the URDF's, +-3 deg by default)");
    }
  }
  v.active_area = options.area;
  return v;
}

}  // namespace brio::view
