#pragma once
/// @file transition.hpp  One step of experience: state, action, reward, next state, whether it ended the trial.

#include <Eigen/Core>

namespace qcon {

/// An experienced step (s, a, r, s'); terminal means s' ended the trial and has no future value.
struct Transition {
  Eigen::VectorXd state;       ///< s, the state the action was taken in (environment's units)
  int action = 0;              ///< a, index into the action set
  double reward = 0.0;         ///< r received on the step
  Eigen::VectorXd next_state;  ///< s' reached (ignored by the update when terminal)
  bool terminal = false;       ///< true when s' is terminal: the Q target is r alone
};

}  // namespace qcon
