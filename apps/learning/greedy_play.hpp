#pragma once
// a trained agent playing its task greedily, one action at a time, for viewers: the same environment, starts and
// greedy choices as the evaluations of brio train and brio eval (episode k starts where evaluation play k does)

#include "labyrinth_environment.hpp"
#include "run_spec.hpp"

#include <qcon/episode.hpp>
#include <qcon/qcon_agent.hpp>
#include <qcon/random.hpp>

#include <array>

namespace brio::learning {

class GreedyPlay {
public:
  // plays agent on model under spec's evaluation task (its starts, its max_steps); throws brio::Error when the agent
  // does not fit the labyrinth task
  GreedyPlay(ModelPtr model, const RunSpec& spec, qcon::QconAgent agent);
  // starts the next episode from the next evaluation start
  void begin();
  // takes one greedy action; false once the episode has ended (hole, subgoal, left the area or max_steps)
  bool step();
  bool ended() const noexcept { return !episode_.running(); }
  // 1-based number of the current episode
  int episode() const noexcept { return episode_number_; }
  int actions() const noexcept { return episode_.info().steps; }
  int max_actions() const noexcept { return episode_.max_steps(); }
  // how the episode ended (none while it runs or when it lasted) and the hole it ended in (-1 if none)
  TaskEnd end() const noexcept { return end_; }
  int hole() const noexcept { return hole_; }
  // the Q values of the current state and the greedy action among them
  const std::array<double, 4>& q_values() const noexcept { return q_; }
  int chosen_action() const noexcept { return chosen_; }
  const LearningTask& task() const { return env_.task(); }
  const RunSpec& spec() const noexcept { return spec_; }
  // the current episode so far (steps, reward, how it ended), as the trainer's evaluation reports a play
  const qcon::TrialInfo& info() const noexcept { return episode_.info(); }

private:
  void evaluate();

  RunSpec spec_;
  LabyrinthEnvironment env_;
  qcon::QconAgent agent_;
  qcon::Rng starts_;
  qcon::Episode episode_;
  int episode_number_ = 0;
  TaskEnd end_ = TaskEnd::none;
  int hole_ = -1;
  std::array<double, 4> q_{};
  int chosen_ = -1;
};

}  // namespace brio::learning
