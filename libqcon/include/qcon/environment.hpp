#pragma once
/// @file environment.hpp  The interface any program implements to let the trainer learn on it.

#include <qcon/random.hpp>

#include <Eigen/Core>
#include <string>

namespace qcon {

/// What one environment step returns.
struct StepResult {
  Eigen::VectorXd state;  ///< the next state s'
  double reward = 0.0;    ///< reward of the step
  bool terminal = false;  ///< the trial ended in s' (success, failure...): s' has no future value
  int reason = 0;         ///< why it ended (environment-defined, see Environment::reason_name); 0 while running
};

/// An episodic environment with a continuous state vector and discrete actions.
class Environment {
public:
  virtual ~Environment() = default;
  /// Length of the state vector.
  virtual int state_size() const = 0;
  /// Number of discrete actions.
  virtual int action_count() const = 0;
  /// Starts a trial and returns its first state; every random choice goes through rng.
  virtual Eigen::VectorXd reset(Rng& rng) = 0;
  /// Applies action (0 <= action < action_count()) and returns the outcome.
  virtual StepResult step(int action) = 0;
  /// A short name for a terminal reason code (for logs and CSV); 0 is "none".
  virtual std::string reason_name(int reason) const { return reason == 0 ? "none" : std::to_string(reason); }
};

}  // namespace qcon
