#include "qcon/tabular.hpp"

#include "qcon/error.hpp"

#include <cmath>
#include <string>

namespace qcon {

FiniteMdp::FiniteMdp(int states, int actions) : states_(states), actions_(actions) {
  if (states < 1 || actions < 1 || states > 1000000 || actions > 1000) throw Error("finite MDP: bad sizes");
  outcomes_.resize(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions));
}

void FiniteMdp::set(int state, int action, std::vector<MdpOutcome> outcomes) {
  if (state < 0 || state >= states_ || action < 0 || action >= actions_) throw Error("finite MDP: no such pair");
  double total = 0.0;
  for (const MdpOutcome& o : outcomes) {
    if (o.next_state < 0 || o.next_state >= states_) throw Error("finite MDP: outcome leads to no state");
    if (!(o.probability >= 0.0) || !std::isfinite(o.reward)) throw Error("finite MDP: bad probability or reward");
    total += o.probability;
  }
  if (std::abs(total - 1.0) > 1e-9) {
    throw Error("finite MDP: outcomes of state " + std::to_string(state) + " action " + std::to_string(action) +
                " sum to " + std::to_string(total));
  }
  outcomes_[static_cast<std::size_t>(state * actions_ + action)] = std::move(outcomes);
}

const std::vector<MdpOutcome>& FiniteMdp::outcomes(int state, int action) const {
  if (state < 0 || state >= states_ || action < 0 || action >= actions_) throw Error("finite MDP: no such pair");
  return outcomes_[static_cast<std::size_t>(state * actions_ + action)];
}

const MdpOutcome& FiniteMdp::sample(int state, int action, Rng& rng) const {
  const auto& list = outcomes(state, action);
  if (list.empty()) throw Error("finite MDP: pair has no outcomes");
  const double u = rng.uniform();
  double cumulative = 0.0;
  for (const MdpOutcome& o : list) {
    cumulative += o.probability;
    if (u < cumulative) return o;
  }
  return list.back();
}

Eigen::MatrixXd q_from_values(const FiniteMdp& mdp, const Eigen::VectorXd& values, double discount) {
  Eigen::MatrixXd q(mdp.states(), mdp.actions());
  for (int s = 0; s < mdp.states(); ++s) {
    for (int a = 0; a < mdp.actions(); ++a) {
      double sum = 0.0;
      for (const MdpOutcome& o : mdp.outcomes(s, a)) {
        sum += o.probability * (o.reward + (o.terminal ? 0.0 : discount * values[o.next_state]));
      }
      q(s, a) = sum;
    }
  }
  return q;
}

Eigen::VectorXd value_iteration(const FiniteMdp& mdp, double discount, double tolerance, int max_iterations) {
  if (!(discount >= 0.0 && discount < 1.0)) throw Error("value iteration: discount must be in [0, 1)");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(mdp.states());
  for (int i = 0; i < max_iterations; ++i) {
    const Eigen::VectorXd next = q_from_values(mdp, v, discount).rowwise().maxCoeff();
    const double change = (next - v).cwiseAbs().maxCoeff();
    v = next;
    if (change < tolerance) return v;
  }
  throw Error("value iteration: did not converge in " + std::to_string(max_iterations) + " iterations");
}

TabularQ::TabularQ(int states, int actions, double learning_rate, double discount)
    : q_(Eigen::MatrixXd::Zero(states, actions)), alpha_(learning_rate), gamma_(discount) {
  if (!(learning_rate > 0.0 && learning_rate <= 1.0)) throw Error("tabular Q: learning rate must be in (0, 1]");
  if (!(discount >= 0.0 && discount <= 1.0)) throw Error("tabular Q: discount must be in [0, 1]");
}

double TabularQ::update(int state, int action, double reward, int next_state, bool terminal) {
  const double target = reward + (terminal ? 0.0 : gamma_ * q_.row(next_state).maxCoeff());
  const double td = target - q_(state, action);
  q_(state, action) += alpha_ * td;
  return td;
}

}  // namespace qcon
