#pragma once
/// @file qcon_agent.hpp  Lin's QCON: Q values from small feed-forward nets trained by backprop on Q-learning targets.

#include <qcon/learner.hpp>
#include <qcon/net.hpp>
#include <qcon/random.hpp>
#include <qcon/replay.hpp>
#include <qcon/schedule.hpp>
#include <qcon/selection.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace qcon {

/// How Q values are represented.
enum class Architecture {
  net_per_action,  ///< one net per action, each with one output (the thesis's QCON); only the executed one learns
  single_net,      ///< one net with one output per action; only the executed action's output gets an error
  afterstate       ///< one net with one output valuing the state the action commands: Q(s, a) = V(after(s, a))
};

/// The file and CLI name: "net-per-action", "single-net", "afterstate".
std::string_view to_string(Architecture a) noexcept;
/// The architecture named name, or nullopt.
std::optional<Architecture> architecture_from_string(std::string_view name) noexcept;

/// One state input's range in afterstates: after(s, a) is clamped to [lower, upper] there.
struct InputRange {
  int input = 0;       ///< index into the state, 0-based
  double lower = 0.0;  ///< lowest value (state units)
  double upper = 0.0;  ///< highest value (state units), >= lower
};

/// What each action does to the state the moment it is taken, for the afterstate architecture: after(s, a) =
/// clamp(s + offsets[a]) (the known part of a relative action, e.g. a motor command that moves by a fixed step).
struct AfterstateConfig {
  std::vector<std::vector<double>> offsets;  ///< action_count rows of state_size finite offsets (state units)
  std::vector<InputRange> ranges;            ///< clamps of some inputs (distinct, in range); the others are free
};

/// A periodically synchronised copy of the nets for the bootstrap target (Mnih et al., Nature 2015); off by default.
struct TargetNetConfig {
  bool enabled = false;     ///< bootstrap from the copy instead of the nets being trained
  int sync_interval = 500;  ///< updates between copies (>= 1)
};

/// A running average of the nets (Polyak averaging) that greedy play follows; off by default. After every update
/// averaged += rate (nets - averaged), so it averages about the last 1 / rate updates.
struct PolicyAverageConfig {
  bool enabled = false;  ///< greedy() and q_values() read the averaged nets instead of the nets being trained
  double rate = 1e-4;    ///< weight of each update's nets in the average, in (0, 1] (1: the nets themselves)
  /// Bias-corrected (as Adam's moments): the n-th update weighs rate / (1 - (1 - rate)^n), so the average is the
  /// exponentially weighted mean of the nets training produced, the initial nets weighing nothing; false: the
  /// average starts at the initial nets and forgets them at rate per update.
  bool corrected = false;
};

/// Everything that defines a QCON agent; defaults are the thesis's configuration.
struct QconConfig {
  int state_size = 6;                                 ///< inputs of each net
  int action_count = 4;                               ///< discrete actions
  std::vector<int> hidden{10};                        ///< hidden layer sizes (the thesis: one layer of H = 10)
  Activation hidden_activation = Activation::lin;     ///< Lin's f(x) = 1/(1+e^-x) - 0.5
  Activation output_activation = Activation::linear;  ///< linear output, so Q can reach the rewards +-1
  double slope = 1.0;                                 ///< logistic slope c (when an activation is logistic)
  double init_range = 0.5;                            ///< initial weights uniform in [-init_range, init_range]
  double learning_rate = 0.1;                         ///< backprop step eta
  /// The backprop step per trial instead of learning_rate (a decay, so that later updates settle what was learnt);
  /// unset: learning_rate throughout.
  std::optional<TemperatureSchedule> learning_rate_schedule;
  double discount = 0.9;                                     ///< gamma in r + gamma max Q(s', a')
  Architecture architecture = Architecture::net_per_action;  ///< one net per action (thesis), one net, or afterstates
  AfterstateConfig afterstate{};  ///< the actions' known effect on the state (afterstate architecture only)
  Exploration exploration = Exploration::boltzmann;  ///< action selection while learning
  double epsilon = 0.1;                              ///< for epsilon-greedy and epsilon-persistent
  int persistence = 100;           ///< epsilon-persistent: the longest run of one random action (actions, 1 to 10000)
  TemperatureSchedule schedule{};  ///< Boltzmann temperature per trial (thesis: linear 1 -> 0.0002)
  ReplayConfig replay{};           ///< Lin's experience replay (off)
  TargetNetConfig target{};        ///< target nets (off)
  bool double_q = false;           ///< Double Q-learning (van Hasselt et al. 2016); needs target
  /// Advantage learning (Baird 1995) when below 1: the target of Q(s, a) is V(s) + (r + gamma V(s') - V(s)) / k with
  /// V = max_a Q, which widens the gaps between actions by 1/k; 1 is Q-learning (the thesis). In [0.001, 1].
  double advantage_scale = 1.0;
  PolicyAverageConfig policy_average{};  ///< the averaged nets greedy play follows (off)

  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
  /// The shape of each net this configuration makes.
  NetShape net_shape() const;
  /// Nets this configuration makes: action_count for net_per_action, else 1.
  std::size_t net_count() const noexcept;
};

/// The learnt state of a QCON agent: what an agent file stores besides the config.
struct QconState {
  std::vector<NetParams> nets;           ///< one per action (net_per_action) or one (single_net)
  std::vector<NetParams> target_nets;    ///< copies for the bootstrap (empty unless target nets are on)
  std::vector<NetParams> averaged_nets;  ///< the policy's running average (empty unless policy_average is on)
  long long trial = 0;                   ///< trials ended so far (the schedule's position)
  long long updates = 0;                 ///< learn() calls so far, replays included
};

/// What a QCON agent holds besides its QconState while it learns, taken between trials: with the state, enough
/// to continue learning bit for bit (a training checkpoint).
struct QconMemory {
  std::vector<std::vector<Transition>> lessons;  ///< Lin's replay: the kept lessons, oldest first
  std::vector<Transition> transitions;           ///< uniform replay: the ring's transitions, in storage order
  std::size_t transitions_next = 0;              ///< the ring slot written next
  std::vector<Transition> endings;               ///< uniform replay: the ring of trial endings, in storage order
  std::size_t endings_next = 0;                  ///< the slot of that ring written next
  std::array<std::uint64_t, 4> replay_rng{};     ///< the state of the generator of uniform replay's draws
};

/// A QCON agent: owns its nets and scratch; no allocation per act or learn call (replay aside).
class QconAgent : public Learner {
public:
  /// New agent with weights drawn from a generator seeded with seed; throws qcon::Error on a bad config.
  QconAgent(const QconConfig& config, std::uint64_t seed);
  /// An agent from saved state; throws qcon::Error when the state does not fit the config's shapes.
  QconAgent(const QconConfig& config, QconState state);

  int state_size() const override { return config_.state_size; }
  int action_count() const override { return config_.action_count; }
  int explore(const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) override;
  int greedy(const Eigen::Ref<const Eigen::VectorXd>& state) override;
  double learn(const Transition& transition) override;
  void end_trial() override;
  double temperature() const override { return config_.schedule.temperature(state_.trial); }
  /// The backprop step of the current trial (learning_rate, or the learning-rate schedule's value).
  double learning_rate() const {
    return config_.learning_rate_schedule ? config_.learning_rate_schedule->temperature(state_.trial)
                                          : config_.learning_rate;
  }

  /// Q(state, a) for every action as greedy play sees it, from the averaged nets when policy_average is on (a view
  /// valid until the next call on this agent).
  const Eigen::VectorXd& q_values(const Eigen::Ref<const Eigen::VectorXd>& state);
  /// The configuration.
  const QconConfig& config() const noexcept { return config_; }
  /// Nets, schedule position and update count.
  const QconState& state() const noexcept { return state_; }
  /// The replay memories and generator, between trials; throws qcon::Error during a trial (a lesson in progress).
  QconMemory memory() const;
  /// Restores what memory() gave (for the same config), e.g. with the QconState of the same moment; throws
  /// qcon::Error when it does not fit the config (sizes of states, actions, memory limits).
  void restore_memory(QconMemory memory);

private:
  const Eigen::VectorXd& evaluate(const std::vector<NetParams>& nets, const Eigen::Ref<const Eigen::VectorXd>& s,
                                  Eigen::VectorXd& out);
  double learn_one(const Transition& t);
  // the afterstate net's input for action a in state s (scratch, valid until the next call)
  const Eigen::VectorXd& afterstate_input(const Eigen::Ref<const Eigen::VectorXd>& s, int a);

  QconConfig config_;
  NetShape shape_;
  QconState state_;
  NetScratch scratch_;
  Eigen::VectorXd q_;
  Eigen::VectorXd q_next_;
  Eigen::VectorXd q_online_next_;
  Eigen::VectorXd after_;
  LessonMemory memory_;
  TransitionMemory transitions_;
  TransitionMemory endings_;  // the most recent terminal transitions, for ending_updates
  Rng replay_rng_;
  int run_action_ = 0;  // epsilon-persistent: the random action being repeated, and how many repeats are left
  int run_left_ = 0;
};

}  // namespace qcon
