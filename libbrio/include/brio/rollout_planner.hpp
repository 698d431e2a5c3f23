#pragma once
/// @file rollout_planner.hpp  Model-predictive play of a whole board by rollouts: every replan period, each of a set
/// of path-speed planner settings is played ahead on the model from the task's exact state (BoardTask::snapshot and
/// restore), and the one whose ball gets farthest along the path within the horizon, and still survives a tail of
/// the safe base setting after it, is followed until the next choice.

#include <brio/board_task.hpp>
#include <brio/path_speed_planner.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace brio {

/// How the rollout planner looks ahead.
struct RolloutPlannerConfig {
  double horizon_s = 0.8;  ///< each candidate setting is played this long ahead of now (s)
  double tail_s = 1.0;     ///< then the base setting this long; a ball lost in either is a refused candidate (s)
  double replan_s = 0.05;  ///< a new choice is made this often (s; rounded to whole control periods, at least one)
  /// a rollout whose ball is ever farther than this from its own path point (m), or has a wall's centreline between
  /// the two, has left the marked route (a corridor beside it that the path tracker still follows) and counts as lost
  double max_off_path = 0.03;
  /// Throws brio::Error naming the first invalid field.
  void validate() const;
};

/// The settings the rollout planner chooses among by default: base itself first, then base taking corners at
/// 0.1, 0.15, 0.2, 0.3 and 0.45 m/s (never above its top speed), each with base's lead and with a lead of 0.05 m,
/// each with base's tilt and with the mechanism's whole tilt (once where base's is already that).
std::vector<PathSpeedPlannerConfig> rollout_candidates(const PathSpeedPlannerConfig& base);

/// Plays a BoardTask by choosing among path-speed planner settings with exact rollouts on its own model.
class RolloutPlanner {
public:
  /// base is the safe setting the tail plays (the first candidate); throws brio::Error on a bad config or candidate,
  /// or an empty candidate list.
  RolloutPlanner(const BoardTask& task, const PathSpeedPlannerConfig& base,
                 const std::vector<PathSpeedPlannerConfig>& candidates, const RolloutPlannerConfig& config);
  /// The rate commands (pitch, roll; each in [-1, 1]) for task's state now; on a replan step it first plays the
  /// candidates ahead and returns task to the state it was in, bit for bit; throws on a discrete task.
  std::array<double, 2> act(BoardTask& task);
  /// The discrete action (0 to 3) for task's state now, chosen as act chooses; throws on a rate task.
  int act_discrete(BoardTask& task);
  /// One control step of task by the planner: act's rate commands or act_discrete's action, as task acts.
  BoardStep step(BoardTask& task);
  /// The candidate followed now (an index into the candidate list; 0 is base).
  int chosen() const noexcept { return chosen_; }
  /// Control steps played in rollouts since construction (the planner's cost).
  std::int64_t rollout_steps() const noexcept { return rollout_steps_; }
  /// Times a choice found no candidate whose ball survived horizon and tail (it then took the longest survivor).
  int unsafe_choices() const noexcept { return unsafe_choices_; }

private:
  // plays the candidates ahead from task's state and sets chosen_
  void choose(BoardTask& task);
  // true when a choice is due at task's step now
  bool due(const BoardTask& task) const;
  // plays up to steps control steps of task by p, stopping where the episode ends or the ball leaves the route;
  // returns the steps played and whether the ball is still on course (not ended other than at the goal)
  std::pair<int, bool> play_ahead(const PathSpeedPlanner& p, BoardTask& task, int steps) const;

  RolloutPlannerConfig config_;
  std::vector<PathSpeedPlanner> planners_;  // base, then the candidates
  int horizon_steps_ = 1, tail_steps_ = 0, replan_steps_ = 1;
  int chosen_ = 0;
  int chosen_at_ = -1;  // task step at which chosen_ was chosen; -1 before the first choice
  std::int64_t rollout_steps_ = 0;
  int unsafe_choices_ = 0;
};

}  // namespace brio
