#include "greedy_play.hpp"

#include <brio/error.hpp>
#include <qcon/selection.hpp>

#include <string>

namespace brio::learning {
namespace {

qcon::QconAgent checked(qcon::QconAgent agent, const TaskConfig& task) {
  const int inputs = LearningTask::input_count_for(task);
  if (agent.state_size() != inputs || agent.action_count() != static_cast<int>(LearningTask::actions.size())) {
    throw brio::Error("the agent has " + std::to_string(agent.state_size()) + " inputs and " +
                      std::to_string(agent.action_count()) + " actions; the labyrinth task needs " +
                      std::to_string(inputs) + " and " + std::to_string(LearningTask::actions.size()));
  }
  return agent;
}

}  // namespace

GreedyPlay::GreedyPlay(ModelPtr model, const RunSpec& spec, qcon::QconAgent agent)
    : spec_(spec),
      env_(std::move(model), evaluation_task(spec)),
      agent_(checked(std::move(agent), spec.task)),
      starts_(evaluation_seed(spec.seed)),
      episode_(env_, spec.max_steps) {
  begin();
}

void GreedyPlay::begin() {
  ++episode_number_;
  episode_.begin(starts_);
  end_ = TaskEnd::none;
  hole_ = -1;
  evaluate();
}

void GreedyPlay::evaluate() {
  const Eigen::VectorXd& q = agent_.q_values(episode_.state());
  for (int k = 0; k < 4; ++k) q_[static_cast<std::size_t>(k)] = q[k];
  chosen_ = qcon::select_greedy(q);
}

bool GreedyPlay::step() {
  if (ended()) return false;
  evaluate();
  episode_.step(chosen_);
  end_ = env_.last_step().end;
  hole_ = env_.last_step().hole;
  return !ended();
}

}  // namespace brio::learning
