#pragma once
/// @file tabular.hpp  Finite MDPs with tabular value iteration and tabular Q-learning: the reference that the
/// connectionist agents are checked against (thesis chapter 3).

#include <qcon/random.hpp>

#include <Eigen/Core>
#include <vector>

namespace qcon {

/// One possible result of taking an action in a state.
struct MdpOutcome {
  double probability = 1.0;  ///< chance of this outcome (the outcomes of a state-action pair sum to 1)
  int next_state = 0;        ///< state reached
  double reward = 0.0;       ///< reward received
  bool terminal = false;     ///< the trial ends on arrival (the next state has no future value)
};

/// A finite MDP: states x actions, each pair with its outcomes.
class FiniteMdp {
public:
  /// An MDP with the given sizes; every pair starts with no outcomes (set them all before use).
  FiniteMdp(int states, int actions);
  /// Sets the outcomes of (state, action); throws qcon::Error if probabilities do not sum to 1 or indices are bad.
  void set(int state, int action, std::vector<MdpOutcome> outcomes);
  /// The outcomes of (state, action).
  const std::vector<MdpOutcome>& outcomes(int state, int action) const;
  /// Number of states.
  int states() const noexcept { return states_; }
  /// Number of actions.
  int actions() const noexcept { return actions_; }
  /// Draws an outcome of (state, action) with one uniform draw.
  const MdpOutcome& sample(int state, int action, Rng& rng) const;

private:
  int states_, actions_;
  std::vector<std::vector<MdpOutcome>> outcomes_;
};

/// Optimal state values V* by value iteration until the largest change is below tolerance; throws qcon::Error
/// when max_iterations pass first.
Eigen::VectorXd value_iteration(const FiniteMdp& mdp, double discount, double tolerance = 1e-12,
                                int max_iterations = 100000);

/// Q(s, a) = sum over outcomes of p (r + discount V(s')), V(s') = 0 when terminal; states x actions.
Eigen::MatrixXd q_from_values(const FiniteMdp& mdp, const Eigen::VectorXd& values, double discount);

/// Tabular Q-learning: Q(s,a) += alpha (r + discount max Q(s', .) - Q(s,a)), r alone on terminal steps.
class TabularQ {
public:
  /// A zero table of states x actions.
  TabularQ(int states, int actions, double learning_rate, double discount);
  /// One update; returns the TD error before it.
  double update(int state, int action, double reward, int next_state, bool terminal);
  /// The table, states x actions.
  const Eigen::MatrixXd& table() const noexcept { return q_; }

private:
  Eigen::MatrixXd q_;
  double alpha_, gamma_;
};

}  // namespace qcon
