// trains a QCON on a non-labyrinth task (a point crossing a square to a goal past a hole), prints the greedy
// evaluations as it learns, and saves the agent. usage: train_plane [SEED] [AGENT_FILE]
#include "plane_environment.hpp"

#include <qcon/qcon.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  try {
    const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1;
    const char* out = argc > 2 ? argv[2] : "plane-agent.qcon";

    qcon::QconAgent agent(examples::plane_qcon_config(), seed);

    examples::PlaneEnvironment env;
    qcon::TrainerConfig trainer;
    trainer.trials = 20000;
    trainer.max_steps = 50;
    trainer.evaluation.every = 2000;
    trainer.evaluation.starts = 100;
    trainer.seed = seed;
    qcon::TrainerCallbacks callbacks;
    callbacks.on_evaluation = [&](const qcon::EvaluationInfo& e) {
      const auto goals = e.reasons.count(examples::PlaneEnvironment::reason_goal)
                             ? e.reasons.at(examples::PlaneEnvironment::reason_goal)
                             : 0;
      std::printf("after %6lld trials (T = %.4f): greedy reaches the goal in %3d of %d trials, %.1f steps on average\n",
                  e.after_trials, agent.temperature(), goals, e.trials, e.mean_steps);
    };
    qcon::train(env, agent, trainer, callbacks);
    qcon::save_agent(agent, out);
    std::printf("agent saved to %s\n", out);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_plane: %s\n", e.what());
    return 2;
  }
}
