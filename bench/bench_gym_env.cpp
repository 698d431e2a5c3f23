// The C++ side of the Python module's speed table (bench/bench_python_env.py, docs/benchmarks.md): steps per second
// of one learning::GymEnvironment on one core for a workload, with the actions the Python bench plays (a fixed
// cycle), episodes reset as they end; the median of five runs. Usage: bench_gym_env WORKLOAD STEPS, WORKLOAD one of
// board (classic start to goal at 55 Hz, rate commands), two-holes (the thesis task, 50 ms actions) or one-step
// (the board at 1 kHz with fixed 1 ms steps: one solver step per action, so that the call overhead shows).
#include "gym_environment.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using brio::learning::GymEnvironment;
using brio::learning::GymSpec;

GymSpec workload(const std::string& name) {
  GymSpec spec;
  if (name == "board") {
    spec.task = brio::learning::GymTask::board;
  } else if (name == "two-holes") {
    spec.task = brio::learning::GymTask::two_holes;
  } else if (name == "one-step") {
    spec.task = brio::learning::GymTask::board;
    spec.board.actions = brio::BoardActions::discrete;
    spec.board.observation = brio::BoardObservation::thesis;
    spec.board.control_period = 0.001;
    spec.settings = {"step=0.001", "max-step=0"};
  } else {
    std::fprintf(stderr, "bench_gym_env: unknown workload '%s' (board, two-holes, one-step)\n", name.c_str());
    std::exit(2);
  }
  return spec;
}

// the k-th action of the cycle both benches play
void action(const GymEnvironment& env, long long k, double* a) {
  if (env.discrete()) {
    a[0] = static_cast<double>(k % 4);
  } else {
    a[0] = static_cast<double>(k % 7 - 3) / 3.0;
    a[1] = static_cast<double>(k % 5 - 2) / 2.0;
  }
}

double steps_per_second(const GymSpec& spec, long long steps) {
  GymEnvironment env(spec);
  std::vector<double> obs(static_cast<std::size_t>(env.observation_size()));
  double a[2] = {0.0, 0.0};
  env.reset(1, obs.data());
  const auto start = std::chrono::steady_clock::now();
  for (long long k = 0; k < steps; ++k) {
    action(env, k, a);
    const auto st = env.step(a, obs.data());
    if (st.terminated || st.truncated) env.reset(std::nullopt, obs.data());
  }
  return static_cast<double>(steps) / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_gym_env board|two-holes|one-step STEPS\n");
    return 2;
  }
  const GymSpec spec = workload(argv[1]);
  const long long steps = std::atoll(argv[2]);
  std::vector<double> rates;
  for (int run = 0; run < 5; ++run) rates.push_back(steps_per_second(spec, steps));
  std::sort(rates.begin(), rates.end());
  std::printf("{\"workload\": \"%s\", \"steps\": %lld, \"steps_per_s\": %.1f, \"min\": %.1f, \"max\": %.1f}\n", argv[1],
              steps, rates[2], rates[0], rates[4]);
  return 0;
}
