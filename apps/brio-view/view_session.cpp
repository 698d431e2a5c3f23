#include "view_session.hpp"

#include "text_values.hpp"

#include <brio/data_files.hpp>
#include <brio/maze_format.hpp>

#include <iostream>

#include <numbers>

namespace brio::view {

namespace {
// the session's board is the one a replayed agent or committee plays on
void use_model(ViewSession& s, ModelPtr model, const std::string& maze) {
  s.model = std::move(model);
  s.maze_file = resolve_maze_path(maze);
  s.maze = std::make_unique<Maze>(s.model->maze());
  s.mechanism = s.model->mechanism();
  s.physics = s.model->physics();
}
}  // namespace

ViewSession load_session(const ViewOptions& options) {
  ViewSession s;
  if (!options.agent.empty() && learning::is_committee_file(options.agent)) {
    // a committee plays the whole board of its record from its start, as brio play does
    if (options.area_given) throw UsageError("--area: a committee plays the whole board, every area");
    learning::ReplayOverrides overrides;
    if (!options.maze.empty()) overrides.maze = options.maze;
    overrides.urdf = options.urdf;
    overrides.settings = options.settings;
    auto committee =
        std::make_shared<learning::ReplayCommittee>(learning::load_replay_committee(options.agent, overrides));
    for (const std::string& w : committee->warnings) std::cerr << "brio-view: warning: " << w << "\n";
    if (options.seed_given) s.board.seed = options.seed;
    if (options.max_actions_given) s.board.max_actions = options.max_actions;
    use_model(s, committee->model, committee->spec.maze);
    s.committee = std::move(committee);
    return s;
  }
  if (!options.agent.empty()) {
    // the agent's recorded maze, task, physics and mechanism, unless an option names another
    learning::ReplayOverrides overrides;
    if (!options.maze.empty()) overrides.maze = options.maze;
    if (options.area_given) overrides.area = options.area;
    overrides.urdf = options.urdf;
    overrides.settings = options.settings;
    auto replay = std::make_shared<learning::ReplayAgent>(learning::load_replay_agent(options.agent, overrides));
    for (const std::string& w : replay->warnings) std::cerr << "brio-view: warning: " << w << "\n";
    if (options.seed_given) replay->spec.seed = options.seed;
    if (options.max_actions_given) replay->spec.max_steps = options.max_actions;
    use_model(s, replay->model, replay->spec.maze);
    s.replay = std::move(replay);
    return s;
  }
  const std::string name = !options.maze.empty() ? options.maze : "classic";
  s.maze_file = resolve_maze_path(name);
  s.maze = std::make_unique<Maze>(load_maze(s.maze_file));
  s.mechanism = load_board_mechanism(resolve_mechanism_path(options.urdf));
  if (!options.settings.empty()) throw UsageError("--set: only with --agent (it overrides the agent's recorded task)");
  s.model = make_model(*s.maze, s.mechanism, s.physics);
  if (options.area >= static_cast<int>(s.maze->areas().size())) {
    throw UsageError("--area " + std::to_string(options.area) + ": maze '" + s.maze->name() + "' has " +
                     std::to_string(s.maze->areas().size()) + " areas (0-based)");
  }
  return s;
}

std::unique_ptr<AgentEpisode> make_agent_episode(const ViewSession& session) {
  if (session.committee) {
    return std::make_unique<AgentEpisode>(std::make_unique<learning::BoardPlay>(
        session.committee->model, session.committee->spec, session.committee->committee, session.board));
  }
  if (!session.replay) throw UsageError("no --agent was given");
  return std::make_unique<AgentEpisode>(
      std::make_unique<learning::GreedyPlay>(session.replay->model, session.replay->spec, session.replay->agent));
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
  const Vec2 field = session.maze->field();
  if (p.x() < r || p.y() < r || p.x() > field.x() - r || p.y() > field.y() - r) {
    using app::shortest_text;
    throw UsageError("--ball: (" + shortest_text(p.x()) + ", " + shortest_text(p.y()) + ") m puts the ball off " +
                     "the playing field (its centre must lie in [" + shortest_text(r) + ", " +
                     shortest_text(field.x() - r) + "] x [" + shortest_text(r) + ", " + shortest_text(field.y() - r) +
                     "] m)");
  }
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

TraceBounds trace_bounds(const ViewSession& session) {
  TraceBounds b;
  b.field_x = session.maze->field().x();
  b.field_y = session.maze->field().y();
  b.frame = session.maze->frame().thickness;
  b.max_speed = session.physics.max_speed;
  b.roll = session.mechanism.roll;
  b.pitch = session.mechanism.pitch;
  return b;
}

}  // namespace brio::view
