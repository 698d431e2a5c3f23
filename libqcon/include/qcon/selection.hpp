#pragma once
/// @file selection.hpp  Choosing an action from Q values: Boltzmann (the thesis), greedy, epsilon-greedy, and the
/// run lengths of persistent epsilon-greedy.

#include <qcon/random.hpp>

#include <Eigen/Core>
#include <optional>
#include <string_view>

namespace qcon {

/// How an agent explores while it learns (evaluation is always greedy).
enum class Exploration {
  boltzmann,           ///< P(a) = exp(Q(a)/T) / sum_b exp(Q(b)/T) with the scheduled temperature T (the thesis)
  epsilon_greedy,      ///< a uniformly random action with probability epsilon, else the greedy one
  epsilon_annealed,    ///< epsilon-greedy with epsilon = the schedule's value for the trial (start and end <= 1)
  greedy,              ///< always the greedy action (no exploration)
  boltzmann_relative,  ///< Boltzmann at the temperature T * (max Q - min Q) of the state: the scheduled T sets how
                       ///< much the spread of this state's Q values counts, whatever their scale
  epsilon_persistent   ///< temporally extended epsilon-greedy (Dabney et al. 2021): with probability epsilon a
                       ///< uniformly random action, repeated for a run of n actions drawn by draw_run_length
};

/// The file and CLI name: "boltzmann", "epsilon-greedy", "epsilon-annealed", "greedy", "boltzmann-relative",
/// "epsilon-persistent".
std::string_view to_string(Exploration e) noexcept;
/// The exploration named name, or nullopt.
std::optional<Exploration> exploration_from_string(std::string_view name) noexcept;

/// Boltzmann probabilities of q at temperature T > 0 into probabilities (same size), computed as
/// exp((Q - max Q)/T) so that a tiny T gives the greedy distribution instead of overflow.
void boltzmann_probabilities(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature,
                             Eigen::Ref<Eigen::VectorXd> probabilities);

/// Draws an action from the Boltzmann distribution of q at temperature T (one uniform draw).
int select_boltzmann(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature, Rng& rng);

/// Draws from the Boltzmann distribution of q at temperature T * (max q - min q); uniform when all q are equal.
int select_boltzmann_relative(const Eigen::Ref<const Eigen::VectorXd>& q, double temperature, Rng& rng);
/// The action of highest Q; ties go to the lowest index.
int select_greedy(const Eigen::Ref<const Eigen::VectorXd>& q);

/// With probability epsilon a uniformly random action, else the greedy one.
int select_epsilon_greedy(const Eigen::Ref<const Eigen::VectorXd>& q, double epsilon, Rng& rng);

/// A run length n in 1..longest (actions) with P(n) proportional to 1/n^2 (a zeta distribution of exponent 2, cut
/// off at longest >= 1; one uniform draw): mostly short runs, now and then a long one.
int draw_run_length(int longest, Rng& rng);

}  // namespace qcon
