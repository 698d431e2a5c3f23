#pragma once
// a non-labyrinth qcon environment: a point on the unit square moving towards a goal past a hole.

#include <qcon/environment.hpp>
#include <qcon/qcon_agent.hpp>

#include <algorithm>
#include <cmath>

namespace examples {

/// The continuous cousin of the thesis's small maze (chapter 3): a point in the unit square moves 0.1 per step
/// left, right, down or up, plus a uniform slip of up to 0.02 on each axis; the square's sides hold it in.
/// Reaching the goal disc (centre (0.85, 0.85), radius 0.12) ends the trial with reward +1, falling into the
/// hole disc (centre (0.5, 0.5), radius 0.15) with reward -1; every other step gives 0. State: (x, y).
class PlaneEnvironment : public qcon::Environment {
public:
  static constexpr int reason_goal = 1;  ///< terminal reason: reached the goal
  static constexpr int reason_hole = 2;  ///< terminal reason: fell into the hole

  int state_size() const override { return 2; }
  int action_count() const override { return 4; }

  Eigen::VectorXd reset(qcon::Rng& rng) override {
    // a start outside both discs; the slip generator is seeded from the trainer's stream
    do {
      p_ = Eigen::Vector2d(rng.uniform(), rng.uniform());
    } while (in_goal() || in_hole());
    slip_ = qcon::Rng(rng.next());
    return 2.0 * p_.array() - 1.0;
  }

  qcon::StepResult step(int action) override {
    static const Eigen::Vector2d moves[4] = {{-0.15, 0.0}, {0.15, 0.0}, {0.0, -0.15}, {0.0, 0.15}};
    p_ += moves[action] + Eigen::Vector2d(slip_.uniform(-0.02, 0.02), slip_.uniform(-0.02, 0.02));
    p_ = p_.cwiseMax(0.0).cwiseMin(1.0);
    qcon::StepResult r;
    r.state = 2.0 * p_.array() - 1.0;
    if (in_hole()) {
      r.reward = -1.0;
      r.terminal = true;
      r.reason = reason_hole;
    } else if (in_goal()) {
      r.reward = 1.0;
      r.terminal = true;
      r.reason = reason_goal;
    }
    return r;
  }

  std::string reason_name(int reason) const override {
    return reason == reason_goal ? "goal" : reason == reason_hole ? "hole" : "none";
  }

private:
  bool in_goal() const { return (p_ - Eigen::Vector2d(0.85, 0.85)).norm() <= 0.12; }
  bool in_hole() const { return (p_ - Eigen::Vector2d(0.5, 0.5)).norm() <= 0.15; }
  Eigen::Vector2d p_{0.0, 0.0};
  qcon::Rng slip_{0};
};

/// The QCON that learns the plane task in the tests and the example: one 2-10-1 net per action with tanh hidden
/// units, Boltzmann selection annealed to its floor over the first half of 20000 trials.
inline qcon::QconConfig plane_qcon_config() {
  qcon::QconConfig c;
  c.state_size = 2;
  c.action_count = 4;
  c.hidden_activation = qcon::Activation::tanh;
  c.learning_rate = 0.1;
  c.discount = 0.9;
  c.schedule.step = 2.0 / 20000;
  return c;
}

}  // namespace examples
