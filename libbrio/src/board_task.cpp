#include "brio/board_task.hpp"

#include "brio/error.hpp"
#include "brio/learning_task.hpp"
#include "number_text.hpp"
#include "splitmix.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace brio {

const char* to_string(BoardObservation observation) noexcept {
  return observation == BoardObservation::thesis ? "thesis" : "cyberrunner";
}

const char* to_string(BoardActions actions) noexcept { return actions == BoardActions::rate ? "rate" : "discrete"; }

std::optional<BoardObservation> board_observation_from_string(const std::string& name) {
  if (name == "thesis") return BoardObservation::thesis;
  if (name == "cyberrunner") return BoardObservation::cyberrunner;
  return std::nullopt;
}

std::optional<BoardActions> board_actions_from_string(const std::string& name) {
  if (name == "discrete") return BoardActions::discrete;
  if (name == "rate") return BoardActions::rate;
  return std::nullopt;
}

const char* to_string(BoardEnd end) noexcept {
  switch (end) {
    case BoardEnd::none: return "none";
    case BoardEnd::goal: return "goal";
    case BoardEnd::hole: return "hole";
    case BoardEnd::left_board: return "left_board";
    case BoardEnd::unstable: return "unstable";
    case BoardEnd::shortcut: return "shortcut";
    case BoardEnd::timeout: return "timeout";
  }
  return "none";
}

void BoardTaskConfig::validate() const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(control_period, 1e-4, 10.0)) throw Error("board task: control_period must be in [0.0001, 10] s");
  if (!in(action_step_deg, 1e-6, 10.0)) throw Error("board task: action_step_deg must be in (0, 10] deg");
  if (!in(path_point_spacing, 1e-4, 1.0)) throw Error("board task: path_point_spacing must be in [0.0001, 1] m");
  if (!in(progress_reward, -1e6, 1e6)) throw Error("board task: progress_reward must be in [-1e6, 1e6] per m");
  if (!in(hole_reward, -1e6, 1e6)) throw Error("board task: hole_reward must be in [-1e6, 1e6]");
  if (!in(goal_reward, -1e6, 1e6)) throw Error("board task: goal_reward must be in [-1e6, 1e6]");
  if (!in(step_reward, -1e6, 1e6)) throw Error("board task: step_reward must be in [-1e6, 1e6]");
  ShortcutRule{shortcut_jump, path_reach, path_back}.validate("board task");
  if (!in(start_noise, 0.0, 0.1)) throw Error("board task: start_noise must be in [0, 0.1] m");
  if (max_steps < 1 || max_steps > 100000000) throw Error("board task: max_steps must be 1 to 100000000");
}

BoardTask::BoardTask(ModelPtr model, const BoardTaskConfig& config)
    : model_(std::move(model)), config_(config), path_(model_ ? model_->maze().path() : std::vector<Vec2>{}) {
  if (!model_) throw Error("board task: no model");
  config_.validate();
  const Maze& maze = model_->maze();
  if (path_.length() <= 0.0 || !maze.goal()) {
    throw Error("board task: maze '" + maze.name() + "' has no marked path and goal to play to");
  }
  const double dt = model_->physics().time_step;
  const double ratio = config_.control_period / dt;
  substeps_ = static_cast<int>(std::llround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6 * ratio) {
    throw Error("board task: control_period " + detail::number_text(config_.control_period) +
                " s is not a whole number of physics steps of " + detail::number_text(dt) + " s; a time step of " +
                detail::number_text(time_step_dividing(config_.control_period, dt)) +
                " s divides it (with_steps_dividing)");
  }
  tracker_.emplace(maze, ShortcutRule{config_.shortcut_jump, config_.path_reach, config_.path_back});
  sim_ = std::make_unique<Simulation>(model_);
}

int BoardTask::observation_size() const noexcept {
  return config_.observation == BoardObservation::thesis ? board_thesis_size : board_cyberrunner_size;
}

std::pair<std::vector<double>, std::vector<double>> BoardTask::observation_bounds() const {
  const Vec2 field = model_->maze().field();
  const double v = model_->physics().max_speed;
  const TiltJoint& pitch = model_->mechanism().pitch;
  const TiltJoint& roll = model_->mechanism().roll;
  constexpr double deg = 180.0 / std::numbers::pi;
  if (config_.observation == BoardObservation::thesis) {
    // the thesis's scale of 10 (metres to decimetres), motors in degrees
    const Vec2 half = (field / 2.0 + Vec2(board_margin, board_margin)) * 10.0;
    return {{-half.x(), -half.y(), -10.0 * v, -10.0 * v, pitch.lower * deg, roll.lower * deg},
            {half.x(), half.y(), 10.0 * v, 10.0 * v, pitch.upper * deg, roll.upper * deg}};
  }
  const double m = board_margin;
  std::vector<double> lo{-m, -m, -v, -v, pitch.lower, roll.lower};
  std::vector<double> hi{field.x() + m, field.y() + m, v, v, pitch.upper, roll.upper};
  for (int k = 0; k < board_path_points; ++k) {
    lo.insert(lo.end(), {-field.x() - 2.0 * m, -field.y() - 2.0 * m});
    hi.insert(hi.end(), {field.x() + 2.0 * m, field.y() + 2.0 * m});
  }
  lo.push_back(0.0);
  hi.push_back(1.0);
  return {lo, hi};
}

// splitmix64: the episode's generator of its start (seeded by reset)
double BoardTask::uniform() { return detail::splitmix_uniform(random_state_); }

void BoardTask::reset(std::uint64_t seed) {
  random_state_ = seed;
  const Maze& maze = model_->maze();
  const double r = model_->physics().ball_radius;
  Vec2 start = maze.start();
  // the maze's start moved by Gaussian noise (Box-Muller), drawn again where the ball would touch a wall or hole
  for (int attempt = 0; attempt < 100 && config_.start_noise > 0.0; ++attempt) {
    const double u = 1.0 - uniform(), w = uniform();
    const double d = std::sqrt(-2.0 * std::log(u)) * config_.start_noise;
    const Vec2 p = maze.start() + d * Vec2(std::cos(2.0 * std::numbers::pi * w), std::sin(2.0 * std::numbers::pi * w));
    bool free = p.x() >= r && p.y() >= r && p.x() <= maze.field().x() - r && p.y() <= maze.field().y() - r;
    for (const Wall& wall : maze.walls()) free = free && distance_to_wall(wall, p) >= r;
    for (const Hole& h : maze.holes()) free = free && (p - h.centre).norm() > h.radius + r;
    if (free) {
      start = p;
      break;
    }
  }
  BallStart ball;
  ball.position = start;
  sim_->reset(ball);
  roll_command_ = pitch_command_ = 0.0;
  tracker_->reset(start);
  steps_ = 0;
  end_ = BoardEnd::none;
}

BoardStep BoardTask::step(int action) {
  if (config_.actions != BoardActions::discrete) {
    throw Error("board task: this task takes rate commands (two values), not a discrete action");
  }
  if (action < 0 || action > 3) throw Error("board task: action must be 0 to 3, got " + std::to_string(action));
  if (ended()) throw Error("board task: the episode has ended; reset before the next step");
  const double step = config_.action_step_deg * std::numbers::pi / 180.0;
  // the thesis's a0 to a3 (Table 4.3), those of the area task
  const ActionOffset& o = LearningTask::actions[static_cast<std::size_t>(action)];
  pitch_command_ = clamp_to_limits(model_->mechanism().pitch, pitch_command_ + o.pitch * step);
  roll_command_ = clamp_to_limits(model_->mechanism().roll, roll_command_ + o.roll * step);
  return advance();
}

BoardStep BoardTask::step(double pitch_rate, double roll_rate) {
  if (config_.actions != BoardActions::rate) {
    throw Error("board task: this task takes a discrete action (0 to 3), not rate commands");
  }
  for (const double a : {pitch_rate, roll_rate}) {
    if (!(a >= -1.0 && a <= 1.0)) {
      throw Error("board task: a rate command must be in [-1, 1], got " + detail::number_text(a));
    }
  }
  if (ended()) throw Error("board task: the episode has ended; reset before the next step");
  // the commands move at the commanded fraction of each servo's rate over the period; the servo follows at its rate
  const TiltJoint& pitch = model_->mechanism().pitch;
  const TiltJoint& roll = model_->mechanism().roll;
  pitch_command_ = clamp_to_limits(pitch, pitch_command_ + pitch_rate * pitch.max_velocity * config_.control_period);
  roll_command_ = clamp_to_limits(roll, roll_command_ + roll_rate * roll.max_velocity * config_.control_period);
  return advance();
}

BoardStep BoardTask::advance() {
  sim_->command(roll_command_, pitch_command_);
  Event event = Event::none;
  const std::uint64_t action_end = sim_->state().steps + static_cast<std::uint64_t>(substeps_);
  while (sim_->state().steps < action_end && event == Event::none) {
    event = sim_->step_at_most(action_end - sim_->state().steps);
  }
  ++steps_;
  BoardStep out;
  const BallOnBoard b = sim_->ball();
  const PathMove move = tracker_->update(Vec2(b.position.x(), b.position.y()), event == Event::goal);
  out.advance = move.advance;
  if (move.shortcut) {
    out.end = BoardEnd::shortcut;
  } else {
    out.reward = config_.progress_reward * out.advance + config_.step_reward;
    switch (event) {
      case Event::hole: out.end = BoardEnd::hole; break;
      case Event::goal: out.end = BoardEnd::goal; break;
      case Event::left_board: out.end = BoardEnd::left_board; break;
      case Event::unstable: out.end = BoardEnd::unstable; break;
      case Event::none: out.end = steps_ >= config_.max_steps ? BoardEnd::timeout : BoardEnd::none; break;
    }
    if (out.end == BoardEnd::hole) out.reward += config_.hole_reward;
    if (out.end == BoardEnd::goal) out.reward += config_.goal_reward;
  }
  out.hole = sim_->state().hole;
  end_ = out.end;
  return out;
}

BoardTaskSnapshot BoardTask::snapshot() const {
  return {sim_->state(), roll_command_, pitch_command_, tracker_->along(), tracker_->best(), steps_, end_};
}

void BoardTask::restore(const BoardTaskSnapshot& snapshot) {
  sim_->set_state(snapshot.simulation);
  roll_command_ = snapshot.roll_command;
  pitch_command_ = snapshot.pitch_command;
  tracker_->restore(snapshot.along, snapshot.best);
  steps_ = snapshot.steps;
  end_ = snapshot.end;
}

void BoardTask::observe(double* out) const {
  const BallOnBoard b = sim_->ball();
  const SimState& s = sim_->state();
  constexpr double deg = 180.0 / std::numbers::pi;
  if (config_.observation == BoardObservation::thesis) {
    const Vec2 c = model_->maze().field() / 2.0;
    const double v[board_thesis_size] = {10.0 * (b.position.x() - c.x()),
                                         10.0 * (b.position.y() - c.y()),
                                         10.0 * b.velocity.x(),
                                         10.0 * b.velocity.y(),
                                         s.pitch * deg,
                                         s.roll * deg};
    std::copy(std::begin(v), std::end(v), out);
    return;
  }
  const double v[6] = {b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), s.pitch, s.roll};
  out = std::copy(std::begin(v), std::end(v), out);
  for (int k = 1; k <= board_path_points; ++k) {
    const Vec2 p = path_.point_at(tracker_->along() + k * config_.path_point_spacing);
    *out++ = p.x() - b.position.x();
    *out++ = p.y() - b.position.y();
  }
  *out = progress();
}

}  // namespace brio
