// Exploration and its schedules against their formulas: Boltzmann and relative Boltzmann frequencies, epsilon-greedy
// annealed and persistent, temperature and learning-rate schedules.
#include "check.hpp"
#include "plane_environment.hpp"

#include <qcon/qcon.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

qcon::QconConfig plane_config() { return examples::plane_qcon_config(); }

}  // namespace

TEST_CASE(boltzmann_frequencies) {
  const Eigen::Vector4d q(0.1, 0.5, -0.2, 0.3);
  const double T = 0.3;
  Eigen::Vector4d p;
  qcon::boltzmann_probabilities(q, T, p);
  // the formula, written out
  double z = 0.0;
  for (int i = 0; i < 4; ++i) z += std::exp(q[i] / T);
  for (int i = 0; i < 4; ++i) CHECK_NEAR(p[i], std::exp(q[i] / T) / z, 1e-15);
  qcon::Rng rng(2024);
  Eigen::Vector4d counts = Eigen::Vector4d::Zero();
  const int draws = 100000;
  for (int k = 0; k < draws; ++k) counts[qcon::select_boltzmann(q, T, rng)] += 1.0;
  const Eigen::Vector4d f = counts / draws;
  std::printf("boltzmann: p = [%.4f %.4f %.4f %.4f], frequencies over 100k = [%.4f %.4f %.4f %.4f]\n", p[0], p[1], p[2],
              p[3], f[0], f[1], f[2], f[3]);
  for (int i = 0; i < 4; ++i) CHECK(std::abs(f[i] - p[i]) <= 0.01 * p[i] + 1e-3);

  // tiny temperatures and huge values neither overflow nor divide by zero: the greedy action gets everything
  qcon::boltzmann_probabilities(q, 1e-300, p);
  CHECK(p[1] == 1.0 && p[0] < 1e-300 && p.allFinite());
  const Eigen::Vector2d big(1e300, -1e300);
  Eigen::Vector2d pb;
  qcon::boltzmann_probabilities(big, 1.0, pb);
  CHECK(pb[0] == 1.0 && pb.allFinite());
  for (int k = 0; k < 100; ++k) CHECK(qcon::select_boltzmann(q, 1e-300, rng) == 1);
  CHECK_THROWS(qcon::Error, qcon::select_boltzmann(q, 0.0, rng));
  // epsilon-greedy: epsilon 0 is greedy, epsilon 1 uniform
  for (int k = 0; k < 100; ++k) CHECK(qcon::select_epsilon_greedy(q, 0.0, rng) == 1);
  counts.setZero();
  for (int k = 0; k < draws; ++k) counts[qcon::select_epsilon_greedy(q, 1.0, rng)] += 1.0;
  for (int i = 0; i < 4; ++i) CHECK_NEAR(counts[i] / draws, 0.25, 0.01);
}

TEST_CASE(schedules) {
  qcon::TemperatureSchedule linear;  // the thesis: 1 down to 0.0002 by 0.001 per trial
  CHECK_NEAR(linear.temperature(0), 1.0, 1e-15);
  CHECK_NEAR(linear.temperature(500), 0.5, 1e-12);
  CHECK_NEAR(linear.temperature(999), 0.001, 1e-12);
  CHECK_NEAR(linear.temperature(1000), 0.0002, 1e-15);
  CHECK_NEAR(linear.temperature(100000), 0.0002, 1e-15);
  qcon::TemperatureSchedule e;
  e.kind = qcon::ScheduleKind::exponential;
  e.factor = 0.99;
  CHECK_NEAR(e.temperature(100), std::pow(0.99, 100), 1e-12);
  CHECK_NEAR(e.temperature(1000000), 0.0002, 1e-15);
  qcon::TemperatureSchedule c;
  c.kind = qcon::ScheduleKind::constant;
  c.start = 0.3;
  CHECK_NEAR(c.temperature(12345), 0.3, 0.0);
  qcon::TemperatureSchedule bad;
  bad.end = 2.0;
  CHECK_THROWS(qcon::Error, bad.validate());
}

// epsilon-persistent: run lengths follow P(n) = (1/n^2) / sum_{k <= L} 1/k^2; steps alternate a geometric number of
// greedy steps (mean (1 - eps) / eps) with one run, so a share E[n] / (E[n] + (1 - eps) / eps) of steps is random,
// 3/4 of them off the greedy action (four actions); a persistence of 0 is refused
TEST_CASE(epsilon_persistent_runs) {
  const int longest = 20;
  double norm = 0.0, mean = 0.0;
  for (int n = 1; n <= longest; ++n) {
    norm += 1.0 / (n * n);
    mean += 1.0 / n;
  }
  mean /= norm;
  qcon::Rng draws(5);
  int ones = 0, too_long = 0;
  double total = 0.0;
  const int count = 200000;
  for (int k = 0; k < count; ++k) {
    const int n = qcon::draw_run_length(longest, draws);
    ones += n == 1 ? 1 : 0;
    too_long += (n < 1 || n > longest) ? 1 : 0;
    total += n;
  }
  std::printf("run lengths: P(1) %.4f (expected %.4f), mean %.4f (expected %.4f)\n", double(ones) / count, 1.0 / norm,
              total / count, mean);
  CHECK(too_long == 0);
  CHECK(std::abs(double(ones) / count - 1.0 / norm) < 0.005);
  CHECK(std::abs(total / count - mean) < 0.03);
  CHECK_THROWS(qcon::Error, qcon::draw_run_length(0, draws));

  qcon::QconConfig c = plane_config();
  c.exploration = qcon::Exploration::epsilon_persistent;
  c.epsilon = 0.2;
  c.persistence = longest;
  qcon::QconAgent agent(c, 2);
  Eigen::VectorXd s(2);
  s << 0.2, -0.4;
  const int best = agent.greedy(s);
  qcon::Rng rng(11);
  int off = 0, repeats = 0, previous = -1;
  const int steps = 1000000;
  for (int k = 0; k < steps; ++k) {
    const int a = agent.explore(s, rng);
    off += a != best ? 1 : 0;
    repeats += (a != best && a == previous) ? 1 : 0;
    previous = a;
  }
  const double expected = 0.75 * mean / (mean + (1.0 - c.epsilon) / c.epsilon);
  std::printf("epsilon-persistent: %.4f off-greedy (expected %.4f), %d repeated off-greedy picks\n",
              double(off) / steps, expected, repeats);
  CHECK(std::abs(double(off) / steps - expected) < 0.006);
  CHECK(repeats > off / 4);
  qcon::QconConfig bad = c;
  bad.persistence = 0;
  CHECK_THROWS(qcon::Error, bad.validate());
}

// epsilon-annealed: epsilon-greedy whose epsilon is the schedule's value of the trial (0.5 at trial 0, 0.1 from
// trial 40 with a step of 0.01): the share of non-greedy picks is 3/4 of it; a schedule above 1 is refused
TEST_CASE(epsilon_annealed_frequencies) {
  qcon::QconConfig c = plane_config();
  c.exploration = qcon::Exploration::epsilon_annealed;
  c.schedule.kind = qcon::ScheduleKind::linear;
  c.schedule.start = 0.5;
  c.schedule.end = 0.1;
  c.schedule.step = 0.01;
  qcon::QconAgent agent(c, 2);
  Eigen::VectorXd s(2);
  s << 0.2, -0.4;
  const int best = agent.greedy(s);
  qcon::Rng rng(11);
  auto off_greedy = [&] {
    int n = 0;
    for (int k = 0; k < 40000; ++k) n += agent.explore(s, rng) != best ? 1 : 0;
    return n / 40000.0;
  };
  const double early = off_greedy();
  for (int k = 0; k < 40; ++k) agent.end_trial();
  const double late = off_greedy();
  std::printf("epsilon-annealed: %.4f off-greedy at epsilon 0.5 (expected 0.375), %.4f at 0.1 (expected 0.075)\n",
              early, late);
  CHECK(std::abs(early - 0.375) < 0.01);
  CHECK(std::abs(late - 0.075) < 0.005);
  qcon::QconConfig bad = c;
  bad.schedule.start = 1.5;
  CHECK_THROWS(qcon::Error, bad.validate());
}

// relative Boltzmann: the distribution of exp((Q - max Q) / (T (max Q - min Q))), the same whatever the Q values'
// scale and offset, uniform when they are all equal
TEST_CASE(relative_boltzmann_frequencies) {
  Eigen::VectorXd q(4);
  q << -0.20, 0.05, -0.90, -0.40;
  const double T = 0.3, spread = 0.95;
  Eigen::VectorXd p(4);
  qcon::boltzmann_probabilities(q, T * spread, p);
  const int draws = 100000;
  auto frequencies = [&](const Eigen::VectorXd& values, std::uint64_t seed) {
    qcon::Rng rng(seed);
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(4);
    for (int k = 0; k < draws; ++k) counts[qcon::select_boltzmann_relative(values, T, rng)] += 1.0;
    return Eigen::VectorXd(counts / draws);
  };
  const Eigen::VectorXd f = frequencies(q, 5);
  // ten times larger Q values shifted by 3 are drawn from the same distribution
  const Eigen::VectorXd scaled = frequencies((10.0 * q.array() + 3.0).matrix(), 5);
  std::printf("relative boltzmann: p = [%.4f %.4f %.4f %.4f], frequencies = [%.4f %.4f %.4f %.4f]\n", p[0], p[1], p[2],
              p[3], f[0], f[1], f[2], f[3]);
  for (int i = 0; i < 4; ++i) {
    CHECK(std::abs(f[i] - p[i]) < 0.01 * p[i] + 0.001);
    CHECK(std::abs(scaled[i] - p[i]) < 0.01 * p[i] + 0.001);
  }
  const Eigen::VectorXd flat = frequencies(Eigen::VectorXd::Constant(4, -0.3), 6);
  for (int i = 0; i < 4; ++i) CHECK(std::abs(flat[i] - 0.25) < 0.01);
  qcon::Rng rng(1);
  CHECK_THROWS(qcon::Error, qcon::select_boltzmann_relative(q, 0.0, rng));
}

// a learning-rate schedule sets each trial's backprop step: trial k learns at max(end, start factor^k), and an
// update's size follows it (the same transition moves Q by less at a smaller rate)
TEST_CASE(learning_rate_schedules) {
  qcon::QconConfig c = plane_config();
  c.learning_rate_schedule = qcon::TemperatureSchedule{qcon::ScheduleKind::exponential, 0.2, 0.05, 0.0, 0.5};
  qcon::QconAgent agent(c, 2);
  const double expected[] = {0.2, 0.1, 0.05, 0.05};
  for (double rate : expected) {
    CHECK(agent.learning_rate() == rate);
    agent.end_trial();
  }
  qcon::Transition t{Eigen::Vector2d(0.3, 0.4), 1, 1.0, Eigen::Vector2d(0.3, 0.5), true};
  const auto moved = [&](const qcon::QconConfig& config) {
    qcon::QconAgent a(config, 7);
    for (int k = 0; k < 3; ++k) a.end_trial();
    const double before = a.q_values(t.state)[1];
    a.learn(t);
    return std::abs(a.q_values(t.state)[1] - before);
  };
  qcon::QconConfig fixed = plane_config();
  fixed.learning_rate = 0.2;
  CHECK(moved(c) < 0.5 * moved(fixed));
  qcon::QconConfig bad = c;
  bad.learning_rate_schedule->end = 0.3;  // above its start
  CHECK_THROWS(qcon::Error, qcon::QconAgent(bad, 1));
}

TEST_MAIN("test_exploration")
