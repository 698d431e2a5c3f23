// Nets: backprop gradients against central finite differences, XOR, a 1-D regression, no allocation per call.
#include "check.hpp"

#include <qcon/qcon.hpp>

#include "wide_kernels.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <vector>

namespace {
std::atomic<long> allocations{0};
}

// counts every allocation; the replaced operators pair malloc with free, which g++ cannot see through
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using qcon::Activation;

double loss(const qcon::NetShape& shape, const qcon::NetParams& p, const Eigen::VectorXd& x, const Eigen::VectorXd& t,
            qcon::NetScratch& scratch) {
  return 0.5 * (t - qcon::forward(shape, p, x, scratch)).squaredNorm();
}

// the descent direction from backprop equals -dE/dw by central differences, for every parameter
TEST_CASE(gradients_match_finite_differences) {
  const std::vector<std::vector<int>> shapes{{3, 5, 1}, {6, 10, 1}, {4, 7, 5, 3}, {2, 1}};
  const Activation all[] = {Activation::lin, Activation::logistic, Activation::symmetric, Activation::tanh,
                            Activation::linear};
  qcon::Rng rng(7);
  double worst = 0.0;
  int checked = 0;
  for (const auto& sizes : shapes) {
    for (Activation hidden : all) {
      for (Activation output : all) {
        qcon::NetShape shape;
        shape.sizes = sizes;
        shape.hidden = hidden;
        shape.output = output;
        shape.slope = 1.7;
        qcon::NetParams p = qcon::random_params(shape, 0.8, rng);
        qcon::NetScratch scratch(shape);
        Eigen::VectorXd x(shape.inputs()), t(shape.outputs());
        for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform(-1.0, 1.0);
        for (Eigen::Index i = 0; i < t.size(); ++i) t[i] = rng.uniform(-0.4, 0.4);
        const Eigen::VectorXd y = qcon::forward(shape, p, x, scratch);
        qcon::backpropagate(shape, p, t - y, scratch);
        qcon::NetParams direction = qcon::zero_params(shape);
        qcon::accumulate_descent(shape, scratch, direction);
        auto check = [&](double& w, double analytic) {
          // fourth-order central difference: truncation O(h^4), rounding about 1e-16 / h
          const double h = 1e-4;
          const double saved = w;
          auto at = [&](double v) {
            w = v;
            return loss(shape, p, x, t, scratch);
          };
          const double numeric =
              -(-at(saved + 2 * h) + 8 * at(saved + h) - 8 * at(saved - h) + at(saved - 2 * h)) / (12.0 * h);
          w = saved;
          // relative to the gradient's size, or to 1e-3 for smaller gradients, where rounding dominates
          const double scale = std::max({std::abs(numeric), std::abs(analytic), 1e-3});
          const double err = std::abs(numeric - analytic) / scale;
          worst = std::max(worst, err);
          ++checked;
          if (!(err < 1e-6)) {
            test::fail(
                __FILE__, __LINE__,
                "gradient mismatch: numeric " + std::to_string(numeric) + ", backprop " + std::to_string(analytic));
          }
        };
        for (std::size_t l = 0; l < p.weights.size(); ++l) {
          for (Eigen::Index i = 0; i < p.weights[l].size(); ++i)
            check(p.weights[l].data()[i], direction.weights[l].data()[i]);
          for (Eigen::Index i = 0; i < p.biases[l].size(); ++i) check(p.biases[l][i], direction.biases[l][i]);
        }
      }
    }
  }
  std::printf("gradients: %d parameters checked, worst relative difference %.2g\n", checked, worst);
}

// the activations are the stated formulas
TEST_CASE(activations_are_the_formulas) {
  for (double x : {-3.0, -0.5, 0.0, 0.7, 4.0}) {
    CHECK_NEAR(qcon::activate(Activation::lin, x, 1.0), 1.0 / (1.0 + std::exp(-x)) - 0.5, 1e-15);
    CHECK_NEAR(qcon::activate(Activation::logistic, x, 2.0), 1.0 / (1.0 + std::exp(-2.0 * x)), 1e-15);
    CHECK_NEAR(qcon::activate(Activation::symmetric, x, 1.0), (1.0 - std::exp(-x)) / (1.0 + std::exp(-x)), 1e-15);
    CHECK_NEAR(qcon::activate(Activation::tanh, x, 1.0), std::tanh(x), 1e-15);
    CHECK_NEAR(qcon::activate(Activation::linear, x, 1.0), x, 0.0);
  }
  // the net uses the same functions as the scalar ones
  qcon::NetShape shape;
  shape.sizes = {1, 1};
  shape.output = Activation::lin;
  qcon::NetParams p = qcon::zero_params(shape);
  p.weights[0](0, 0) = 1.0;
  qcon::NetScratch scratch(shape);
  Eigen::VectorXd x(1);
  x << 0.3;
  CHECK_NEAR(qcon::forward(shape, p, x, scratch)[0], qcon::activate(Activation::lin, 0.3, 1.0), 1e-15);
  // over the whole range, extremes included, the net's units (here two, computed as a pair) agree with the
  // formulas written with std::exp
  shape.sizes = {1, 2};
  p = qcon::zero_params(shape);
  p.weights[0] << 1.0, -1.0;
  qcon::NetScratch pair_scratch(shape);
  double worst = 0.0;
  for (Activation a : {Activation::lin, Activation::logistic}) {
    shape.output = a;
    shape.slope = a == Activation::logistic ? 1.7 : 1.0;
    for (double v = -50.0; v <= 50.0; v += 0.00731) {
      for (double input : {v, v * 30.0}) {
        x << input;
        const Eigen::VectorXd net = qcon::forward(shape, p, x, pair_scratch);
        const double offset = a == Activation::lin ? 0.5 : 0.0;
        worst = std::max(worst, std::abs(net[0] - (1.0 / (1.0 + std::exp(-shape.slope * input)) - offset)));
        worst = std::max(worst, std::abs(net[1] - (1.0 / (1.0 + std::exp(shape.slope * input)) - offset)));
      }
    }
  }
  // a NaN reaching a unit stays a NaN (a diverged net is never hidden behind finite outputs)
  x << std::nan("");
  CHECK(std::isnan(qcon::forward(shape, p, x, pair_scratch)[0]) &&
        std::isnan(qcon::forward(shape, p, x, pair_scratch)[1]));
  std::printf("activations: largest difference from the std::exp formulas over [-1500, 1500]: %.2g\n", worst);
  CHECK(worst <= 2.0 * std::numeric_limits<double>::epsilon());  // two units in the last place of 1
  // the tanh units (pairs, and an odd third unit) against std::tanh, tiny inputs and both infinities included
  shape.sizes = {1, 3};
  p = qcon::zero_params(shape);
  p.weights[0] << 1.0, -1.0, 0.5;
  qcon::NetScratch odd_scratch(shape);
  double worst_tanh = 0.0;
  for (Activation a : {Activation::symmetric, Activation::tanh}) {
    shape.output = a;
    const double c = a == Activation::symmetric ? 0.5 : 1.0;
    std::vector<double> inputs = {0.0, -0.0, 1e-300, -1e-300, 1e-12, -3e-9, HUGE_VAL, -HUGE_VAL};
    for (double v = -50.0; v <= 50.0; v += 0.00731) inputs.insert(inputs.end(), {v, v * 30.0, v * 1e-4});
    for (double input : inputs) {
      x << input;
      const Eigen::VectorXd net = qcon::forward(shape, p, x, odd_scratch);
      const double want[] = {std::tanh(c * input), std::tanh(-c * input), std::tanh(0.5 * c * input)};
      for (int k = 0; k < 3; ++k) worst_tanh = std::max(worst_tanh, std::abs(net[k] - want[k]));
    }
    x << std::nan("");
    CHECK(qcon::forward(shape, p, x, odd_scratch).array().isNaN().all());
  }
  std::printf("activations: largest difference of the tanh units from std::tanh: %.2g\n", worst_tanh);
  CHECK(worst_tanh <= 4.0 * std::numeric_limits<double>::epsilon());
}

// online backprop (Algorithm 1) learns XOR with Lin's units
TEST_CASE(learns_xor) {
  qcon::NetShape shape;
  shape.sizes = {2, 4, 1};
  shape.hidden = Activation::tanh;
  shape.output = Activation::lin;
  const double inputs[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  const double targets[4] = {-0.4, 0.4, 0.4, -0.4};
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    qcon::Rng rng(seed);
    qcon::NetParams p = qcon::random_params(shape, 0.5, rng);
    qcon::NetScratch scratch(shape);
    Eigen::VectorXd x(2);
    for (int epoch = 0; epoch < 5000; ++epoch) {
      for (int k = 0; k < 4; ++k) {
        x << inputs[k][0], inputs[k][1];
        qcon::train_sample(shape, p, x, 0, targets[k], 0.5, scratch);
      }
    }
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      x << inputs[k][0], inputs[k][1];
      worst = std::max(worst, std::abs(qcon::forward(shape, p, x, scratch)[0] - targets[k]));
    }
    if (worst < 0.1) ++solved;
  }
  std::printf("xor: solved from %d of 5 seeds\n", solved);
  CHECK(solved >= 4);
}

// a 1-D regression of sin(pi x) on [-1, 1] converges: the error falls by two orders of magnitude
TEST_CASE(regression_converges) {
  qcon::NetShape shape;
  shape.sizes = {1, 10, 1};
  shape.hidden = Activation::lin;
  shape.output = Activation::linear;
  qcon::Rng rng(3);
  qcon::NetParams p = qcon::random_params(shape, 0.5, rng);
  qcon::NetScratch scratch(shape);
  Eigen::VectorXd x(1);
  auto mse = [&] {
    double s = 0.0;
    for (int i = 0; i <= 100; ++i) {
      x << -1.0 + 0.02 * i;
      const double e = qcon::forward(shape, p, x, scratch)[0] - std::sin(std::numbers::pi * x[0]);
      s += e * e;
    }
    return s / 101.0;
  };
  const double before = mse();
  for (int i = 0; i < 400000; ++i) {
    x << rng.uniform(-1.0, 1.0);
    qcon::train_sample(shape, p, x, 0, std::sin(std::numbers::pi * x[0]), 0.05, scratch);
  }
  const double after = mse();
  std::printf("regression: mean squared error %.3g before, %.3g after\n", before, after);
  CHECK(after < 0.01 * before);
  CHECK(after < 0.005);
}

TEST_CASE(no_allocation_per_call) {
  qcon::NetShape shape;
  shape.sizes = {6, 10, 1};
  qcon::Rng rng(1);
  qcon::NetParams p = qcon::random_params(shape, 0.5, rng);
  qcon::NetScratch scratch(shape);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(6, 0.1);
  const long before = allocations.load();
  for (int i = 0; i < 1000; ++i) qcon::train_sample(shape, p, x, 0, 0.3, 0.1, scratch);
  CHECK(allocations.load() == before);

  qcon::QconConfig c;
  qcon::QconAgent agent(c, 5);
  qcon::Transition t;
  t.state = Eigen::VectorXd::Constant(6, 0.2);
  t.next_state = Eigen::VectorXd::Constant(6, -0.1);
  t.action = 2;
  const long agent_before = allocations.load();
  for (int i = 0; i < 1000; ++i) {
    agent.learn(t);
    t.action = agent.explore(t.state, rng);
  }
  CHECK(allocations.load() == agent_before);
}

TEST_CASE(same_seed_same_weights) {
  qcon::NetShape shape;
  qcon::Rng a(42), b(42), c(43);
  CHECK(qcon::random_params(shape, 0.5, a) == qcon::random_params(shape, 0.5, b));
  CHECK(!(qcon::random_params(shape, 0.5, a) == qcon::random_params(shape, 0.5, c)));
  qcon::Rng r(9);
  const qcon::NetParams p = qcon::random_params(shape, 0.25, r);
  for (const auto& w : p.weights) CHECK(w.cwiseAbs().maxCoeff() <= 0.25);
  CHECK_THROWS(qcon::Error, qcon::NetShape{{3}}.validate());
  CHECK_THROWS(qcon::Error, (qcon::NetShape{{3, 0, 1}}.validate()));
}

// the four-wide loops (AVX2, where the CPU has it) give the pair loops' bits: forward on every dispatched shape and
// others, inputs from tiny to overflowing and non-finite, and whole training runs compared weight by weight
TEST_CASE(wide_and_pair_kernels_agree) {
  if (!qcon::detail::use_wide_kernels(true)) {
    std::printf("kernels: this CPU has no AVX2; only the pair loops run\n");
    return;
  }
  const std::vector<std::vector<int>> shapes{{6, 10, 1}, {6, 20, 1},   {6, 40, 1}, {7, 13, 3},
                                             {5, 41, 2}, {3, 4, 5, 2}, {6, 12, 1}, {2, 1}};
  qcon::Rng rng(2026);
  long compared = 0, differing = 0;
  auto same = [&](double a, double b) {
    ++compared;
    if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b)) ++differing;
  };
  for (const auto& sizes : shapes) {
    for (Activation hidden : {Activation::tanh, Activation::symmetric, Activation::lin}) {
      qcon::NetShape shape{sizes};
      shape.hidden = hidden;
      shape.output = Activation::linear;
      qcon::NetParams wide = qcon::random_params(shape, 1.5, rng);
      qcon::NetParams pairs = wide;
      qcon::NetScratch a(shape), b(shape);
      Eigen::VectorXd x(sizes.front());
      for (int trial = 0; trial < 400; ++trial) {
        const double scale = trial % 5 == 0 ? 400.0 : (trial % 5 == 1 ? 1e-9 : 3.0);
        for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform(-scale, scale);
        if (trial == 7) x[0] = std::numeric_limits<double>::infinity();
        if (trial == 8) x[0] = -std::numeric_limits<double>::infinity();
        if (trial == 9) x[0] = std::numeric_limits<double>::quiet_NaN();
        qcon::detail::use_wide_kernels(true);
        const Eigen::VectorXd out_wide = qcon::forward(shape, wide, x, a);
        qcon::detail::use_wide_kernels(false);
        const Eigen::VectorXd out_pairs = qcon::forward(shape, pairs, x, b);
        for (Eigen::Index k = 0; k < out_wide.size(); ++k) same(out_wide[k], out_pairs[k]);
        if (trial < 10 || !x.allFinite()) continue;
        const double target = rng.uniform(-1.0, 1.0);
        qcon::detail::use_wide_kernels(true);
        qcon::train_sample(shape, wide, x, 0, target, 0.05, a);
        qcon::detail::use_wide_kernels(false);
        qcon::train_sample(shape, pairs, x, 0, target, 0.05, b);
      }
      for (std::size_t l = 0; l < wide.weights.size(); ++l) {
        for (Eigen::Index i = 0; i < wide.weights[l].size(); ++i)
          same(wide.weights[l].data()[i], pairs.weights[l].data()[i]);
        for (Eigen::Index i = 0; i < wide.biases[l].size(); ++i) same(wide.biases[l][i], pairs.biases[l][i]);
      }
    }
  }
  qcon::detail::use_wide_kernels(true);
  std::printf("kernels: %ld outputs and weights compared, four-wide against pairs, %ld differ\n", compared, differing);
  CHECK(compared > 10000);
  CHECK(differing == 0);
}

}  // namespace

TEST_MAIN("test_net")
