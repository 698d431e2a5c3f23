#pragma once
/// @file committee.hpp  A committee of agents, each owning a region of the state space, and the selector that
/// hands control to the agent whose region holds the current state.

#include <qcon/learner.hpp>
#include <qcon/qcon_agent.hpp>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace qcon {

/// The form of a region.
enum class RegionKind {
  box,     ///< lo[i] <= state[dims[i]] <= hi[i] for every chosen dimension
  polygon  ///< the point (state[dims[0]], state[dims[1]]) lies in a convex polygon (edges included)
};

/// A region of the state space over chosen dimensions, with a priority where regions overlap.
struct Region {
  std::string name;                       ///< one word, for files and logs
  RegionKind kind = RegionKind::box;      ///< box or convex polygon
  std::vector<int> dims;                  ///< state indices the region looks at (polygon: exactly two)
  Eigen::VectorXd lo;                     ///< box: lower bounds, one per dim
  Eigen::VectorXd hi;                     ///< box: upper bounds, one per dim
  std::vector<Eigen::Vector2d> vertices;  ///< polygon: at least three vertices in order (either orientation)
  int priority = 0;                       ///< where regions overlap the highest priority wins (ties: lowest index)
  /// The origin of the owning agent's own frame: it sees the state less this (one value per state input), empty
  /// when it sees the state unchanged.
  Eigen::VectorXd origin;

  /// Throws qcon::Error naming the region and what is wrong (dims outside state_size, lo > hi, not convex...).
  void validate(int state_size) const;
  /// True when the state lies in the region.
  bool contains(const Eigen::Ref<const Eigen::VectorXd>& state) const;
};

/// Agents with one region each and a fallback agent for states no region holds; it learns and acts through the
/// agent selected for the transition's first state.
class Committee : public Learner {
public:
  /// agents[i] owns regions[i]; fallback is an agent index or -1 for none. Throws qcon::Error when the agents do
  /// not share state size and action count, or a region is invalid.
  Committee(std::vector<QconAgent> agents, std::vector<Region> regions, int fallback = -1);

  /// The index of the agent in charge of state, or nullopt when no region holds it and there is no fallback.
  std::optional<int> select(const Eigen::Ref<const Eigen::VectorXd>& state) const;
  /// Selection that hands over along the agents' order: current while its region holds state, else the agent
  /// whose region holds it nearest to current in index (ties: the later one), else select(state).
  std::optional<int> select_from(const Eigen::Ref<const Eigen::VectorXd>& state, int current) const;
  /// The state as agent i sees it, in its own frame (state less its region's origin).
  Eigen::VectorXd local_state(int i, const Eigen::Ref<const Eigen::VectorXd>& state) const;
  /// Agent i's greedy action for state (given in the committee's frame).
  int greedy_by(int i, const Eigen::Ref<const Eigen::VectorXd>& state);
  /// Agent i's Q values for state (given in the committee's frame).
  Eigen::VectorXd q_values_by(int i, const Eigen::Ref<const Eigen::VectorXd>& state);
  /// The agent in charge of state; throws qcon::Error when there is none.
  int active(const Eigen::Ref<const Eigen::VectorXd>& state) const;

  int state_size() const override;
  int action_count() const override;
  int explore(const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) override;
  int greedy(const Eigen::Ref<const Eigen::VectorXd>& state) override;
  /// Trains the agent in charge of transition.state, bootstrapping with its own Q values of the next state.
  double learn(const Transition& transition) override;
  /// Ends the trial for the agents that learnt during it (the others keep their temperature).
  void end_trial() override;
  /// The temperature of the agent that acted last (of agent 0 before any act).
  double temperature() const override;

  /// The agents.
  const std::vector<QconAgent>& agents() const noexcept { return agents_; }
  /// Agent i, for training it alone.
  QconAgent& agent(int i);
  /// The regions, one per agent.
  const std::vector<Region>& regions() const noexcept { return regions_; }
  /// The fallback agent index, -1 when none.
  int fallback() const noexcept { return fallback_; }

private:
  std::vector<QconAgent> agents_;
  std::vector<Region> regions_;
  int fallback_;
  std::vector<bool> learnt_this_trial_;
  int last_ = 0;
};

}  // namespace qcon
