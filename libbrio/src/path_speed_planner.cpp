#include "brio/path_speed_planner.hpp"

#include "brio/error.hpp"
#include "brio/learning_task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace brio {

void PathSpeedPlannerConfig::validate() const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(braking, 0.01, 1.0)) throw Error("planner: braking must be in [0.01, 1] of the rolling law's most");
  if (!in(corner_speed, 0.0, 2.0)) throw Error("planner: corner_speed must be in [0, 2] m/s");
  if (!in(top_speed, 0.001, 5.0) || top_speed < corner_speed) {
    throw Error("planner: top_speed must be in [0.001, 5] m/s and at least corner_speed");
  }
  if (!in(lead, 0.0, 0.2)) throw Error("planner: lead must be in [0, 0.2] m");
  if (!in(gain, 0.1, 1000.0)) throw Error("planner: gain must be in [0.1, 1000] 1/s");
  if (!in(tilt_limit_deg, 0.0, 45.0))
    throw Error("planner: tilt_limit_deg must be in [0, 45] deg (0: the mechanism's)");
  if (!in(corner_angle_deg, 0.0, 180.0)) throw Error("planner: corner_angle_deg must be in [0, 180] deg");
  if (!in(reaction, 0.0, 10.0)) throw Error("planner: reaction must be in [0, 10] swings of the tilt");
}

double planner_tilt_limit(const BoardMechanism& m, const PathSpeedPlannerConfig& config) {
  const double joint = std::min({m.pitch.upper, -m.pitch.lower, m.roll.upper, -m.roll.lower});
  return config.tilt_limit_deg > 0.0 ? std::min(joint, config.tilt_limit_deg * (std::numbers::pi / 180.0)) : joint;
}

PathSpeedProfile::PathSpeedProfile(MazePath path, const BoardMechanism& mechanism, double gravity, double swing_rate,
                                   const PathSpeedPlannerConfig& config)
    : config_(config), path_(std::move(path)), gravity_(gravity) {
  config_.validate();
  if (!(std::isfinite(swing_rate) && swing_rate > 0.0)) throw Error("planner: the tilt's turn rate must be positive");
  if (!(path_.length() > 0.0)) throw Error("planner: the maze has no marked path to follow");
  tilt_limit_ = planner_tilt_limit(mechanism, config_);
  deceleration_ = config_.braking * 5.0 / 7.0 * gravity_ * std::sin(tilt_limit_);
  swing_s_ = 2.0 * tilt_limit_ / swing_rate;
  const auto& p = path_.points();
  const double turn = std::cos(config_.corner_angle_deg * (std::numbers::pi / 180.0));
  double s = 0.0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    s += (p[k] - p[k - 1]).norm();
    const Vec2 a = p[k] - p[k - 1], b = p[k + 1] - p[k];
    if (a.norm() > 0.0 && b.norm() > 0.0 && a.normalized().dot(b.normalized()) < turn) corners_.push_back(s);
  }
  corners_.push_back(path_.length());
}

double PathSpeedProfile::speed_at(double s) const {
  const auto next = std::lower_bound(corners_.begin(), corners_.end(), s);
  const double to_corner = next == corners_.end() ? 0.0 : std::max(0.0, *next - s);
  const double v = config_.corner_speed;
  // never below v, which needs no braking
  return std::min(config_.top_speed, std::max(v, braking_speed(to_corner, v)));
}

double PathSpeedProfile::braking_speed(double distance, double end_speed) const {
  // the speed u that brakes to end_speed within distance after rolling on for the reaction time,
  // u t + (u^2 - v^2) / 2a = distance
  const double ta = deceleration_ * config_.reaction * swing_s_;
  return -ta + std::sqrt(ta * ta + end_speed * end_speed + 2.0 * deceleration_ * distance);
}

std::array<double, 2> PathSpeedProfile::wanted_tilt(const Vec2& p, const Vec2& v, double s, double speed) const {
  // towards the path point lead ahead, at the profile's speed
  Vec2 towards = path_.point_at(s + config_.lead) - p;
  const double n = towards.norm();
  towards = n > 1e-6 ? Vec2(towards / n) : path_.tangent_at(s);
  const Vec2 wanted = config_.gain * (speed * towards - v);
  // the tilt that rolls the ball at that acceleration (positive pitch towards +x, positive roll towards -y)
  const double k = 5.0 / 7.0 * gravity_;
  return {std::clamp(std::asin(std::clamp(wanted.x() / k, -1.0, 1.0)), -tilt_limit_, tilt_limit_),
          std::clamp(-std::asin(std::clamp(wanted.y() / k, -1.0, 1.0)), -tilt_limit_, tilt_limit_)};
}

namespace {

// the commands' fastest turn of the tilt (rad/s): the servo's rate, or one discrete step per control period
double board_swing_rate(const BoardTask& task) {
  const BoardMechanism& m = task.model()->mechanism();
  return task.config().actions == BoardActions::discrete
             ? task.config().action_step_deg * (std::numbers::pi / 180.0) / task.config().control_period
             : std::min(m.pitch.max_velocity, m.roll.max_velocity);
}

}  // namespace

PathSpeedPlanner::PathSpeedPlanner(const BoardTask& task, const PathSpeedPlannerConfig& config)
    : profile_(task.path(), task.model()->mechanism(), task.model()->physics().gravity, board_swing_rate(task),
               config) {}

std::array<double, 2> PathSpeedPlanner::wanted_tilt(const BoardTask& task) const {
  const BallOnBoard b = task.simulation().ball();
  const Vec2 p(b.position.x(), b.position.y()), v(b.velocity.x(), b.velocity.y());
  const double s = task.along();
  return profile_.wanted_tilt(p, v, s, profile_.speed_at(s));
}

std::array<double, 2> PathSpeedPlanner::act(const BoardTask& task) const {
  if (task.config().actions != BoardActions::rate)
    throw Error("planner: act needs a task of rate commands, not discrete actions");
  const auto [pitch, roll] = wanted_tilt(task);
  // rate commands that bring each joint's command there within one control period, as far as its servo allows
  const SimState& now = task.simulation().state();
  const BoardMechanism& m = task.model()->mechanism();
  const double dt = task.config().control_period;
  return {std::clamp((pitch - now.pitch_command) / (m.pitch.max_velocity * dt), -1.0, 1.0),
          std::clamp((roll - now.roll_command) / (m.roll.max_velocity * dt), -1.0, 1.0)};
}

int PathSpeedPlanner::act_discrete(const BoardTask& task) const {
  if (task.config().actions != BoardActions::discrete) {
    throw Error("planner: act_discrete needs a task of discrete actions");
  }
  const auto [pitch, roll] = wanted_tilt(task);
  const SimState& now = task.simulation().state();
  // the thesis's action that turns each motor towards its wanted tilt
  return LearningTask::action_towards(roll >= now.roll_command ? 1 : -1, pitch >= now.pitch_command ? 1 : -1);
}

BoardStep PathSpeedPlanner::step(BoardTask& task) const {
  if (task.config().actions == BoardActions::discrete) return task.step(act_discrete(task));
  const auto u = act(task);
  return task.step(u[0], u[1]);
}

int follow_speed_profile(const LearningTask& task, const PathSpeedProfile& profile) {
  const BallOnBoard b = task.simulation().ball();
  const Vec2 p(b.position.x(), b.position.y()), v(b.velocity.x(), b.velocity.y());
  const MazePath& path = profile.path();
  const auto& stretch = task.stretch();
  constexpr double margin = 0.05;
  const double s = stretch ? path.nearest(p, std::max(0.0, stretch->first - margin),
                                          std::min(path.length(), stretch->second + margin))
                           : path.nearest(p);
  double speed = profile.speed_at(s);
  // a hand-over that needs a slow ball: brake by the same law to that speed at the stretch's end
  const double handover = task.config().handover_speed;
  if (stretch && std::isfinite(handover)) {
    speed = std::min(speed, std::max(handover, profile.braking_speed(std::max(0.0, stretch->second - s), handover)));
  }
  const auto [pitch, roll] = profile.wanted_tilt(p, v, s, speed);
  const SimState& now = task.simulation().state();
  return LearningTask::action_towards(roll >= now.roll_command ? 1 : -1, pitch >= now.pitch_command ? 1 : -1);
}

PathTimeFloors path_time_floors(const std::vector<Vec2>& path, double gravity, double tilt) {
  const double a = 5.0 / 7.0 * gravity * std::sin(tilt);
  if (!(a > 0.0)) {
    const double inf = std::numeric_limits<double>::infinity();
    return {inf, inf, inf};
  }
  PathTimeFloors f;
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double l = (path[k] - path[k - 1]).norm();
    length += l;
    f.stop_at_corners += 2.0 * std::sqrt(l / a);
    f.wall_at_corners += std::sqrt(2.0 * l / a);
  }
  f.straight = 2.0 * std::sqrt(length / a);
  return f;
}

}  // namespace brio
