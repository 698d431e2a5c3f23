#include "brio/learning_task.hpp"

#include "brio/error.hpp"
#include "brio/maze_areas.hpp"
#include "number_text.hpp"
#include "splitmix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace brio {

const char* to_string(TaskEnd end) noexcept {
  switch (end) {
    case TaskEnd::none: return "none";
    case TaskEnd::hole: return "hole";
    case TaskEnd::subgoal: return "subgoal";
    case TaskEnd::left_area: return "left_area";
    case TaskEnd::left_board: return "left_board";
    case TaskEnd::unstable: return "unstable";
    case TaskEnd::handover_lost: return "handover_lost";
  }
  return "unknown";
}

const char* to_string(StateInputs inputs) noexcept { return inputs == StateInputs::path ? "path" : "thesis"; }

std::optional<StateInputs> state_inputs_from_string(const std::string& name) {
  if (name == "thesis") return StateInputs::thesis;
  if (name == "path") return StateInputs::path;
  return std::nullopt;
}

PathInputs path_inputs(const Maze& maze, const MazePath& path, std::pair<double, double> stretch, double along,
                       const Vec2& p, double scale) {
  const double length = stretch.second - stretch.first;
  const double f = length > 0.0 ? (along - stretch.first) / length : 1.0;
  const Vec2 ahead = path.point_at(along + path_lookahead) - p;
  // the nearest hole's centre, seen no farther than hole_input_reach
  Vec2 hole(hole_input_reach, 0.0);
  double nearest = std::numeric_limits<double>::infinity();
  for (const Hole& h : maze.holes()) {
    const Vec2 d = h.centre - p;
    if (d.norm() < nearest) {
      nearest = d.norm();
      hole = d;
    }
  }
  if (nearest > hole_input_reach) hole *= hole_input_reach / nearest;
  return {f, scale * ahead.x(), scale * ahead.y(), scale * hole.x(), scale * hole.y()};
}

void TaskConfig::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(action_period) || action_period <= 0.0 || action_period > 10.0) {
    throw Error("task: action_period must be in (0, 10] s");
  }
  if (!finite(action_step_deg) || action_step_deg <= 0.0 || action_step_deg > 10.0) {
    throw Error("task: action_step_deg must be in (0, 10] deg");
  }
  if (!finite(state_scale) || state_scale <= 0.0) throw Error("task: state_scale must be > 0");
  if (!finite(motor_scale) || motor_scale <= 0.0 || motor_scale > 100.0) {
    throw Error("task: motor_scale must be in (0, 100]");
  }
  if (!finite(subgoal_radius) || subgoal_radius <= 0.0) throw Error("task: subgoal_radius must be > 0");
  if (!finite(start_span) || start_span <= 0.0 || start_span > 1.0) throw Error("task: start_span must be in (0, 1]");
  if (!finite(start_speed) || start_speed < 0.0 || start_speed > 10.0) {
    throw Error("task: start_speed must be in [0, 10] m/s");
  }
  if (!finite(start_tilt_deg) || start_tilt_deg < 0.0 || start_tilt_deg > 90.0) {
    throw Error("task: start_tilt_deg must be in [0, 90] deg");
  }
  if (!finite(path_start_offset) || path_start_offset < 0.0 || path_start_offset > 1.0) {
    throw Error("task: path_start_offset must be in [0, 1] m");
  }
  if (!finite(leave_margin) || leave_margin < 0.0 || leave_margin > 1.0) {
    throw Error("task: leave_margin must be in [0, 1] m");
  }
  if (!finite(wall_hold) || wall_hold < 0.0 || wall_hold > 0.05) throw Error("task: wall_hold must be in [0, 0.05] m");
  if (start && !start->allFinite()) throw Error("task: start must be finite");
  if (std::isnan(handover_speed) || handover_speed <= 0.0) throw Error("task: handover_speed must be > 0 m/s");
  if (std::isnan(handover_tilt_deg) || handover_tilt_deg <= 0.0) throw Error("task: handover_tilt_deg must be > 0 deg");
  if (handover_stop_margin &&
      (!finite(*handover_stop_margin) || *handover_stop_margin < 0.0 || *handover_stop_margin > 0.1)) {
    throw Error("task: handover_stop_margin must be in [0, 0.1] m");
  }
  if (start_stop_margin && (!finite(*start_stop_margin) || *start_stop_margin < 0.0 || *start_stop_margin > 0.1)) {
    throw Error("task: start_stop_margin must be in [0, 0.1] m");
  }
  if (!finite(handed_over_share) || handed_over_share < 0.0 || handed_over_share > 1.0) {
    throw Error("task: handed_over_share must be in [0, 1]");
  }
  for (std::size_t i = 0; i < handed_over.size(); ++i) {
    const TaskStart& h = handed_over[i];
    if (!h.position.allFinite() || !h.velocity.allFinite() || !finite(h.pitch) || !finite(h.roll)) {
      throw Error("task: handed-over start " + std::to_string(i) + " must be finite");
    }
  }
  for (double r : {rewards.hole, rewards.subgoal, rewards.left_area, rewards.step, rewards.progress}) {
    if (!finite(r)) throw Error("task: rewards must be finite");
  }
  // the state values are scaled to about [-1, 1]: noise of 10 already drowns every one of them
  if (!finite(realism.observation_noise) || realism.observation_noise < 0.0 || realism.observation_noise > 10.0) {
    throw Error("task: observation_noise must be in [0, 10]");
  }
  if (realism.action_delay < 0 || realism.action_delay > 100) throw Error("task: action_delay must be 0 to 100");
  if (!finite(realism.friction_spread) || realism.friction_spread < 0.0 || realism.friction_spread >= 1.0) {
    throw Error("task: friction_spread must be in [0, 1)");
  }
  if (!finite(realism.mass_spread) || realism.mass_spread < 0.0 || realism.mass_spread >= 1.0) {
    throw Error("task: mass_spread must be in [0, 1)");
  }
}

namespace {

// how far (m) the ball's nearest point of a stretch of path may move in one physics step (the ball moves far less)
constexpr double path_window = 0.005;

ModelPtr require(ModelPtr model) {
  if (!model) throw Error("task: no model");
  return model;
}

}  // namespace

LearningTask::LearningTask(const Maze& maze, const BoardMechanism& mechanism, const PhysicsParams& physics,
                           const TaskConfig& config)
    : LearningTask(make_model(maze, mechanism, physics), config) {}

LearningTask::LearningTask(ModelPtr model, const TaskConfig& config)
    : model_(require(std::move(model))),
      maze_(model_->maze()),
      mechanism_(model_->mechanism()),
      physics_(model_->physics()),
      config_(config),
      path_(model_->maze().path()) {
  config_.validate();
  if (config_.area >= static_cast<int>(maze_.areas().size())) {
    throw Error("task: maze '" + maze_.name() + "' has " + std::to_string(maze_.areas().size()) + " areas, no area " +
                std::to_string(config_.area));
  }
  if (config_.area < -1) throw Error("task: area must be an area index or -1 (the whole field)");
  if (config_.area >= 0) {
    const Area& a = maze_.areas()[static_cast<std::size_t>(config_.area)];
    lo_ = a.min;
    hi_ = a.max;
    subgoal_ = a.subgoal;
    stretch_ = area_stretch(path_, a);
  } else {
    lo_ = Vec2(0.0, 0.0);
    hi_ = maze_.field();
  }
  const double ratio = config_.action_period / physics_.time_step;
  substeps_ = static_cast<int>(std::llround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6 * ratio) {
    throw Error("task: action_period " + detail::number_text(config_.action_period) +
                " s is not a whole number of physics steps of " + detail::number_text(physics_.time_step) + " s");
  }
  if (config_.inputs == StateInputs::path && !stretch_) {
    throw Error("task: inputs=path needs an area on the maze's path (an area with an entry, on a maze with a path)");
  }
  sim_ = std::make_unique<Simulation>(model_);
}

// splitmix64: the per-trial generator of random starts and realism draws (seeded by reset)
double LearningTask::uniform() { return detail::splitmix_uniform(random_state_); }

double LearningTask::gaussian() {
  // Box-Muller from two uniforms; 1 - u keeps the logarithm finite
  const double u = 1.0 - uniform();
  const double v = uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

Vec2 LearningTask::random_start() {
  const double r = physics_.ball_radius;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    // uniform over the central start_span of the area, kept a ball radius inside it
    const Vec2 half = (hi_ - lo_) * (0.5 * config_.start_span) - Vec2(r, r);
    const Vec2 c = centre();
    const Vec2 p(c.x() + half.x() * (2.0 * uniform() - 1.0), c.y() + half.y() * (2.0 * uniform() - 1.0));
    bool free = p.x() >= r && p.y() >= r && p.x() <= maze_.field().x() - r && p.y() <= maze_.field().y() - r;
    for (const Hole& h : maze_.holes()) free = free && (p - h.centre).norm() > h.radius;
    for (const Wall& w : maze_.walls()) free = free && distance_to_wall(w, p) >= r;
    if (subgoal_) free = free && (p - *subgoal_).norm() > config_.subgoal_radius;
    if (free) return p;
  }
  throw Error("task: found no free start in the area after 10000 tries");
}

Vec2 LearningTask::random_path_start() {
  const double r = physics_.ball_radius;
  const auto [from, to] = *stretch_;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    // along the first start_span of the stretch, to either side of the path, moving along it
    const double s = from + (to - from) * config_.start_span * uniform();
    const Vec2 along = path_.tangent_at(s);
    const Vec2 p =
        path_.point_at(s) + Vec2(-along.y(), along.x()) * (config_.path_start_offset * (2.0 * uniform() - 1.0));
    const double speed = config_.start_speed * uniform();
    bool free = p.x() >= std::max(lo_.x(), r) && p.y() >= std::max(lo_.y(), r) &&
                p.x() <= std::min(hi_.x(), maze_.field().x() - r) && p.y() <= std::min(hi_.y(), maze_.field().y() - r);
    for (const Hole& h : maze_.holes()) free = free && (p - h.centre).norm() > h.radius + r;
    for (const Wall& w : maze_.walls()) free = free && distance_to_wall(w, p) >= r;
    free = free && (p - *subgoal_).norm() > config_.subgoal_radius;
    if (free) {
      start_velocity_ = along * speed;
      return p;
    }
  }
  throw Error("task: found no free start on the area's stretch of path after 10000 tries");
}

TaskState LearningTask::true_state() const {
  const BallOnBoard b = sim_->ball();
  const Vec2 c = centre();
  const double k = config_.state_scale;
  const double deg = 180.0 / std::numbers::pi * config_.motor_scale;
  return {k * (b.position.x() - c.x()), k * (b.position.y() - c.y()), k * b.velocity.x(),
          k * b.velocity.y(),           sim_->state().pitch * deg,    sim_->state().roll * deg};
}

std::pair<std::vector<double>, std::vector<double>> LearningTask::observation_bounds() const {
  const auto n = static_cast<std::size_t>(input_count());
  if (config_.realism.observation_noise > 0.0) {
    const double inf = std::numeric_limits<double>::infinity();
    return {std::vector<double>(n, -inf), std::vector<double>(n, inf)};
  }
  const double k = config_.state_scale;
  const double v = k * physics_.max_speed;
  const double deg = 180.0 / std::numbers::pi * config_.motor_scale;
  const Vec2 c = centre();
  const Vec2 field = maze_.field();
  std::vector<double> lo{k * (-board_margin - c.x()),  k * (-board_margin - c.y()), -v, -v,
                         mechanism_.pitch.lower * deg, mechanism_.roll.lower * deg};
  std::vector<double> hi{k * (field.x() + board_margin - c.x()),
                         k * (field.y() + board_margin - c.y()),
                         v,
                         v,
                         mechanism_.pitch.upper * deg,
                         mechanism_.roll.upper * deg};
  if (config_.inputs == StateInputs::path) {
    // f along the stretch, the path ahead anywhere on the field, the nearest hole within its reach
    const double far_x = k * (field.x() + 2.0 * board_margin), far_y = k * (field.y() + 2.0 * board_margin);
    const double h = k * hole_input_reach;
    lo.insert(lo.end(), {0.0, -far_x, -far_y, -h, -h});
    hi.insert(hi.end(), {1.0, far_x, far_y, h, h});
  }
  return {lo, hi};
}

bool reaches_subgoal(const TaskConfig& config, const Simulation& sim, const Vec2& subgoal, bool past_stretch_end) {
  const BallOnBoard b = sim.ball();
  const double distance = (Vec2(b.position.x(), b.position.y()) - subgoal).norm();
  if (distance > config.subgoal_radius && !(past_stretch_end && distance <= subgoal_line_reach)) return false;
  const double tilt = config.handover_tilt_deg * std::numbers::pi / 180.0;
  if (!(std::hypot(b.velocity.x(), b.velocity.y()) <= config.handover_speed && std::abs(sim.state().pitch) <= tilt &&
        std::abs(sim.state().roll) <= tilt)) {
    return false;
  }
  const Vec2 p(b.position.x(), b.position.y());
  if (config.area >= 0 && !next_area_takes(sim.maze(), config, config.area, p, sim.model()->physics().ball_radius)) {
    return false;
  }
  return !config.handover_stop_margin ||
         stops_clear_of_holes(*sim.model(), config, p, Vec2(b.velocity.x(), b.velocity.y()), sim.state().roll_command,
                              sim.state().pitch_command, *config.handover_stop_margin);
}

bool next_area_takes(const Maze& maze, const TaskConfig& config, int area, const Vec2& p, double r) {
  const std::size_t next = static_cast<std::size_t>(area) + 1;
  return !config.handover_inside_next || next >= maze.areas().size() ||
         area_holds(maze, maze.areas()[next], p, r, config.leave_margin, config.wall_hold);
}

namespace {

// the braking rule of stops_clear_of_holes from (p, v, pitch, roll); until_reversed: done once the velocity turns
// against v, else only at the horizon, at a wall or at the field's edge
bool brakes_clear_of_holes(const Model& model, const TaskConfig& config, const Vec2& p, const Vec2& v, double pitch,
                           double roll, double margin, bool until_reversed) {
  const Maze& maze = model.maze();
  const BoardMechanism& joints = model.mechanism();
  const double r = model.physics().ball_radius;
  const double k = 5.0 / 7.0 * model.physics().gravity;
  const double step = config.action_step_deg * std::numbers::pi / 180.0;
  constexpr double dt = 0.001, longest = 3.0;
  const int per_action = std::max(1, static_cast<int>(std::lround(config.action_period / dt)));
  // only the holes and walls a ball could reach in that time matter
  const double tilt_max = std::max({std::abs(joints.pitch.lower), std::abs(joints.pitch.upper),
                                    std::abs(joints.roll.lower), std::abs(joints.roll.upper)});
  const double reach = v.norm() * longest + 0.5 * k * std::sin(tilt_max) * longest * longest + r + margin;
  // each hole and wall with a lower bound on its clearance (the gap beyond its test, m) as of the distance
  // travelled so far: the gaps change by at most the distance travelled, so a gap is computed again only once the
  // bound can no longer show it clear (the same answers as computing every gap at every step)
  struct Watched {
    const Hole* hole = nullptr;
    const Wall* wall = nullptr;
    double clear_until = -1.0;  // travelled distance (m) up to which the test surely passes
  };
  std::vector<Watched> watched;
  for (const Hole& h : maze.holes()) {
    if ((h.centre - p).norm() <= reach + h.radius) watched.push_back({&h, nullptr});
  }
  for (const Wall& w : maze.walls()) {
    if (distance_to_wall(w, p) <= reach) watched.push_back({nullptr, &w});
  }
  constexpr double slack = 1e-9;  // m, far above the rounding of the gaps and of the distance travelled
  double travelled = 0.0;
  Vec2 x = p, u = v;
  double joint_p = pitch, joint_r = roll, command_p = pitch, command_r = roll;
  for (int i = 0; i * dt < longest; ++i) {
    if (until_reversed && u.dot(v) <= 0.0) return true;
    if (i % per_action == 0) {
      // each joint against its axis's velocity (positive pitch drives +x, positive roll -y), else back to level
      const double dp = std::abs(u.x()) > 1e-4 ? (u.x() > 0.0 ? -1.0 : 1.0) : (command_p > 0.0 ? -1.0 : 1.0);
      const double dr = std::abs(u.y()) > 1e-4 ? (u.y() > 0.0 ? 1.0 : -1.0) : (command_r > 0.0 ? -1.0 : 1.0);
      command_p = clamp_to_limits(joints.pitch, command_p + dp * step);
      command_r = clamp_to_limits(joints.roll, command_r + dr * step);
    }
    joint_p = servo_advance(joints.pitch, joint_p, command_p, dt);
    joint_r = servo_advance(joints.roll, joint_r, command_r, dt);
    u += dt * Vec2(k * std::sin(joint_p), -k * std::sin(joint_r));
    x += dt * u;
    travelled += dt * u.norm();
    // the holes come first in the list: every hole is clear at this step before a wall's contact ends the roll
    for (Watched& w : watched) {
      if (travelled < w.clear_until) continue;
      if (w.hole) {
        const double d = (x - w.hole->centre).norm();
        if (d < w.hole->radius + margin) return false;
        w.clear_until = travelled + (d - (w.hole->radius + margin)) - slack;
      } else {
        const double d = distance_to_wall(*w.wall, x);
        if (d < r) return true;
        w.clear_until = travelled + (d - r) - slack;
      }
    }
    if (x.x() < r || x.y() < r || x.x() > maze.field().x() - r || x.y() > maze.field().y() - r) return true;
  }
  return true;
}

}  // namespace

bool stops_clear_of_holes(const Model& model, const TaskConfig& config, const Vec2& p, const Vec2& v, double roll,
                          double pitch, double margin) {
  return brakes_clear_of_holes(model, config, p, v, pitch, roll, margin, true);
}

bool keeps_clear_of_holes(const Model& model, const TaskConfig& config, const Vec2& p, const Vec2& v, double roll,
                          double pitch, double margin) {
  return brakes_clear_of_holes(model, config, p, v, pitch, roll, margin, false);
}

PathInputs LearningTask::true_path_inputs() const {
  if (config_.inputs != StateInputs::path) return {};
  const auto b = sim_->ball().position;
  return path_inputs(maze_, path_, *stretch_, along_, Vec2(b.x(), b.y()), config_.state_scale);
}

void LearningTask::observe_path_inputs() {
  if (config_.inputs != StateInputs::path) return;
  observed_path_ = true_path_inputs();
  if (config_.realism.observation_noise > 0.0) {
    for (double& v : observed_path_) v += config_.realism.observation_noise * gaussian();
  }
}

TaskState LearningTask::reset(std::uint64_t seed) {
  random_state_ = seed;
  const TaskRealism& real = config_.realism;
  if (real.friction_spread > 0.0 || real.mass_spread > 0.0) {
    PhysicsVariation v;
    v.friction = 1.0 + real.friction_spread * (2.0 * uniform() - 1.0);
    v.density = 1.0 + real.mass_spread * (2.0 * uniform() - 1.0);
    sim_->set_variation(v);
  }
  Vec2 start;
  start_velocity_ = Vec2::Zero();
  pitch_command_ = roll_command_ = 0.0;
  const bool handed_over =
      config_.random_start && !config_.handed_over.empty() && uniform() < config_.handed_over_share;
  if (handed_over) {
    // one of the states a neighbouring area's policy handed the ball over in
    const auto n = config_.handed_over.size();
    const TaskStart& h =
        config_.handed_over[std::min(n - 1, static_cast<std::size_t>(uniform() * static_cast<double>(n)))];
    start = h.position;
    start_velocity_ = h.velocity;
    pitch_command_ = clamp_to_limits(mechanism_.pitch, h.pitch);
    roll_command_ = clamp_to_limits(mechanism_.roll, h.roll);
  } else if (config_.random_start) {
    // a random start, drawn again (position, speed and tilt) until the ball can be braked clear of the holes
    for (int attempt = 0;; ++attempt) {
      start = stretch_ ? random_path_start() : random_start();
      if (config_.start_tilt_deg > 0.0) {
        const double t = config_.start_tilt_deg * std::numbers::pi / 180.0;
        pitch_command_ = clamp_to_limits(mechanism_.pitch, t * (2.0 * uniform() - 1.0));
        roll_command_ = clamp_to_limits(mechanism_.roll, t * (2.0 * uniform() - 1.0));
      }
      if (!config_.start_stop_margin || keeps_clear_of_holes(*model_, config_, start, start_velocity_, roll_command_,
                                                             pitch_command_, *config_.start_stop_margin)) {
        break;
      }
      if (attempt == 9999) {
        throw Error("task: found no random start in area " + std::to_string(config_.area) + " that braking keeps " +
                    detail::number_text(*config_.start_stop_margin) +
                    " m clear of the holes' rims after 10000 tries (start_stop_margin)");
      }
    }
  } else if (config_.start) {
    start = *config_.start;
  } else if (config_.area < 0) {
    start = maze_.start();
  } else {
    start = centre();
  }
  sim_->reset({start, start_velocity_}, roll_command_, pitch_command_);
  if (stretch_) along_ = path_.nearest(start, stretch_->first, stretch_->second);
  pending_.clear();
  TaskState s = true_state();
  if (real.observation_noise > 0.0) {
    for (double& v : s) v += real.observation_noise * gaussian();
  }
  observe_path_inputs();
  return s;
}

TaskStep LearningTask::step(int action) {
  if (action < 0 || action > 3) throw Error("task: action must be 0 to 3, got " + std::to_string(action));
  pending_.push_back(action);
  if (static_cast<int>(pending_.size()) > config_.realism.action_delay) {
    const auto& offsets = actions[static_cast<std::size_t>(pending_.front())];
    pending_.pop_front();
    const double step = config_.action_step_deg * std::numbers::pi / 180.0;
    pitch_command_ = clamp_to_limits(mechanism_.pitch, pitch_command_ + offsets.pitch * step);
    roll_command_ = clamp_to_limits(mechanism_.roll, roll_command_ + offsets.roll * step);
    sim_->command(roll_command_, pitch_command_);
  }
  TaskStep out;
  Event event = Event::none;
  bool left_area = false, at_subgoal = false;
  double step_progress = 0.0;  // metres along the stretch of path this action
  // the whole field (two holes) has neither a subgoal nor an area edge to watch between physics steps
  const bool watch_area = subgoal_.has_value() || config_.area >= 0;
  // the action's time steps, in solver steps of one or more of them (the adaptive scheme), ending exactly on time
  const std::uint64_t action_end = sim_->state().steps + static_cast<std::uint64_t>(substeps_);
  while (sim_->state().steps < action_end) {
    event = sim_->step_at_most(action_end - sim_->state().steps);
    if (event != Event::none) break;
    if (!watch_area) continue;
    const BallOnBoard b = sim_->ball();
    const Vec2 p(b.position.x(), b.position.y());
    // on a stretch of path, the ball's nearest point of it, followed within a window so that it cannot jump across
    // a wall; coming to the stretch's end (crossing the line through the subgoal across the path) reaches it
    const double was = along_;
    if (stretch_) {
      along_ = path_.nearest(p, std::max(stretch_->first, along_ - path_window),
                             std::min(stretch_->second, along_ + path_window));
      step_progress += along_ - was;
    }
    if (subgoal_ && reaches_subgoal(config_, *sim_, *subgoal_, stretch_ && along_ >= stretch_->second)) {
      at_subgoal = true;
      break;
    }
    const double m = config_.leave_margin;
    if (config_.area >= 0 &&
        (p.x() < lo_.x() - m || p.y() < lo_.y() - m || p.x() > hi_.x() + m || p.y() > hi_.y() + m) &&
        !(config_.wall_hold > 0.0 && area_holds(maze_, maze_.areas()[static_cast<std::size_t>(config_.area)], p,
                                                physics_.ball_radius, m, config_.wall_hold))) {
      left_area = true;
      break;
    }
  }
  switch (event) {
    case Event::hole: out.end = TaskEnd::hole; break;
    case Event::goal: out.end = TaskEnd::subgoal; break;
    case Event::left_board: out.end = TaskEnd::left_board; break;
    case Event::unstable: out.end = TaskEnd::unstable; break;
    case Event::none: out.end = at_subgoal ? TaskEnd::subgoal : left_area ? TaskEnd::left_area : TaskEnd::none; break;
  }
  out.hole = sim_->state().hole;
  switch (out.end) {
    case TaskEnd::hole: out.reward = config_.rewards.hole; break;
    case TaskEnd::subgoal: out.reward = config_.rewards.subgoal; break;
    case TaskEnd::left_area: out.reward = config_.rewards.left_area; break;
    default: out.reward = config_.rewards.step; break;
  }
  if (stretch_ && config_.rewards.progress != 0.0) {
    const double length = stretch_->second - stretch_->first;
    if (length > 0.0) {
      out.progress_reward = config_.rewards.progress * step_progress / length;
      out.reward += *out.progress_reward;
    }
  }
  out.state = true_state();
  if (config_.realism.observation_noise > 0.0) {
    for (double& v : out.state) v += config_.realism.observation_noise * gaussian();
  }
  observe_path_inputs();
  return out;
}

TaskStart LearningTask::handover_state() const {
  const BallOnBoard b = sim_->ball();
  return {Vec2(b.position.x(), b.position.y()), Vec2(b.velocity.x(), b.velocity.y()), roll_command_, pitch_command_};
}

TaskStep LearningTask::refuse_handover(TaskStep reached) const {
  if (reached.end != TaskEnd::subgoal) throw Error("task: only a step that reached the subgoal can be refused");
  reached.end = TaskEnd::handover_lost;
  reached.reward = config_.rewards.hole;
  if (reached.progress_reward) reached.reward += *reached.progress_reward;
  return reached;
}

}  // namespace brio
