#include "qcon/qcon_agent.hpp"

#include "qcon/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace qcon {

std::string_view to_string(Architecture a) noexcept {
  switch (a) {
    case Architecture::net_per_action: return "net-per-action";
    case Architecture::single_net: return "single-net";
    case Architecture::afterstate: return "afterstate";
  }
  return "net-per-action";
}

std::optional<Architecture> architecture_from_string(std::string_view name) noexcept {
  if (name == "net-per-action") return Architecture::net_per_action;
  if (name == "single-net") return Architecture::single_net;
  if (name == "afterstate") return Architecture::afterstate;
  return std::nullopt;
}

void QconConfig::validate() const {
  if (state_size < 1 || state_size > 4096) throw Error("qcon config: state_size must be 1 to 4096");
  if (action_count < 1 || action_count > 1024) throw Error("qcon config: action_count must be 1 to 1024");
  if (hidden.size() > 8) throw Error("qcon config: at most 8 hidden layers");
  for (int h : hidden) {
    if (h < 1 || h > 4096) throw Error("qcon config: hidden layer sizes must be 1 to 4096");
  }
  if (!std::isfinite(slope) || slope <= 0.0) throw Error("qcon config: slope must be > 0");
  if (!std::isfinite(init_range) || init_range < 0.0 || init_range > 100.0) {
    throw Error("qcon config: init_range must be in [0, 100]");
  }
  if (!std::isfinite(learning_rate) || learning_rate <= 0.0 || learning_rate > 100.0) {
    throw Error("qcon config: learning_rate must be in (0, 100]");
  }
  if (!std::isfinite(discount) || discount < 0.0 || discount > 1.0)
    throw Error("qcon config: discount must be in [0, 1]");
  if (!std::isfinite(epsilon) || epsilon < 0.0 || epsilon > 1.0) throw Error("qcon config: epsilon must be in [0, 1]");
  schedule.validate();
  if (learning_rate_schedule) {
    learning_rate_schedule->validate();
    if (learning_rate_schedule->start > 100.0)
      throw Error("qcon config: the learning-rate schedule must start at most at 100");
  }
  if (persistence < 1 || persistence > 10000) throw Error("qcon config: persistence must be in 1..10000");
  if (exploration == Exploration::epsilon_annealed && (schedule.start > 1.0 || schedule.end > 1.0)) {
    throw Error("qcon config: epsilon-annealed needs a schedule from at most 1 down to at most 1 (it gives epsilon)");
  }
  replay.validate();
  if (target.sync_interval < 1) throw Error("qcon config: target sync_interval must be >= 1");
  if (double_q && !target.enabled) throw Error("qcon config: double Q-learning needs target nets (target.enabled)");
  // below 1e-3 the gaps, widened by 1/K, would overflow the nets' outputs instead of teaching them
  if (!std::isfinite(advantage_scale) || advantage_scale < 1e-3 || advantage_scale > 1.0) {
    throw Error("qcon config: advantage_scale must be in [0.001, 1]");
  }
  if (!std::isfinite(policy_average.rate) || policy_average.rate <= 0.0 || policy_average.rate > 1.0) {
    throw Error("qcon config: policy_average rate must be in (0, 1]");
  }
  if (architecture != Architecture::afterstate) {
    if (!afterstate.offsets.empty() || !afterstate.ranges.empty()) {
      throw Error("qcon config: afterstate offsets and ranges are only for the afterstate architecture");
    }
    return;
  }
  if (afterstate.offsets.size() != static_cast<std::size_t>(action_count)) {
    throw Error("qcon config: afterstate offsets must have one row per action (" + std::to_string(action_count) +
                "), got " + std::to_string(afterstate.offsets.size()));
  }
  for (std::size_t a = 0; a < afterstate.offsets.size(); ++a) {
    const auto& row = afterstate.offsets[a];
    if (row.size() != static_cast<std::size_t>(state_size)) {
      throw Error("qcon config: afterstate offsets of action " + std::to_string(a) + " must have " +
                  std::to_string(state_size) + " values, got " + std::to_string(row.size()));
    }
    for (double v : row) {
      if (!std::isfinite(v))
        throw Error("qcon config: afterstate offsets of action " + std::to_string(a) + " must be finite");
    }
  }
  std::vector<bool> seen(static_cast<std::size_t>(state_size), false);
  for (const InputRange& r : afterstate.ranges) {
    if (r.input < 0 || r.input >= state_size) {
      throw Error("qcon config: afterstate range input " + std::to_string(r.input) + " is not a state index");
    }
    if (seen[static_cast<std::size_t>(r.input)]) {
      throw Error("qcon config: afterstate range of input " + std::to_string(r.input) + " given twice");
    }
    seen[static_cast<std::size_t>(r.input)] = true;
    if (!std::isfinite(r.lower) || !std::isfinite(r.upper) || r.lower > r.upper) {
      throw Error("qcon config: afterstate range of input " + std::to_string(r.input) +
                  " must be finite with lower <= upper");
    }
  }
}

std::size_t QconConfig::net_count() const noexcept {
  return architecture == Architecture::net_per_action ? static_cast<std::size_t>(action_count) : 1;
}

NetShape QconConfig::net_shape() const {
  NetShape s;
  s.sizes.clear();
  s.sizes.push_back(state_size);
  for (int h : hidden) s.sizes.push_back(h);
  s.sizes.push_back(architecture == Architecture::single_net ? action_count : 1);
  s.hidden = hidden_activation;
  s.output = output_activation;
  s.slope = slope;
  return s;
}

namespace {

// mixed into the seed of the agent's replay draws, so they do not repeat its weights' stream
constexpr std::uint64_t replay_stream = 0x5eed5eed5eed5eedull;

const QconConfig& validated(const QconConfig& c) {
  c.validate();
  return c;
}

void check_shape(const NetShape& shape, const NetParams& p, const std::string& what) {
  const bool layers_ok = static_cast<int>(p.weights.size()) == shape.layers() && p.biases.size() == p.weights.size();
  bool ok = layers_ok;
  for (std::size_t l = 0; ok && l < p.weights.size(); ++l) {
    ok = p.weights[l].rows() == shape.sizes[l + 1] && p.weights[l].cols() == shape.sizes[l] &&
         p.biases[l].size() == shape.sizes[l + 1] && p.weights[l].allFinite() && p.biases[l].allFinite();
  }
  if (!ok) throw Error(what + " does not have the configured shape (or holds non-finite weights)");
}

// copies of the nets the config turns on (target, averaged): count of them (0: off, so none), each of the shape
void check_copies(const NetShape& shape, const std::vector<NetParams>& copies, std::size_t count,
                  const std::string& what, const std::string& option) {
  if (count == 0 && !copies.empty())
    throw Error("qcon agent: " + what + "s given but the config has " + option + " off");
  if (copies.size() != count) throw Error("qcon agent: " + what + "s missing");
  for (std::size_t i = 0; i < copies.size(); ++i) check_shape(shape, copies[i], what + " " + std::to_string(i));
}

}  // namespace

QconAgent::QconAgent(const QconConfig& config, std::uint64_t seed)
    : config_(validated(config)),
      shape_(config_.net_shape()),
      scratch_(shape_),
      q_(config_.action_count),
      q_next_(config_.action_count),
      q_online_next_(config_.action_count),
      after_(config_.state_size),
      memory_(config_.replay.lessons),
      transitions_(config_.replay.capacity),
      endings_(config_.replay.capacity),
      replay_rng_(seed ^ replay_stream) {
  Rng rng(seed);
  for (std::size_t i = 0; i < config_.net_count(); ++i) {
    state_.nets.push_back(random_params(shape_, config_.init_range, rng));
  }
  if (config_.target.enabled) state_.target_nets = state_.nets;
  if (config_.policy_average.enabled) state_.averaged_nets = state_.nets;
}

QconAgent::QconAgent(const QconConfig& config, QconState state)
    : config_(validated(config)),
      shape_(config_.net_shape()),
      state_(std::move(state)),
      scratch_(shape_),
      q_(config_.action_count),
      q_next_(config_.action_count),
      q_online_next_(config_.action_count),
      after_(config_.state_size),
      memory_(config_.replay.lessons),
      transitions_(config_.replay.capacity),
      endings_(config_.replay.capacity),
      // a loaded agent's replay draws continue from its update count (its memory starts empty)
      replay_rng_(static_cast<std::uint64_t>(state_.updates) ^ replay_stream) {
  if (state_.nets.size() != config_.net_count()) {
    throw Error("qcon agent: expected " + std::to_string(config_.net_count()) + " nets, got " +
                std::to_string(state_.nets.size()));
  }
  for (std::size_t i = 0; i < state_.nets.size(); ++i) check_shape(shape_, state_.nets[i], "net " + std::to_string(i));
  check_copies(shape_, state_.target_nets, config_.target.enabled ? state_.nets.size() : 0, "target net",
               "target nets");
  check_copies(shape_, state_.averaged_nets, config_.policy_average.enabled ? state_.nets.size() : 0, "averaged net",
               "policy averaging");
  if (state_.trial < 0 || state_.updates < 0) throw Error("qcon agent: trial and update counts must be >= 0");
}

const Eigen::VectorXd& QconAgent::evaluate(const std::vector<NetParams>& nets,
                                           const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::VectorXd& out) {
  if (s.size() != config_.state_size) {
    throw Error("qcon agent: expected a state of " + std::to_string(config_.state_size) + " values, got " +
                std::to_string(s.size()));
  }
  switch (config_.architecture) {
    case Architecture::net_per_action:
      for (std::size_t a = 0; a < nets.size(); ++a)
        out[static_cast<Eigen::Index>(a)] = forward(shape_, nets[a], s, scratch_)[0];
      break;
    case Architecture::single_net: out = forward(shape_, nets[0], s, scratch_); break;
    case Architecture::afterstate:
      for (int a = 0; a < config_.action_count; ++a)
        out[a] = forward(shape_, nets[0], afterstate_input(s, a), scratch_)[0];
      break;
  }
  return out;
}

const Eigen::VectorXd& QconAgent::afterstate_input(const Eigen::Ref<const Eigen::VectorXd>& s, int a) {
  const auto& offset = config_.afterstate.offsets[static_cast<std::size_t>(a)];
  for (Eigen::Index i = 0; i < s.size(); ++i) after_[i] = s[i] + offset[static_cast<std::size_t>(i)];
  for (const InputRange& r : config_.afterstate.ranges) after_[r.input] = std::clamp(after_[r.input], r.lower, r.upper);
  return after_;
}

const Eigen::VectorXd& QconAgent::q_values(const Eigen::Ref<const Eigen::VectorXd>& state) {
  return evaluate(config_.policy_average.enabled ? state_.averaged_nets : state_.nets, state, q_);
}

int QconAgent::explore(const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) {
  // exploration follows the nets being trained; only greedy play reads the average
  const Eigen::VectorXd& q = evaluate(state_.nets, state, q_);
  if (!q.allFinite()) {
    throw Divergence("qcon agent: the Q values are no longer finite after " + std::to_string(state_.updates) +
                     " updates (learning diverged)");
  }
  switch (config_.exploration) {
    case Exploration::boltzmann: return select_boltzmann(q, temperature(), rng);
    case Exploration::epsilon_greedy: return select_epsilon_greedy(q, config_.epsilon, rng);
    case Exploration::epsilon_annealed: return select_epsilon_greedy(q, temperature(), rng);
    case Exploration::greedy: return select_greedy(q);
    case Exploration::boltzmann_relative: return select_boltzmann_relative(q, temperature(), rng);
    case Exploration::epsilon_persistent:
      if (run_left_ > 0) {
        --run_left_;
        return run_action_;
      }
      if (rng.uniform() < config_.epsilon) {
        run_action_ = static_cast<int>(rng.below(static_cast<std::uint64_t>(q.size())));
        run_left_ = draw_run_length(config_.persistence, rng) - 1;
        return run_action_;
      }
      return select_greedy(q);
  }
  return select_greedy(q);
}

int QconAgent::greedy(const Eigen::Ref<const Eigen::VectorXd>& state) { return select_greedy(q_values(state)); }

double QconAgent::learn_one(const Transition& t) {
  if (t.action < 0 || t.action >= config_.action_count) {
    throw Error("qcon agent: action " + std::to_string(t.action) + " is out of range");
  }
  if (!std::isfinite(t.reward)) throw Error("qcon agent: reward must be finite");
  // the Q-learning target: r on a terminal step, else r + gamma * max_a' Q(s', a')
  double target = t.reward;
  if (!t.terminal) {
    const std::vector<NetParams>& bootstrap = config_.target.enabled ? state_.target_nets : state_.nets;
    const Eigen::VectorXd& next = evaluate(bootstrap, t.next_state, q_next_);
    double future = 0.0;
    if (config_.double_q) {
      // the online nets choose a', the target nets value it
      future = next[select_greedy(evaluate(state_.nets, t.next_state, q_online_next_))];
    } else {
      future = next.maxCoeff();
    }
    target += config_.discount * future;
  }
  if (config_.advantage_scale != 1.0) {
    // advantage learning: the step from V(s) towards the Q-learning target, stretched by 1/k
    const double value = evaluate(state_.nets, t.state, q_online_next_).maxCoeff();
    target = value + (target - value) / config_.advantage_scale;
  }
  if (!std::isfinite(target)) {
    throw Divergence("qcon agent: a learning target is no longer finite after " + std::to_string(state_.updates) +
                     " updates (learning diverged)");
  }
  double before = 0.0;
  switch (config_.architecture) {
    case Architecture::net_per_action:
      before = train_sample(shape_, state_.nets[static_cast<std::size_t>(t.action)], t.state, 0, target,
                            learning_rate(), scratch_);
      break;
    case Architecture::single_net:
      before = train_sample(shape_, state_.nets[0], t.state, t.action, target, learning_rate(), scratch_);
      break;
    case Architecture::afterstate:
      before = train_sample(shape_, state_.nets[0], afterstate_input(t.state, t.action), 0, target, learning_rate(),
                            scratch_);
      break;
  }
  ++state_.updates;
  if (config_.policy_average.enabled) {
    double rate = config_.policy_average.rate;
    // bias correction: divided by the weight the updates so far carry, 1 - (1 - rate)^updates
    if (config_.policy_average.corrected) {
      rate /= -std::expm1(static_cast<double>(state_.updates) * std::log1p(-rate));
      rate = std::min(rate, 1.0);
    }
    for (std::size_t n = 0; n < state_.nets.size(); ++n) {
      NetParams& average = state_.averaged_nets[n];
      const NetParams& now = state_.nets[n];
      for (std::size_t l = 0; l < now.weights.size(); ++l) {
        average.weights[l] += rate * (now.weights[l] - average.weights[l]);
        average.biases[l] += rate * (now.biases[l] - average.biases[l]);
      }
    }
  }
  // equal shapes: the copy reuses the target nets' storage
  if (config_.target.enabled && state_.updates % config_.target.sync_interval == 0) state_.target_nets = state_.nets;
  return target - before;
}

double QconAgent::learn(const Transition& transition) {
  const double td = learn_one(transition);
  if (!config_.replay.enabled) return td;
  if (config_.replay.kind == ReplayKind::lessons) {
    memory_.record(transition);
    return td;
  }
  transitions_.record(transition);
  for (int k = 0; k < config_.replay.updates; ++k) learn_one(transitions_[replay_rng_.below(transitions_.size())]);
  if (config_.replay.ending_updates > 0) {
    if (transition.terminal) endings_.record(transition);
    // the rare steps that end a trial (a hole, a subgoal) drawn again on their own
    for (int k = 0; k < config_.replay.ending_updates && endings_.size() > 0; ++k) {
      learn_one(endings_[replay_rng_.below(endings_.size())]);
    }
  }
  return td;
}

void QconAgent::end_trial() {
  ++state_.trial;
  run_left_ = 0;
  if (!config_.replay.enabled || config_.replay.kind != ReplayKind::lessons) return;
  memory_.close_lesson();
  for (int pass = 0; pass < config_.replay.passes; ++pass) {
    // newest lesson first; within a lesson from its last step back to its first (Lin 1992)
    const auto& lessons = memory_.lessons();
    for (auto lesson = lessons.rbegin(); lesson != lessons.rend(); ++lesson) {
      if (config_.replay.backwards) {
        for (auto t = lesson->rbegin(); t != lesson->rend(); ++t) learn_one(*t);
      } else {
        for (const Transition& t : *lesson) learn_one(t);
      }
    }
  }
}

QconMemory QconAgent::memory() const {
  if (memory_.in_progress()) throw Error("qcon agent: the memory can only be taken between trials");
  QconMemory m;
  m.lessons.assign(memory_.lessons().begin(), memory_.lessons().end());
  m.transitions.reserve(transitions_.size());
  for (std::size_t i = 0; i < transitions_.size(); ++i) m.transitions.push_back(transitions_[i]);
  m.transitions_next = transitions_.next_slot();
  m.endings.reserve(endings_.size());
  for (std::size_t i = 0; i < endings_.size(); ++i) m.endings.push_back(endings_[i]);
  m.endings_next = endings_.next_slot();
  m.replay_rng = replay_rng_.state();
  return m;
}

void QconAgent::restore_memory(QconMemory memory) {
  const auto fits = [this](const Transition& t) {
    return t.state.size() == config_.state_size && t.next_state.size() == config_.state_size && t.action >= 0 &&
           t.action < config_.action_count && t.state.allFinite() && t.next_state.allFinite() &&
           std::isfinite(t.reward);
  };
  for (const auto& lesson : memory.lessons) {
    for (const Transition& t : lesson) {
      if (!fits(t)) throw Error("qcon agent: a remembered lesson step does not fit the agent's state or actions");
    }
  }
  for (const Transition& t : memory.transitions) {
    if (!fits(t)) throw Error("qcon agent: a remembered transition does not fit the agent's state or actions");
  }
  for (const Transition& t : memory.endings) {
    if (!fits(t) || !t.terminal) {
      throw Error(
          "qcon agent: a remembered trial ending does not fit the agent's state or actions, or is not terminal");
    }
  }
  LessonMemory lessons(config_.replay.lessons);
  lessons.restore({memory.lessons.begin(), memory.lessons.end()});
  TransitionMemory transitions(config_.replay.capacity);
  transitions.restore(std::move(memory.transitions), memory.transitions_next);
  TransitionMemory endings(config_.replay.capacity);
  endings.restore(std::move(memory.endings), memory.endings_next);
  Rng rng;
  rng.set_state(memory.replay_rng);
  memory_ = std::move(lessons);
  transitions_ = std::move(transitions);
  endings_ = std::move(endings);
  replay_rng_ = rng;
  run_left_ = 0;
}

}  // namespace qcon
