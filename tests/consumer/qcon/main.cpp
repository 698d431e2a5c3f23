// trains a tiny QCON on a two-state bandit through the installed package and checks it prefers the paying arm
#include <qcon/qcon.hpp>

#include <cstdio>

namespace {

class Bandit : public qcon::Environment {
public:
  int state_size() const override { return 1; }
  int action_count() const override { return 2; }
  Eigen::VectorXd reset(qcon::Rng&) override { return Eigen::VectorXd::Constant(1, 0.5); }
  qcon::StepResult step(int action) override {
    return {Eigen::VectorXd::Constant(1, 0.5), action == 1 ? 1.0 : -1.0, true, 1};
  }
};

}  // namespace

int main() {
  qcon::QconConfig c;
  c.state_size = 1;
  c.action_count = 2;
  qcon::QconAgent agent(c, 1);
  Bandit env;
  qcon::TrainerConfig t;
  t.trials = 500;
  t.max_steps = 1;
  qcon::train(env, agent, t);
  const int choice = agent.greedy(Eigen::VectorXd::Constant(1, 0.5));
  std::printf("qcon %s: greedy arm %d, Q = (%.3f, %.3f)\n", qcon::version(), choice,
              agent.q_values(Eigen::VectorXd::Constant(1, 0.5))[0],
              agent.q_values(Eigen::VectorXd::Constant(1, 0.5))[1]);
  return choice == 1 ? 0 : 1;
}
