#include "qcon/committee.hpp"

#include "qcon/error.hpp"

#include <cmath>

namespace qcon {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

void Region::validate(int state_size) const {
  const std::string where = "region '" + name + "'";
  if (name.empty() || name.find_first_of(" \t\n") != std::string::npos) {
    throw Error("region name must be one word, got '" + name + "'");
  }
  if (dims.empty()) throw Error(where + ": needs at least one state dimension");
  for (int d : dims) {
    if (d < 0 || d >= state_size) {
      throw Error(where + ": dimension " + std::to_string(d) + " is outside the state (size " +
                  std::to_string(state_size) + ")");
    }
  }
  if (origin.size() != 0) {
    if (origin.size() != state_size) {
      throw Error(where + ": the origin needs one value per state input (" + std::to_string(state_size) + ")");
    }
    if (!origin.allFinite()) throw Error(where + ": the origin must be finite");
  }
  if (kind == RegionKind::box) {
    if (lo.size() != static_cast<Eigen::Index>(dims.size()) || hi.size() != lo.size()) {
      throw Error(where + ": a box needs one lower and one upper bound per dimension");
    }
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      if (std::isnan(lo[i]) || std::isnan(hi[i]) || lo[i] > hi[i]) throw Error(where + ": bounds need lo <= hi");
    }
    return;
  }
  if (dims.size() != 2) throw Error(where + ": a polygon region looks at exactly two dimensions");
  if (vertices.size() < 3) throw Error(where + ": a polygon needs at least three vertices");
  double sign = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % vertices.size()];
    const Eigen::Vector2d& c = vertices[(i + 2) % vertices.size()];
    if (!a.allFinite()) throw Error(where + ": vertices must be finite");
    const double turn = cross(b - a, c - b);
    if (turn == 0.0) continue;
    if (sign == 0.0) sign = turn;
    if ((turn > 0.0) != (sign > 0.0)) throw Error(where + ": the polygon is not convex");
  }
  if (sign == 0.0) throw Error(where + ": the polygon has no area");
}

bool Region::contains(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  if (kind == RegionKind::box) {
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const double v = state[dims[i]];
      if (!(v >= lo[static_cast<Eigen::Index>(i)] && v <= hi[static_cast<Eigen::Index>(i)])) return false;
    }
    return true;
  }
  const Eigen::Vector2d p(state[dims[0]], state[dims[1]]);
  bool positive = false, negative = false;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % vertices.size()];
    const double side = cross(b - a, p - a);
    positive = positive || side > 0.0;
    negative = negative || side < 0.0;
  }
  return !(positive && negative);
}

Committee::Committee(std::vector<QconAgent> agents, std::vector<Region> regions, int fallback)
    : agents_(std::move(agents)), regions_(std::move(regions)), fallback_(fallback) {
  if (agents_.empty()) throw Error("committee: needs at least one agent");
  if (regions_.size() != agents_.size()) {
    throw Error("committee: " + std::to_string(agents_.size()) + " agents but " + std::to_string(regions_.size()) +
                " regions; each agent owns one region");
  }
  for (const QconAgent& a : agents_) {
    if (a.state_size() != agents_[0].state_size() || a.action_count() != agents_[0].action_count()) {
      throw Error("committee: every agent needs the same state size and action count");
    }
  }
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    regions_[i].validate(agents_[0].state_size());
    for (std::size_t j = 0; j < i; ++j) {
      if (regions_[j].name == regions_[i].name)
        throw Error("committee: region name '" + regions_[i].name + "' used twice");
    }
  }
  if (fallback_ < -1 || fallback_ >= static_cast<int>(agents_.size())) {
    throw Error("committee: fallback " + std::to_string(fallback_) + " is not an agent index (or -1)");
  }
  learnt_this_trial_.assign(agents_.size(), false);
}

std::optional<int> Committee::select(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  if (state.size() != state_size()) throw Error("committee: state has the wrong size");
  int best = -1;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    if (regions_[i].contains(state) &&
        (best < 0 || regions_[i].priority > regions_[static_cast<std::size_t>(best)].priority)) {
      best = static_cast<int>(i);
    }
  }
  if (best >= 0) return best;
  if (fallback_ >= 0) return fallback_;
  return std::nullopt;
}

std::optional<int> Committee::select_from(const Eigen::Ref<const Eigen::VectorXd>& state, int current) const {
  if (state.size() != state_size()) throw Error("committee: state has the wrong size");
  const int n = static_cast<int>(regions_.size());
  if (current >= 0 && current < n && regions_[static_cast<std::size_t>(current)].contains(state)) return current;
  int best = -1;
  for (int i = 0; i < n; ++i) {
    if (!regions_[static_cast<std::size_t>(i)].contains(state)) continue;
    if (best < 0 || std::abs(i - current) <= std::abs(best - current)) best = i;
  }
  if (best >= 0) return best;
  return select(state);
}

Eigen::VectorXd Committee::local_state(int i, const Eigen::Ref<const Eigen::VectorXd>& state) const {
  if (i < 0 || i >= static_cast<int>(agents_.size())) throw Error("committee: no agent " + std::to_string(i));
  if (state.size() != state_size()) throw Error("committee: state has the wrong size");
  const Eigen::VectorXd& origin = regions_[static_cast<std::size_t>(i)].origin;
  if (origin.size() == 0) return state;
  return state - origin;
}

int Committee::greedy_by(int i, const Eigen::Ref<const Eigen::VectorXd>& state) {
  last_ = i;
  return agent(i).greedy(local_state(i, state));
}

Eigen::VectorXd Committee::q_values_by(int i, const Eigen::Ref<const Eigen::VectorXd>& state) {
  return agent(i).q_values(local_state(i, state));
}

int Committee::active(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  const auto i = select(state);
  if (!i) throw Error("committee: no region holds the state and there is no fallback agent");
  return *i;
}

int Committee::state_size() const { return agents_[0].state_size(); }
int Committee::action_count() const { return agents_[0].action_count(); }

int Committee::explore(const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) {
  last_ = active(state);
  return agents_[static_cast<std::size_t>(last_)].explore(local_state(last_, state), rng);
}

int Committee::greedy(const Eigen::Ref<const Eigen::VectorXd>& state) { return greedy_by(active(state), state); }

double Committee::learn(const Transition& transition) {
  const int i = active(transition.state);
  learnt_this_trial_[static_cast<std::size_t>(i)] = true;
  Transition local = transition;
  local.state = local_state(i, transition.state);
  local.next_state = local_state(i, transition.next_state);
  return agents_[static_cast<std::size_t>(i)].learn(local);
}

void Committee::end_trial() {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (learnt_this_trial_[i]) agents_[i].end_trial();
    learnt_this_trial_[i] = false;
  }
}

double Committee::temperature() const { return agents_[static_cast<std::size_t>(last_)].temperature(); }

QconAgent& Committee::agent(int i) {
  if (i < 0 || i >= static_cast<int>(agents_.size())) throw Error("committee: no agent " + std::to_string(i));
  return agents_[static_cast<std::size_t>(i)];
}

}  // namespace qcon
