#include "brio/rollout_planner.hpp"

#include "brio/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace brio {
namespace {

// twice the signed area of the triangle a, b, c
double turn(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// true when the segments pq and ab cross (touching ends do not count)
bool crosses(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = turn(a, b, p), d2 = turn(a, b, q), d3 = turn(p, q, a), d4 = turn(p, q, b);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

}  // namespace

void RolloutPlannerConfig::validate() const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(horizon_s, 0.001, 60.0)) throw Error("rollout planner: horizon_s must be in [0.001, 60] s");
  if (!in(tail_s, 0.0, 60.0)) throw Error("rollout planner: tail_s must be in [0, 60] s");
  if (!in(replan_s, 0.0, 60.0)) throw Error("rollout planner: replan_s must be in [0, 60] s");
  if (!in(max_off_path, 0.001, 1.0)) throw Error("rollout planner: max_off_path must be in [0.001, 1] m");
}

std::vector<PathSpeedPlannerConfig> rollout_candidates(const PathSpeedPlannerConfig& base) {
  // base's own lead and tilt, and 0.05 m and the mechanism's whole tilt (0) where those differ
  std::vector<double> leads{base.lead}, tilts{base.tilt_limit_deg};
  if (base.lead != 0.05) leads.push_back(0.05);
  if (base.tilt_limit_deg != 0.0) tilts.push_back(0.0);
  std::vector<PathSpeedPlannerConfig> out{base};
  for (double corner : {0.1, 0.15, 0.2, 0.3, 0.45}) {
    if (corner > base.top_speed) continue;
    for (double lead : leads) {
      for (double tilt : tilts) {
        PathSpeedPlannerConfig c = base;
        c.corner_speed = corner;
        c.lead = lead;
        c.tilt_limit_deg = tilt;
        out.push_back(c);
      }
    }
  }
  return out;
}

RolloutPlanner::RolloutPlanner(const BoardTask& task, const PathSpeedPlannerConfig& base,
                               const std::vector<PathSpeedPlannerConfig>& candidates,
                               const RolloutPlannerConfig& config)
    : config_(config) {
  config_.validate();
  if (candidates.empty()) throw Error("rollout planner: needs at least one candidate setting");
  planners_.emplace_back(task, base);
  for (const PathSpeedPlannerConfig& c : candidates) planners_.emplace_back(task, c);
  const double dt = task.config().control_period;
  auto steps = [dt](double s) { return static_cast<int>(std::lround(s / dt)); };
  horizon_steps_ = std::max(1, steps(config_.horizon_s));
  tail_steps_ = std::max(0, steps(config_.tail_s));
  replan_steps_ = std::max(1, steps(config_.replan_s));
}

std::pair<int, bool> RolloutPlanner::play_ahead(const PathSpeedPlanner& p, BoardTask& task, int steps) const {
  const double most = config_.max_off_path * config_.max_off_path;
  for (int k = 0; k < steps; ++k) {
    if (task.ended()) return {k, task.end() == BoardEnd::goal};
    p.step(task);
    // off the route: far from its path point, or a wall between the two (a corridor beside the path's)
    const auto b = task.simulation().ball().position;
    const Vec2 ball(b.x(), b.y()), on_path = task.path().point_at(task.along());
    if ((ball - on_path).squaredNorm() > most) return {k + 1, false};
    for (const Wall& w : task.model()->maze().walls()) {
      if (crosses(ball, on_path, w.a, w.b)) return {k + 1, false};
    }
  }
  return {steps, !task.ended() || task.end() == BoardEnd::goal};
}

void RolloutPlanner::choose(BoardTask& task) {
  const BoardTaskSnapshot now = task.snapshot();
  const std::size_t n = planners_.size() - 1;  // candidates; planners_[0] is base, for the tail
  // how far each candidate's ball gets within the horizon: the goal reached sooner beats any arc length; a ball lost
  // scores how long it lasted, below any survivor
  struct Ahead {
    double score = 0.0;
    bool lost = false;
    BoardTaskSnapshot end;
  };
  std::vector<Ahead> ahead(n);
  const double length = task.path().length();
  for (std::size_t i = 0; i < n; ++i) {
    task.restore(now);
    const auto [k, on_course] = play_ahead(planners_[i + 1], task, horizon_steps_);
    rollout_steps_ += k;
    Ahead& a = ahead[i];
    if (task.end() == BoardEnd::goal) {
      a.score = 2.0 * length + static_cast<double>(horizon_steps_ - k);
    } else if (!on_course) {
      a.lost = true;
      a.score = -static_cast<double>(horizon_steps_ - k);
    } else {
      a.score = task.along();
      a.end = task.snapshot();
    }
  }
  // the best first; the first whose ball also survives the base's tail wins, ties to the earlier candidate
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ahead[a].score > ahead[b].score; });
  int pick = -1;
  for (std::size_t i : order) {
    if (ahead[i].lost) continue;
    if (ahead[i].score < 2.0 * length && tail_steps_ > 0) {
      task.restore(ahead[i].end);
      const auto [k, on_course] = play_ahead(planners_[0], task, tail_steps_);
      rollout_steps_ += k;
      if (!on_course) continue;
    }
    pick = static_cast<int>(i);
    break;
  }
  if (pick < 0) {
    ++unsafe_choices_;
    pick = static_cast<int>(order.front());
  }
  task.restore(now);
  chosen_ = pick;
  chosen_at_ = task.steps();
}

bool RolloutPlanner::due(const BoardTask& task) const {
  // an episode's first step, a task of another episode, or a replan period since the last choice
  return chosen_at_ < 0 || task.steps() == 0 || task.steps() < chosen_at_ || task.steps() - chosen_at_ >= replan_steps_;
}

std::array<double, 2> RolloutPlanner::act(BoardTask& task) {
  if (task.config().actions != BoardActions::rate)
    throw Error("rollout planner: act needs a task of rate commands, not discrete actions");
  if (due(task)) choose(task);
  return planners_[static_cast<std::size_t>(chosen_) + 1].act(task);
}

int RolloutPlanner::act_discrete(BoardTask& task) {
  if (task.config().actions != BoardActions::discrete)
    throw Error("rollout planner: act_discrete needs a task of discrete actions");
  if (due(task)) choose(task);
  return planners_[static_cast<std::size_t>(chosen_) + 1].act_discrete(task);
}

BoardStep RolloutPlanner::step(BoardTask& task) {
  if (task.config().actions == BoardActions::discrete) return task.step(act_discrete(task));
  const auto u = act(task);
  return task.step(u[0], u[1]);
}

}  // namespace brio
