#include "qcon/episode.hpp"

#include "qcon/error.hpp"

namespace qcon {
namespace {

void check_state(const Environment& env, const Eigen::VectorXd& s) {
  if (s.size() != env.state_size() || !s.allFinite()) {
    throw Error("episode: the environment returned a state of the wrong size or with non-finite values");
  }
}

}  // namespace

Episode::Episode(Environment& env, int max_steps) : env_(env), max_steps_(max_steps) {
  if (max_steps < 1) throw Error("episode: max_steps must be >= 1");
}

const Eigen::VectorXd& Episode::begin(Rng& starts) {
  state_ = env_.reset(starts);
  check_state(env_, state_);
  info_ = TrialInfo{};
  running_ = true;
  return state_;
}

const StepResult& Episode::step(int action) {
  if (!running_) throw Error("episode: step() after the episode ended");
  last_ = env_.step(action);
  if (!last_.terminal) check_state(env_, last_.state);
  ++info_.steps;
  info_.total_reward += last_.reward;
  state_ = last_.state;
  if (last_.terminal) {
    info_.terminal = true;
    info_.reason = last_.reason;
    running_ = false;
  } else if (info_.steps >= max_steps_) {
    running_ = false;
  }
  return last_;
}

TrialInfo play(Environment& env, const std::function<int(const Eigen::VectorXd&)>& policy, int max_steps, Rng& starts) {
  Episode e(env, max_steps);
  e.begin(starts);
  while (e.running()) e.step(policy(e.state()));
  return e.info();
}

TrialInfo play_greedy(Environment& env, Learner& learner, int max_steps, Rng& starts) {
  return play(
      env, [&](const Eigen::VectorXd& s) { return learner.greedy(s); }, max_steps, starts);
}

}  // namespace qcon
