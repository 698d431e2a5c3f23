// What users wait for: actions per second on one core in the two holes task, under a uniformly random policy and
// under the default learner's training (with its greedy evaluations), at fixed 1 ms steps and with adaptive steps
// of up to 10 ms, interleaved; and the solver steps each action takes.
#include "default_sets.hpp"
#include "training.hpp"

#include <brio/brio.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Rate {
  double actions_per_s = 0.0;
  double steps_per_action = 0.0;
};

// uniformly random actions (splitmix64 from a fixed seed), trials restarted from the task's start when they end
Rate random_policy(const brio::Maze& maze, const brio::BoardMechanism& mechanism, const brio::PhysicsParams& physics,
                   long long actions) {
  brio::LearningTask task(maze, mechanism, physics, brio::TaskConfig{});
  std::uint64_t state = 7;
  auto next = [&state] {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  task.reset(next());
  int in_trial = 0;
  const auto start = clock_type::now();
  for (long long i = 0; i < actions; ++i) {
    const brio::TaskStep s = task.step(static_cast<int>(next() % 4));
    if (s.end != brio::TaskEnd::none || ++in_trial == 600) {
      task.reset(next());
      in_trial = 0;
    }
  }
  const double seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  return {static_cast<double>(actions) / seconds,
          static_cast<double>(task.simulation().solver_steps()) / static_cast<double>(actions)};
}

// the default learner, seed 1, trained for the given trials with its evaluations (as brio train --keep-going)
Rate learning_run(const brio::Maze& maze, const brio::BoardMechanism& mechanism, const brio::PhysicsParams& physics,
                  long long trials) {
  brio::learning::RunSpec spec = brio::learning::default_run_spec();
  spec.physics = physics;
  spec.max_trials = trials;
  spec.stop_when_learned = false;
  const auto start = clock_type::now();
  const brio::learning::RunResult r = brio::learning::run_training(maze, mechanism, spec);
  const double seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  return {static_cast<double>(r.actions) / seconds,
          static_cast<double>(r.physics_steps) / static_cast<double>(r.actions)};
}

}  // namespace

// usage: bench_env [REPEATS [RANDOM_ACTIONS [TRIALS]]]
int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  const long long actions = argc > 2 ? std::atoll(argv[2]) : 20000;
  const long long trials = argc > 3 ? std::atoll(argv[3]) : 100;
  if (repeats < 1 || actions < 1 || trials < 1) {
    std::fprintf(stderr, "usage: bench_env [REPEATS [RANDOM_ACTIONS [TRIALS]]], all positive\n");
    return 2;
  }
  try {
    const brio::Maze maze = brio::load_maze_by_name("two-holes");
    const brio::BoardMechanism mechanism = brio::load_board_mechanism(brio::default_board_urdf_path());
    brio::PhysicsParams fixed, adaptive;
    fixed.max_time_step = 0.0;
    adaptive.max_time_step = 0.01;
    std::vector<double> rf, ra, lf, la, rf_steps, ra_steps, lf_steps, la_steps;
    for (int k = 0; k < repeats; ++k) {
      const Rate a = random_policy(maze, mechanism, fixed, actions);
      const Rate b = random_policy(maze, mechanism, adaptive, actions);
      const Rate c = learning_run(maze, mechanism, fixed, trials);
      const Rate d = learning_run(maze, mechanism, adaptive, trials);
      rf.push_back(a.actions_per_s);
      ra.push_back(b.actions_per_s);
      lf.push_back(c.actions_per_s);
      la.push_back(d.actions_per_s);
      rf_steps.push_back(a.steps_per_action);
      ra_steps.push_back(b.steps_per_action);
      lf_steps.push_back(c.steps_per_action);
      la_steps.push_back(d.steps_per_action);
      std::fprintf(stderr, "repeat %d of %d done\n", k + 1, repeats);
    }
    std::vector<double> random_ratio, learning_ratio;
    for (int k = 0; k < repeats; ++k) {
      random_ratio.push_back(ra[static_cast<std::size_t>(k)] / rf[static_cast<std::size_t>(k)]);
      learning_ratio.push_back(la[static_cast<std::size_t>(k)] / lf[static_cast<std::size_t>(k)]);
    }
    std::printf("two holes, one core, medians of %d interleaved repeats\n", repeats);
    std::printf("%-34s %14s %18s\n", "", "actions/s", "solver steps/action");
    std::printf("%-34s %14.0f %18.2f\n", "random policy, fixed 1 ms", median(rf), median(rf_steps));
    std::printf("%-34s %14.0f %18.2f\n", "random policy, adaptive <= 10 ms", median(ra), median(ra_steps));
    std::printf("%-34s %14.0f %18.2f\n", "default learner, fixed 1 ms", median(lf), median(lf_steps));
    std::printf("%-34s %14.0f %18.2f\n", "default learner, adaptive <= 10 ms", median(la), median(la_steps));
    std::printf("adaptive / fixed (same repeat): random policy %.2fx, learning %.2fx\n", median(random_ratio),
                median(learning_ratio));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_env: %s\n", e.what());
    return 1;
  }
  return 0;
}
