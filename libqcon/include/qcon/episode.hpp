#pragma once
/// @file episode.hpp  One episode on an Environment, step by step: the single loop behind greedy evaluation,
/// baselines and viewers.

#include <qcon/environment.hpp>
#include <qcon/learner.hpp>

#include <functional>

namespace qcon {

/// A finished trial (learning or evaluation).
struct TrialInfo {
  long long trial = 0;        ///< 0-based trial number (for evaluation plays: the play's index)
  int steps = 0;              ///< steps taken
  double total_reward = 0.0;  ///< sum of rewards
  bool terminal = false;      ///< ended by the environment (else cut off at max_steps)
  int reason = 0;             ///< the environment's terminal reason (0 when cut off)
  double temperature = 0.0;   ///< exploration temperature of the trial (learning trials)
};

/// An episode of at most max_steps: begin() resets the environment, step() applies one action; it ends at a
/// terminal state or when max_steps actions were taken (cut off).
class Episode {
public:
  /// Plays on env (which must outlive the episode); max_steps >= 1.
  Episode(Environment& env, int max_steps);
  /// Starts an episode from a start drawn from starts and returns its first state.
  const Eigen::VectorXd& begin(Rng& starts);
  /// Applies action; returns the step's outcome. Throws qcon::Error once the episode has ended.
  const StepResult& step(int action);
  /// True until the episode has ended.
  bool running() const noexcept { return running_; }
  /// The current state (the last step's next state).
  const Eigen::VectorXd& state() const noexcept { return state_; }
  /// The episode so far: steps, reward, how it ended.
  const TrialInfo& info() const noexcept { return info_; }
  /// Steps allowed before the episode is cut off.
  int max_steps() const noexcept { return max_steps_; }

private:
  Environment& env_;
  int max_steps_;
  bool running_ = false;
  Eigen::VectorXd state_;
  StepResult last_;
  TrialInfo info_;
};

/// Plays one episode of at most max_steps choosing actions with policy(state); the start is drawn from starts.
TrialInfo play(Environment& env, const std::function<int(const Eigen::VectorXd&)>& policy, int max_steps, Rng& starts);

/// Plays one greedy episode of at most max_steps from a start drawn from starts; the learner is not changed.
TrialInfo play_greedy(Environment& env, Learner& learner, int max_steps, Rng& starts);

}  // namespace qcon
