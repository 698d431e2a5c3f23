#pragma once
/// @file learner.hpp  What a trainer needs of an agent: act, learn from a transition, end a trial.

#include <qcon/random.hpp>
#include <qcon/transition.hpp>

#include <Eigen/Core>

namespace qcon {

/// A learning agent over a continuous state and a discrete action set (a QconAgent or a Committee).
class Learner {
public:
  virtual ~Learner() = default;
  /// Length of the state vectors it takes.
  virtual int state_size() const = 0;
  /// Number of discrete actions.
  virtual int action_count() const = 0;
  /// The exploring action for state while learning (e.g. Boltzmann at the current temperature).
  virtual int explore(const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) = 0;
  /// The greedy action for state (evaluation and play).
  virtual int greedy(const Eigen::Ref<const Eigen::VectorXd>& state) = 0;
  /// Learns from one transition; returns the TD error (target - Q(s, a) before the update).
  virtual double learn(const Transition& transition) = 0;
  /// Ends a trial: advances the temperature schedule and replays lessons when replay is on.
  virtual void end_trial() = 0;
  /// The exploration temperature of the current trial (for Boltzmann; reported by the trainer).
  virtual double temperature() const = 0;
};

}  // namespace qcon
