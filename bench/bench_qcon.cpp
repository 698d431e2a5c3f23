// Learning speed: one forward + backward + update of a 6-10-1 net per sample, and a full QCON step of the
// thesis's agent (4 nets of 6-10-1: Q(s', .) for the target, one net trained, then Boltzmann over Q(s, .)).
#include <qcon/qcon.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// inputs drawn beforehand so the timing holds only the net's work
std::vector<Eigen::VectorXd> random_states(int count, qcon::Rng& rng) {
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd s(6);
    for (Eigen::Index k = 0; k < 6; ++k) s[k] = rng.uniform(-1.0, 1.0);
    out.push_back(s);
  }
  return out;
}

double ns_per_net_update(const std::vector<Eigen::VectorXd>& states, int samples) {
  qcon::NetShape shape;  // 6-10-1, Lin's hidden units, linear output
  qcon::Rng rng(1);
  qcon::NetParams p = qcon::random_params(shape, 0.5, rng);
  qcon::NetScratch scratch(shape);
  double sink = 0.0;
  std::size_t next = 0;
  const auto start = clock_type::now();
  for (int i = 0; i < samples; ++i) {
    // a power-of-two ring of inputs: a mask, not a division, picks the next one
    const auto& s = states[next];
    next = (next + 1) & (states.size() - 1);
    sink += qcon::train_sample(shape, p, s, 0, 0.25 * s[0], 0.05, scratch);
  }
  const double ns = std::chrono::duration<double, std::nano>(clock_type::now() - start).count() / samples;
  if (sink == 12345.678) std::printf(" ");
  return ns;
}

double ns_per_qcon_step(const std::vector<Eigen::VectorXd>& states, int steps) {
  qcon::QconConfig config;  // the thesis's agent
  qcon::QconAgent agent(config, 1);
  qcon::Rng rng(2);
  qcon::Transition t;
  t.state = states[0];
  t.action = 0;
  std::size_t next = 1;
  const auto start = clock_type::now();
  for (int i = 0; i < steps; ++i) {
    t.next_state = states[next];
    next = (next + 1) & (states.size() - 1);
    t.reward = (i % 97 == 0) ? -1.0 : 0.0;
    t.terminal = i % 97 == 0;
    agent.learn(t);
    t.state.swap(t.next_state);
    t.action = agent.explore(t.state, rng);
  }
  return std::chrono::duration<double, std::nano>(clock_type::now() - start).count() / steps;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
  const int samples = argc > 2 ? std::atoi(argv[2]) : 1000000;
  if (repeats < 1 || samples < 1000) {
    std::fprintf(stderr, "usage: bench_qcon [REPEATS >= 1] [SAMPLES >= 1000]\n");
    return 2;
  }
  qcon::Rng rng(3);
  const auto states = random_states(1024, rng);  // a power of two (see the rings above)
  std::vector<double> net, step;
  for (int r = 0; r < repeats; ++r) {
    net.push_back(ns_per_net_update(states, samples));
    step.push_back(ns_per_qcon_step(states, samples / 4));
  }
  std::printf("6-10-1 net, forward + backward + update: median %.1f ns per sample (min %.1f, max %.1f) over %d runs\n",
              median(net), *std::min_element(net.begin(), net.end()), *std::max_element(net.begin(), net.end()),
              repeats);
  std::printf("QCON step (4 nets forward on s', 1 trained, 4 forward + Boltzmann on s): median %.1f ns\n",
              median(step));
  return 0;
}
