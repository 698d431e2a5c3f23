// Learning speed: one forward + backward + update of a 6-10-1 net per sample, beside a plain fixed-size Eigen net
// of the same arithmetic (measured alternately, the ratio printed), the default learner's 6-40-1 tanh net, and a
// full QCON step of the thesis's agent (4 nets of 6-10-1: Q(s', .) for the target, one net trained, then Boltzmann
// over Q(s, .)); the 6-40-1 net also with the four-wide (AVX2) loops switched off, alternately, the ratio printed.
#include <qcon/qcon.hpp>

#include "wide_kernels.hpp"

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

// ns per call of train(state) -> prediction over samples calls on a power-of-two ring of states (a mask, not a
// division, picks the next one); the predictions are summed so that the work cannot be optimised away
template <class State, class Train>
double ns_per_sample(const std::vector<State>& states, int samples, Train&& train) {
  double sink = 0.0;
  std::size_t next = 0;
  const auto start = clock_type::now();
  for (int i = 0; i < samples; ++i) {
    sink += train(states[next]);
    next = (next + 1) & (states.size() - 1);
  }
  const double ns = std::chrono::duration<double, std::nano>(clock_type::now() - start).count() / samples;
  if (sink == 12345.678) std::printf(" ");
  return ns;
}

double ns_per_net_update(const std::vector<Eigen::VectorXd>& states, int samples, const qcon::NetShape& shape) {
  qcon::Rng rng(1);
  qcon::NetParams p = qcon::random_params(shape, 0.5, rng);
  qcon::NetScratch scratch(shape);
  return ns_per_sample(states, samples, [&](const Eigen::VectorXd& s) {
    return qcon::train_sample(shape, p, s, 0, 0.25 * s[0], 0.05, scratch);
  });
}

// the peer: the same 6-10-1 net (Lin's units f(x) = 1/(1+e^-x) - 0.5, a linear output, one SGD step per sample)
// written the plain way with Eigen's fixed-size matrices and its vectorised exp
struct EigenNet {
  Eigen::Matrix<double, 10, 6> w1;
  Eigen::Matrix<double, 10, 1> b1;
  Eigen::Matrix<double, 1, 10> w2;
  double b2 = 0.0;

  double train(const Eigen::Matrix<double, 6, 1>& x, double target, double eta) {
    const Eigen::Array<double, 10, 1> h = (1.0 + (-(w1 * x + b1)).array().exp()).inverse() - 0.5;
    const double y = w2 * h.matrix() + b2;
    const double e = target - y;
    const Eigen::Matrix<double, 10, 1> dh = (w2.transpose().array() * e * (0.5 + h) * (0.5 - h)).matrix();
    w2 += (eta * e) * h.matrix().transpose();
    b2 += eta * e;
    w1 += (eta * dh) * x.transpose();
    b1 += eta * dh;
    return y;
  }
};

double ns_per_eigen_update(const std::vector<Eigen::VectorXd>& states, int samples) {
  qcon::Rng rng(1);
  EigenNet net;
  for (Eigen::Index r = 0; r < 10; ++r) {
    for (Eigen::Index c = 0; c < 6; ++c) net.w1(r, c) = rng.uniform(-0.5, 0.5);
  }
  for (Eigen::Index r = 0; r < 10; ++r) net.b1[r] = rng.uniform(-0.5, 0.5);
  for (Eigen::Index c = 0; c < 10; ++c) net.w2[c] = rng.uniform(-0.5, 0.5);
  net.b2 = rng.uniform(-0.5, 0.5);
  const std::vector<Eigen::Matrix<double, 6, 1>> fixed(states.begin(), states.end());
  return ns_per_sample(fixed, samples,
                       [&](const Eigen::Matrix<double, 6, 1>& s) { return net.train(s, 0.25 * s[0], 0.05); });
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
  qcon::NetShape thesis_net;                     // 6-10-1, Lin's hidden units, linear output
  qcon::NetShape default_net;                    // the default learner's: 6-40-1, tanh hidden units, linear output
  default_net.sizes = {6, 40, 1};
  default_net.hidden = qcon::Activation::tanh;
  std::vector<double> net, eigen, ratio, wide, pairs, width_ratio, step;
  const bool has_wide = qcon::detail::use_wide_kernels(true);
  for (int r = 0; r < repeats; ++r) {
    // ours and the peer alternately, so both see the same machine load; the ratio is taken per repeat
    net.push_back(ns_per_net_update(states, samples, thesis_net));
    eigen.push_back(ns_per_eigen_update(states, samples));
    ratio.push_back(net.back() / eigen.back());
    wide.push_back(ns_per_net_update(states, samples / 4, default_net));
    if (has_wide) {
      qcon::detail::use_wide_kernels(false);
      pairs.push_back(ns_per_net_update(states, samples / 4, default_net));
      qcon::detail::use_wide_kernels(true);
      width_ratio.push_back(wide.back() / pairs.back());
    }
    step.push_back(ns_per_qcon_step(states, samples / 4));
  }
  std::printf("6-10-1 net, forward + backward + update: median %.1f ns per sample (min %.1f, max %.1f) over %d runs\n",
              median(net), *std::min_element(net.begin(), net.end()), *std::max_element(net.begin(), net.end()),
              repeats);
  std::printf("the same net in plain fixed-size Eigen:  median %.1f ns per sample (min %.1f, max %.1f)\n",
              median(eigen), *std::min_element(eigen.begin(), eigen.end()),
              *std::max_element(eigen.begin(), eigen.end()));
  std::printf("ours / Eigen: median %.3f (min %.3f, max %.3f; below 1: ours is faster)\n", median(ratio),
              *std::min_element(ratio.begin(), ratio.end()), *std::max_element(ratio.begin(), ratio.end()));
  std::printf("6-40-1 tanh net (the default learner's): median %.1f ns per sample%s\n", median(wide),
              has_wide ? ", four-wide loops (AVX2)" : " (no AVX2 here: pair loops)");
  if (has_wide) {
    std::printf("the same with the pair loops (SSE2):      median %.1f ns per sample\n", median(pairs));
    std::printf("four-wide / pairs: median %.3f (min %.3f, max %.3f; the same bits either way)\n", median(width_ratio),
                *std::min_element(width_ratio.begin(), width_ratio.end()),
                *std::max_element(width_ratio.begin(), width_ratio.end()));
  }
  std::printf("QCON step (4 nets forward on s', 1 trained, 4 forward + Boltzmann on s): median %.1f ns\n",
              median(step));
  return 0;
}
