// Q-learning against the thesis: the small maze MDP (value iteration and tabular Q-learning reach the analytic
// values), Boltzmann selection frequencies, temperature schedules, a QCON learning a continuous task, the trainer.
#include "check.hpp"
#include "plane_environment.hpp"

#include <qcon/qcon.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

// the thesis's 2x3 maze (chapter 3, Fig 3.5) as we read it: rows 0 (top) and 1, columns 0..2; the hole at (0,1)
// gives -1, the goal at (0,2) gives +1, both end the trial; a wall separates (0,0) from (0,1); moves into a wall
// or off the board leave the agent in place with reward 0. Actions: 0 left, 1 right, 2 up, 3 down.
constexpr int cols = 3;
int cell(int r, int c) { return r * cols + c; }
const int hole = cell(0, 1), goal = cell(0, 2);

qcon::FiniteMdp small_maze() {
  qcon::FiniteMdp mdp(6, 4);
  const int dr[4] = {0, 0, -1, 1}, dc[4] = {-1, 1, 0, 0};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int s = cell(r, c);
      for (int a = 0; a < 4; ++a) {
        if (s == hole || s == goal) {
          mdp.set(s, a, {{1.0, s, 0.0, true}});  // terminal cells: nothing more happens
          continue;
        }
        int nr = r + dr[a], nc = c + dc[a];
        const bool off = nr < 0 || nr > 1 || nc < 0 || nc >= cols;
        const bool wall = (s == cell(0, 0) && a == 1);
        if (off || wall) {
          nr = r;
          nc = c;
        }
        const int n = cell(nr, nc);
        mdp.set(s, a, {{1.0, n, n == hole ? -1.0 : n == goal ? 1.0 : 0.0, n == hole || n == goal}});
      }
    }
  }
  return mdp;
}

// V*: the goal is reached by the shortest path that avoids the hole; the reward +1 comes on the last step
Eigen::VectorXd analytic_values(double g) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v[cell(1, 2)] = 1.0;        // up into the goal
  v[cell(1, 1)] = g;          // right, up (up would fall into the hole: -1 < g)
  v[cell(1, 0)] = g * g;      // right, right, up
  v[cell(0, 0)] = g * g * g;  // down, right, right, up (right is walled)
  return v;
}

TEST_CASE(small_maze_values) {
  const double g = 0.9;
  const qcon::FiniteMdp mdp = small_maze();
  const Eigen::VectorXd v = qcon::value_iteration(mdp, g);
  const Eigen::VectorXd expected = analytic_values(g);
  std::printf("small maze: V* = [%g %g %g; %g %g %g], analytic V*(start) = g^2 = %g\n", v[0], v[1], v[2], v[3], v[4],
              v[5], g * g);
  CHECK((v - expected).cwiseAbs().maxCoeff() < 1e-10);

  // the analytic Q*: r + g V*(s') from each move
  const Eigen::MatrixXd q_star = qcon::q_from_values(mdp, expected, g);
  CHECK_NEAR(q_star(cell(1, 1), 2), -1.0, 1e-15);  // up from (1,1) falls into the hole
  CHECK_NEAR(q_star(cell(1, 1), 1), 1.0 * g, 1e-15);
  CHECK_NEAR(q_star(cell(0, 0), 1), g * g * g * g, 1e-15);  // bumping the wall costs a step

  // tabular Q-learning with uniformly random actions from random starts converges to Q*
  qcon::TabularQ learner(6, 4, 0.5, g);
  qcon::Rng rng(11);
  const int starts[4] = {cell(0, 0), cell(1, 0), cell(1, 1), cell(1, 2)};
  for (int trial = 0; trial < 20000; ++trial) {
    int s = starts[rng.below(4)];
    for (int k = 0; k < 100; ++k) {
      const int a = static_cast<int>(rng.below(4));
      const qcon::MdpOutcome& o = mdp.sample(s, a, rng);
      learner.update(s, a, o.reward, o.next_state, o.terminal);
      if (o.terminal) break;
      s = o.next_state;
    }
  }
  double worst = 0.0;
  for (int s : starts) worst = std::max(worst, (learner.table().row(s) - q_star.row(s)).cwiseAbs().maxCoeff());
  std::printf("small maze: tabular Q-learning, largest |Q - Q*| over the live cells = %.2g\n", worst);
  CHECK(worst < 1e-9);
}

qcon::QconConfig plane_config() { return examples::plane_qcon_config(); }

// the plane's moves as afterstates: each action moves the state (2p - 1) by 0.3 along one axis, inside [-1, 1]
// (the slip is the unknown part)
qcon::QconConfig plane_afterstate_config() {
  qcon::QconConfig c = plane_config();
  c.architecture = qcon::Architecture::afterstate;
  c.afterstate.offsets = {{-0.3, 0.0}, {0.3, 0.0}, {0.0, -0.3}, {0.0, 0.3}};
  c.afterstate.ranges = {{0, -1.0, 1.0}, {1, -1.0, 1.0}};
  return c;
}

double goal_fraction(const qcon::EvaluationInfo& e) {
  const auto it = e.reasons.find(examples::PlaneEnvironment::reason_goal);
  return it == e.reasons.end() ? 0.0 : static_cast<double>(it->second) / e.trials;
}

// a QCON learns the plane task: from random starts the greedy policy reaches the goal past the hole
TEST_CASE(qcon_learns_a_continuous_task) {
  for (std::uint64_t seed : {1, 2, 3}) {
    examples::PlaneEnvironment env;
    qcon::QconAgent agent(plane_config(), seed);
    qcon::Rng before_rng(99);
    const double untrained = goal_fraction(qcon::evaluate(env, agent, 100, 50, before_rng));
    qcon::TrainerConfig t;
    t.trials = 20000;
    t.max_steps = 50;
    t.evaluation.every = 0;
    t.seed = seed;
    qcon::train(env, agent, t);
    qcon::Rng after_rng(99);
    const double trained = goal_fraction(qcon::evaluate(env, agent, 100, 50, after_rng));
    std::printf(
        "plane task, seed %llu: greedy reaches the goal from %.0f %% of 100 starts untrained, %.0f %% after "
        "20000 trials\n",
        static_cast<unsigned long long>(seed), 100 * untrained, 100 * trained);
    CHECK(trained >= 0.8);
  }
}

TEST_CASE(trainer_is_deterministic_and_reports) {
  examples::PlaneEnvironment env;
  auto run = [&](std::uint64_t seed, long long& steps_seen, int& trials_seen, std::vector<long long>& eval_at) {
    qcon::QconAgent agent(plane_config(), 5);
    qcon::TrainerConfig t;
    t.trials = 200;
    t.max_steps = 50;
    t.evaluation.every = 10;
    t.evaluation.starts = 5;
    t.seed = seed;
    qcon::TrainerCallbacks cb;
    cb.on_step = [&](const qcon::StepInfo&) { ++steps_seen; };
    cb.on_trial = [&](const qcon::TrialInfo&) { ++trials_seen; };
    cb.on_evaluation = [&](const qcon::EvaluationInfo& e) { eval_at.push_back(e.after_trials); };
    const qcon::TrainingSummary s = qcon::train(env, agent, t, cb);
    CHECK(s.steps == steps_seen);
    return std::make_pair(s, qcon::format_agent(agent));
  };
  long long steps_a = 0, steps_b = 0, steps_c = 0;
  int trials_a = 0, trials_b = 0, trials_c = 0;
  std::vector<long long> eval_a, eval_b, eval_c;
  const auto a = run(7, steps_a, trials_a, eval_a);
  const auto b = run(7, steps_b, trials_b, eval_b);
  const auto c = run(8, steps_c, trials_c, eval_c);
  CHECK(a.second == b.second);  // same seed: the same weights, bit for bit
  CHECK(steps_a == steps_b);
  CHECK(a.second != c.second);
  CHECK(trials_a == 200);
  CHECK(eval_a.size() == 20 && eval_a.front() == 10 && eval_a.back() == 200);
  // a stop callback ends training after the trial it returns true for
  {
    qcon::QconAgent agent(plane_config(), 5);
    qcon::TrainerConfig t;
    t.trials = 200;
    t.max_steps = 50;
    qcon::TrainerCallbacks cb;
    cb.stop = [](const qcon::TrialInfo& i) { return i.trial == 36; };
    CHECK(qcon::train(env, agent, t, cb).trials == 37);
    CHECK(agent.state().trial == 37);
  }
  qcon::QconConfig wrong = plane_config();
  wrong.state_size = 3;
  qcon::QconAgent mismatched(wrong, 1);
  CHECK_THROWS(qcon::Error, qcon::train(env, mismatched, qcon::TrainerConfig{}));
}

// the opt-in extensions run, stay finite, and learn the task too
TEST_CASE(extensions_learn) {
  struct Variant {
    const char* name;
    qcon::QconConfig config;
  };
  std::vector<Variant> variants;
  qcon::QconConfig single = plane_config();
  single.architecture = qcon::Architecture::single_net;
  single.hidden = {20};
  variants.push_back({"single net", single});
  qcon::QconConfig replay = plane_config();
  replay.replay.enabled = true;
  replay.replay.lessons = 5;
  variants.push_back({"lesson replay", replay});
  qcon::QconConfig uniform = plane_config();
  uniform.replay.enabled = true;
  uniform.replay.kind = qcon::ReplayKind::uniform;
  uniform.replay.capacity = 5000;
  uniform.replay.updates = 2;
  variants.push_back({"uniform replay", uniform});
  variants.push_back({"afterstates", plane_afterstate_config()});
  qcon::QconConfig target = plane_config();
  target.target.enabled = true;
  target.target.sync_interval = 200;
  target.double_q = true;
  variants.push_back({"target nets + double Q", target});
  for (const Variant& v : variants) {
    examples::PlaneEnvironment env;
    qcon::QconAgent agent(v.config, 1);
    qcon::TrainerConfig t;
    t.trials = 20000;
    t.max_steps = 50;
    t.evaluation.every = 0;
    t.seed = 1;
    qcon::train(env, agent, t);
    qcon::Rng rng(99);
    const double trained = goal_fraction(qcon::evaluate(env, agent, 100, 50, rng));
    std::printf("plane task, %s: greedy reaches the goal from %.0f %% of 100 starts\n", v.name, 100 * trained);
    CHECK(trained >= 0.5);
  }
  qcon::QconConfig bad = plane_config();
  bad.double_q = true;
  CHECK_THROWS(qcon::Error, bad.validate());
}

// the afterstate architecture: Q(s, a) is the one net's value of clamp(s + offset[a]), learn() moves that value
// towards r + gamma max_a' Q(s', a'); uniform replay adds its updates, draws them from the agent's seed, and
// refuses bad settings
TEST_CASE(afterstates_and_uniform_replay) {
  qcon::QconConfig c = plane_afterstate_config();
  qcon::QconAgent agent(c, 4);
  Eigen::VectorXd s(2), next(2);
  s << 0.9, -0.2;
  next << 0.95, -0.1;
  const qcon::NetShape shape = c.net_shape();
  CHECK(agent.state().nets.size() == 1 && shape.sizes.back() == 1);
  qcon::NetScratch scratch(shape);
  const Eigen::VectorXd q = agent.q_values(s);
  for (int a = 0; a < 4; ++a) {
    Eigen::VectorXd after = s;
    after[0] = std::clamp(after[0] + c.afterstate.offsets[static_cast<std::size_t>(a)][0], -1.0, 1.0);
    after[1] = std::clamp(after[1] + c.afterstate.offsets[static_cast<std::size_t>(a)][1], -1.0, 1.0);
    CHECK(std::abs(q[a] - qcon::forward(shape, agent.state().nets[0], after, scratch)[0]) < 1e-15);
  }
  // right from x = 0.9 stops at the square's side: the same afterstate as a move by 0.1
  Eigen::VectorXd edge(2);
  edge << 1.0, -0.2;
  CHECK(std::abs(q[1] - qcon::forward(shape, agent.state().nets[0], edge, scratch)[0]) < 1e-15);
  const double future = agent.q_values(next).maxCoeff();
  const double td = agent.learn({s, 2, -0.25, next, false});
  CHECK(std::abs(td - (-0.25 + c.discount * future - q[2])) < 1e-12);
  // only the one net moved, and every action's value with it
  const Eigen::VectorXd after_learning = agent.q_values(s);
  for (int a = 0; a < 4; ++a) CHECK(after_learning[a] != q[a]);

  qcon::QconConfig u = plane_config();
  u.replay.enabled = true;
  u.replay.kind = qcon::ReplayKind::uniform;
  u.replay.capacity = 3;
  u.replay.updates = 5;
  qcon::QconAgent first(u, 8), second(u, 8);
  for (int k = 0; k < 10; ++k) {
    Eigen::VectorXd a(2), b(2);
    a << 0.1 * k - 0.5, 0.2;
    b << 0.1 * k - 0.4, 0.2;
    const qcon::Transition t{a, k % 4, k == 9 ? 1.0 : 0.0, b, k == 9};
    first.learn(t);
    second.learn(t);
  }
  CHECK(first.state().updates == 10 * (1 + 5));
  CHECK(first.state().nets == second.state().nets);
  // ending updates: none while no trial has ended (the same nets as without them, bit for bit), then that many
  // more after every step, each on a kept ending
  qcon::QconConfig e = u;
  e.replay.ending_updates = 3;
  qcon::QconAgent with_endings(e, 8), without(u, 8);
  Eigen::VectorXd a(2), b(2), finish(2);
  a << 0.1, 0.2;
  b << 0.2, 0.2;
  finish << 0.9, 0.9;
  for (int k = 0; k < 4; ++k) {
    with_endings.learn({a, k % 4, 0.0, b, false});
    without.learn({a, k % 4, 0.0, b, false});
  }
  CHECK(with_endings.state().nets == without.state().nets && with_endings.state().updates == 4 * 6);
  const Eigen::VectorXd before_ending = with_endings.q_values(b);
  with_endings.learn({b, 1, 1.0, finish, true});
  CHECK(with_endings.state().updates == 4 * 6 + 1 + 5 + 3);
  CHECK(with_endings.memory().endings.size() == 1 && with_endings.memory().endings[0].terminal);
  with_endings.learn({a, 2, 0.0, b, false});
  CHECK(with_endings.state().updates == 4 * 6 + 2 * (1 + 5 + 3) && with_endings.memory().endings.size() == 1);
  // the ending's reward drawn again: its value moved towards +1 further than one plain step would move it
  without.learn({b, 1, 1.0, finish, true});
  without.learn({a, 2, 0.0, b, false});
  CHECK(with_endings.q_values(b)[1] - before_ending[1] > without.q_values(b)[1] - before_ending[1]);
  qcon::QconConfig bad = plane_config();
  bad.replay.capacity = 0;
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = plane_config();
  bad.replay.updates = 65;
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = u;
  bad.replay.ending_updates = 65;
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = plane_config();
  bad.replay.enabled = true;
  bad.replay.ending_updates = 1;  // Lin's lessons have no ring of endings
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = plane_afterstate_config();
  bad.afterstate.offsets.pop_back();
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = plane_afterstate_config();
  bad.afterstate.ranges[1].input = 2;
  CHECK_THROWS(qcon::Error, bad.validate());
  bad = plane_config();
  bad.afterstate.offsets = plane_afterstate_config().afterstate.offsets;
  CHECK_THROWS(qcon::Error, bad.validate());
}

}  // namespace

// advantage learning's target is V(s) + (r + gamma V(s') - V(s)) / k (Baird 1995): the TD error learn() reports
// matches it computed from the Q values before the update; k = 1 is the Q-learning target
TEST_CASE(advantage_learning_target) {
  for (const double k : {1.0, 0.5, 0.1}) {
    qcon::QconConfig c = plane_config();
    c.advantage_scale = k;
    qcon::QconAgent agent(c, 3);
    Eigen::VectorXd s(2), next(2);
    s << 0.3, -0.2;
    next << 0.35, -0.1;
    const Eigen::VectorXd q = agent.q_values(s);
    const double future = agent.q_values(next).maxCoeff();
    const double reward = -0.25;
    const double td = agent.learn({s, 2, reward, next, false});
    const double value = q.maxCoeff();
    const double target = k == 1.0 ? reward + c.discount * future : value + (reward + c.discount * future - value) / k;
    CHECK(std::abs(td - (target - q[2])) < 1e-12);
  }
  qcon::QconConfig bad = plane_config();
  bad.advantage_scale = 0.0;
  CHECK_THROWS(qcon::Error, bad.validate());
  // a learning rate far too high makes the nets' outputs overflow: reported as divergence, not as a bad argument
  qcon::QconConfig wild = plane_config();
  wild.learning_rate = 100.0;
  qcon::QconAgent agent(wild, 1);
  examples::PlaneEnvironment env;
  qcon::TrainerConfig t;
  t.trials = 2000;
  t.max_steps = 50;
  t.evaluation.every = 0;
  CHECK_THROWS(qcon::Divergence, qcon::train(env, agent, t));
}

// Polyak averaging: after every update the averaged nets move by rate towards the nets being trained; those learn
// exactly as without averaging (the average never feeds back), exploring follows them, and greedy play and
// q_values read the average
TEST_CASE(policy_average_follows_the_nets) {
  qcon::QconConfig plain = plane_afterstate_config();
  plain.exploration = qcon::Exploration::epsilon_greedy;
  plain.epsilon = 0.2;
  qcon::QconConfig averaged = plain;
  averaged.policy_average.enabled = true;
  averaged.policy_average.rate = 0.1;
  for (const bool replay : {false, true}) {
    plain.replay.enabled = averaged.replay.enabled = replay;
    plain.replay.kind = averaged.replay.kind = qcon::ReplayKind::uniform;
    plain.replay.capacity = averaged.replay.capacity = 50;
    plain.replay.updates = averaged.replay.updates = 2;
    qcon::QconAgent a(plain, 4), b(averaged, 4);
    qcon::Rng ra(9), rb(9), draws(10);
    double worst = 0.0, lag = 0.0;
    for (int i = 0; i < 300; ++i) {
      Eigen::VectorXd s(2), next(2);
      s << draws.uniform(-1, 1), draws.uniform(-1, 1);
      next << draws.uniform(-1, 1), draws.uniform(-1, 1);
      const int action = a.explore(s, ra);
      CHECK(b.explore(s, rb) == action);
      const std::vector<qcon::NetParams> previous = b.state().averaged_nets;
      const qcon::Transition t{s, action, draws.uniform(-1, 0), next, i % 13 == 0};
      a.learn(t);
      b.learn(t);
      const qcon::NetParams& now = b.state().nets[0];
      const qcon::NetParams& average = b.state().averaged_nets[0];
      if (!replay) {
        for (std::size_t l = 0; l < now.weights.size(); ++l) {
          const Eigen::MatrixXd want = previous[0].weights[l] + 0.1 * (now.weights[l] - previous[0].weights[l]);
          worst = std::max(worst, (average.weights[l] - want).cwiseAbs().maxCoeff());
          const Eigen::VectorXd bias = previous[0].biases[l] + 0.1 * (now.biases[l] - previous[0].biases[l]);
          worst = std::max(worst, (average.biases[l] - bias).cwiseAbs().maxCoeff());
        }
      }
      lag = std::max(lag, std::abs(b.q_values(s)[0] - a.q_values(s)[0]));
      CHECK(b.greedy(s) == qcon::select_greedy(b.q_values(s)));
    }
    CHECK(a.state().nets[0] == b.state().nets[0]);
    CHECK(worst <= 1e-15);
    CHECK(lag > 1e-6);  // the average lags behind the nets, so greedy play does read it
  }
  // a saved state must hold the averaged nets exactly when the config averages
  const qcon::QconAgent with(averaged, 1), without(plain, 1);
  CHECK_THROWS(qcon::Error, qcon::QconAgent(averaged, without.state()));
  CHECK_THROWS(qcon::Error, qcon::QconAgent(plain, with.state()));
  for (const double rate : {0.0, 1.5, std::nan("")}) {
    qcon::QconConfig bad = averaged;
    bad.policy_average.rate = rate;
    CHECK_THROWS(qcon::Error, bad.validate());
  }
}

// the bias-corrected average is the exponentially weighted mean of the nets after each update: after n updates
// sum_k (1 - r)^(n - k) w_k / sum_k (1 - r)^(n - k), the initial nets weighing nothing (the first update's nets are
// the average), where the uncorrected one still holds (1 - r)^n of them
TEST_CASE(corrected_policy_average_forgets_the_initial_nets) {
  qcon::QconConfig c = plane_afterstate_config();
  c.policy_average.enabled = true;
  c.policy_average.rate = 0.3;
  c.policy_average.corrected = true;
  c.replay.enabled = false;  // one update per transition
  qcon::QconConfig uncorrected = c;
  uncorrected.policy_average.corrected = false;
  qcon::QconAgent a(c, 5), b(uncorrected, 5);
  const qcon::NetParams initial = a.state().nets[0];
  qcon::Rng draws(3);
  std::vector<qcon::NetParams> nets;
  for (int n = 1; n <= 6; ++n) {
    Eigen::VectorXd s(2), next(2);
    s << draws.uniform(-1, 1), draws.uniform(-1, 1);
    next << draws.uniform(-1, 1), draws.uniform(-1, 1);
    const qcon::Transition t{s, n % 4, draws.uniform(-1, 0), next, false};
    a.learn(t);
    b.learn(t);
    nets.push_back(a.state().nets[0]);
    double worst = 0.0, weights = 0.0;
    for (int k = 1; k <= n; ++k) weights += std::pow(0.7, n - k);
    for (std::size_t l = 0; l < initial.weights.size(); ++l) {
      Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(initial.weights[l].rows(), initial.weights[l].cols());
      for (int k = 1; k <= n; ++k)
        mean += std::pow(0.7, n - k) / weights * nets[static_cast<std::size_t>(k - 1)].weights[l];
      worst = std::max(worst, (a.state().averaged_nets[0].weights[l] - mean).cwiseAbs().maxCoeff());
      // uncorrected: (1 - r)^n of the initial nets are left
      const Eigen::MatrixXd left = b.state().averaged_nets[0].weights[l] - (1.0 - std::pow(0.7, n)) * mean;
      CHECK((left - std::pow(0.7, n) * initial.weights[l]).cwiseAbs().maxCoeff() <= 1e-12);
    }
    CHECK(worst <= 1e-12);
  }
}

// a teacher's actions replace the learner's choices in the trials it takes: a teacher that plays action 2 in even
// trials is seen in every step of those, the odd trials are the learner's own choices, and an action out of range
// is refused
TEST_CASE(teacher_lessons) {
  examples::PlaneEnvironment env;
  qcon::QconAgent agent(plane_config(), 3);
  qcon::TrainerConfig t;
  t.trials = 40;
  t.max_steps = 20;
  t.evaluation.every = 0;
  t.teacher = [](long long trial, const Eigen::VectorXd&) -> std::optional<int> {
    if (trial % 2 == 0) return 2;
    return std::nullopt;
  };
  int taught_steps = 0, other_steps = 0, others_choosing_2 = 0;
  qcon::TrainerCallbacks cb;
  cb.on_step = [&](const qcon::StepInfo& s) {
    if (s.trial % 2 == 0) {
      taught_steps += 1;
      CHECK(s.action == 2);
    } else {
      other_steps += 1;
      others_choosing_2 += s.action == 2 ? 1 : 0;
    }
  };
  qcon::train(env, agent, t, cb);
  std::printf("teacher: %d taught steps, %d of the learner's own %d steps chose the teacher's action\n", taught_steps,
              others_choosing_2, other_steps);
  CHECK(taught_steps > 0 && other_steps > 0);
  CHECK(others_choosing_2 < other_steps);  // the learner's own trials are its own choices
  qcon::TrainerConfig bad = t;
  bad.teacher = [](long long, const Eigen::VectorXd&) -> std::optional<int> { return 9; };
  CHECK_THROWS(qcon::Error, qcon::train(env, agent, bad));
}

// a run killed after a checkpoint and resumed from its text ends bit for bit where the run without the kill ends:
// uniform replay with target nets and epsilon-greedy, and Lin's lessons with persistent exploration
TEST_CASE(checkpoints_resume_bit_for_bit) {
  qcon::QconConfig uniform = plane_afterstate_config();
  uniform.replay.enabled = true;
  uniform.replay.kind = qcon::ReplayKind::uniform;
  uniform.replay.capacity = 500;
  uniform.replay.updates = 2;
  uniform.replay.ending_updates = 2;  // the ring of trial endings is part of what a checkpoint keeps
  uniform.target.enabled = true;
  uniform.target.sync_interval = 97;
  uniform.exploration = qcon::Exploration::epsilon_greedy;
  uniform.policy_average.enabled = true;  // the averaged nets are part of what a checkpoint keeps
  uniform.policy_average.rate = 0.05;
  qcon::QconConfig lessons = plane_config();
  lessons.replay.enabled = true;
  lessons.replay.lessons = 3;
  lessons.exploration = qcon::Exploration::epsilon_persistent;
  lessons.persistence = 5;
  for (const qcon::QconConfig& config : {uniform, lessons}) {
    qcon::TrainerConfig t;
    t.trials = 120;
    t.max_steps = 50;
    t.seed = 11;
    t.evaluation.every = 10;
    t.evaluation.starts = 3;
    t.checkpoint_every = 25;
    examples::PlaneEnvironment env;
    qcon::QconAgent whole(config, 3);
    const qcon::TrainingSummary all = qcon::train(env, whole, t);
    // the killed run: checkpoints at 25 and 50, dies in trial 61
    std::string saved;
    qcon::QconAgent killed(config, 3);
    qcon::TrainerCallbacks cb;
    cb.on_checkpoint = [&](const qcon::TrainerProgress& p) {
      saved = qcon::format_checkpoint(p, killed, {{"run", "plane"}}, {{"rows", "a b"}, {}});
    };
    cb.stop = [](const qcon::TrialInfo& i) { return i.trial == 60; };
    CHECK(qcon::train(env, killed, t, cb).trials == 61);
    qcon::TrainingCheckpoint c = qcon::parse_checkpoint(saved, "run.ckpt");
    CHECK(c.progress.trials == 50 && c.agent.state().trial == 50);
    CHECK(c.metadata.size() == 1 && c.metadata[0].second == "plane");
    CHECK(c.payload.size() == 2 && c.payload[0].size() == 2 && c.payload[0][1] == "a b" && c.payload[1].empty());
    CHECK(qcon::format_checkpoint(c.progress, c.agent, c.metadata, c.payload) == saved);  // exact round trip
    t.resume = c.progress;
    examples::PlaneEnvironment fresh;
    const qcon::TrainingSummary rest = qcon::train(fresh, c.agent, t);
    CHECK(qcon::format_agent(c.agent) == qcon::format_agent(whole));
    CHECK(rest.steps == all.steps && rest.trials == all.trials);
    CHECK(rest.first_success_trial == all.first_success_trial && rest.all_passed_after == all.all_passed_after);
    CHECK(rest.evaluations.size() == 7);  // those after trial 50
    // resuming without the memories diverges: the check above can fail
    t.resume = qcon::parse_checkpoint(saved, "run.ckpt").progress;
    qcon::QconAgent from_saved = qcon::parse_checkpoint(saved, "run.ckpt").agent;
    qcon::QconAgent without(config, from_saved.state());
    qcon::train(fresh, without, t);
    CHECK(qcon::format_agent(without) != qcon::format_agent(whole));
  }
  // a checkpoint of two moments, a resume point past the cap, and damage are refused
  qcon::QconAgent agent(plane_config(), 1);
  CHECK_THROWS(qcon::Error, qcon::format_checkpoint({3, 0, -1, -1, {1, 2, 3, 4}}, agent, {}, {}));
  qcon::TrainerConfig past;
  past.trials = 10;
  past.resume = qcon::TrainerProgress{10, 0, -1, -1, {1, 2, 3, 4}};
  examples::PlaneEnvironment env;
  CHECK_THROWS(qcon::Error, qcon::train(env, agent, past));
  const std::string text = qcon::format_checkpoint({0, 0, -1, -1, {1, 2, 3, 4}}, agent, {}, {});
  std::string flipped = text;
  flipped[flipped.find("trainer 0") + 8] = '1';
  CHECK_THROWS(qcon::Error, qcon::parse_checkpoint(flipped, "x"));
  CHECK_THROWS(qcon::Error, qcon::parse_checkpoint(text.substr(0, text.size() / 2), "x"));
}

TEST_MAIN("test_qlearning")
