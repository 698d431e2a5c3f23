#include "qcon/selection.hpp"

#include "qcon/error.hpp"

#include <cmath>

namespace qcon {

std::string_view to_string(Exploration e) noexcept {
  switch (e) {
    case Exploration::boltzmann: return "boltzmann";
    case Exploration::epsilon_greedy: return "epsilon-greedy";
    case Exploration::epsilon_annealed: return "epsilon-annealed";
    case Exploration::greedy: return "greedy";
    case Exploration::boltzmann_relative: return "boltzmann-relative";
    case Exploration::epsilon_persistent: return "epsilon-persistent";
  }
  return "unknown";
}

std::optional<Exploration> exploration_from_string(std::string_view name) noexcept {
  if (name == "boltzmann") return Exploration::boltzmann;
  if (name == "epsilon-greedy") return Exploration::epsilon_greedy;
  if (name == "epsilon-annealed") return Exploration::epsilon_annealed;
  if (name == "greedy") return Exploration::greedy;
  if (name == "boltzmann-relative") return Exploration::boltzmann_relative;
  if (name == "epsilon-persistent") return Exploration::epsilon_persistent;
  return std::nullopt;
}

void boltzmann_probabilities(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature,
                             Eigen::Ref<Eigen::VectorXd> probabilities) {
  if (!(temperature > 0.0) || !std::isfinite(temperature)) throw Error("Boltzmann temperature must be > 0");
  if (q.size() == 0 || probabilities.size() != q.size()) throw Error("Boltzmann: needs one probability per Q value");
  if (!q.allFinite()) throw Error("Boltzmann: Q values must be finite");
  const double top = q.maxCoeff();
  probabilities = ((q.array() - top) / temperature).exp();
  probabilities /= probabilities.sum();  // the sum is at least 1: the best action contributes exp(0)
}

int select_boltzmann(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature, Rng& rng) {
  if (!(temperature > 0.0) || !std::isfinite(temperature)) throw Error("Boltzmann temperature must be > 0");
  if (q.size() == 0 || !q.allFinite()) throw Error("Boltzmann: Q values must be finite and not empty");
  const double top = q.maxCoeff();
  double total = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) total += std::exp((q[i] - top) / temperature);
  const double u = rng.uniform() * total;
  double cumulative = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    cumulative += std::exp((q[i] - top) / temperature);
    if (u < cumulative) return static_cast<int>(i);
  }
  return select_greedy(q);  // u landed on the rounding slack at the very top
}

int select_boltzmann_relative(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature, Rng& rng) {
  if (!(temperature > 0.0) || !std::isfinite(temperature)) throw Error("Boltzmann temperature must be > 0");
  if (q.size() == 0 || !q.allFinite()) throw Error("Boltzmann: Q values must be finite and not empty");
  const double spread = q.maxCoeff() - q.minCoeff();
  if (!(spread > 0.0)) return static_cast<int>(rng.below(static_cast<std::uint64_t>(q.size())));
  return select_boltzmann(q, temperature * spread, rng);
}

int select_greedy(const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() == 0) throw Error("greedy selection: no Q values");
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < q.size(); ++i) {
    if (q[i] > q[best]) best = i;
  }
  return static_cast<int>(best);
}

int select_epsilon_greedy(const Eigen::Ref<const Eigen::VectorXd>& q, double epsilon, Rng& rng) {
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) throw Error("epsilon must be in [0, 1]");
  if (rng.uniform() < epsilon) return static_cast<int>(rng.below(static_cast<std::uint64_t>(q.size())));
  return select_greedy(q);
}

int draw_run_length(int longest, Rng& rng) {
  if (longest < 1) throw Error("run length: the longest run must be >= 1");
  double total = 0.0;
  for (int n = 1; n <= longest; ++n) total += 1.0 / (static_cast<double>(n) * n);
  const double u = rng.uniform() * total;
  double cumulative = 0.0;
  for (int n = 1; n <= longest; ++n) {
    cumulative += 1.0 / (static_cast<double>(n) * n);
    if (u < cumulative) return n;
  }
  return longest;  // u landed on the rounding slack at the very top
}

}  // namespace qcon
