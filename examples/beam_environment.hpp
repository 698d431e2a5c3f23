#pragma once
// a non-labyrinth qcon environment: a ball on a beam between two holes, pushed left or right each step.

#include <qcon/environment.hpp>

#include <algorithm>
#include <cmath>

namespace examples {

/// A ball on a 1-D beam with holes at x = -1 and x = +1 (beam half-lengths); each step (0.05 s) the agent pushes
/// it with an acceleration of -1 or +1 (half-lengths per s^2). Falling into a hole ends the trial with reward -1;
/// every other step gives 0. State: (x, v), both in half-lengths (per second).
class BeamEnvironment : public qcon::Environment {
public:
  static constexpr int reason_fell = 1;  ///< terminal reason: the ball fell into a hole
  static constexpr double time_step = 0.05;  ///< s per step
  static constexpr double push = 1.0;        ///< acceleration of an action (half-lengths/s^2)

  int state_size() const override { return 2; }
  int action_count() const override { return 2; }

  Eigen::VectorXd reset(qcon::Rng& rng) override {
    x_ = rng.uniform(-0.5, 0.5);
    v_ = rng.uniform(-0.3, 0.3);
    return state();
  }

  qcon::StepResult step(int action) override {
    const double a = action == 0 ? -push : push;
    // semi-implicit Euler: the velocity first, then the position with the new velocity
    v_ += a * time_step;
    x_ += v_ * time_step;
    qcon::StepResult r;
    r.state = state();
    if (std::abs(x_) >= 1.0) {
      r.reward = -1.0;
      r.terminal = true;
      r.reason = reason_fell;
    }
    return r;
  }

  std::string reason_name(int reason) const override { return reason == reason_fell ? "fell" : "none"; }

private:
  Eigen::VectorXd state() const { return Eigen::Vector2d(x_, v_); }
  double x_ = 0.0;
  double v_ = 0.0;
};

}  // namespace examples
