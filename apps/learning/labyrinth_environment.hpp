#pragma once
// the labyrinth's learning task seen through qcon's environment interface

#include <brio/learning_task.hpp>
#include <qcon/environment.hpp>

#include <functional>
#include <utility>

namespace brio::learning {

// a committee's test of a hand-over: whether the next area takes the ball in this state (board frame, motor
// commands); an area's subgoal counts only when it does
using HandoverCheck = std::function<bool(const TaskStart&)>;

// terminal reason codes: the TaskEnd values
class LabyrinthEnvironment : public qcon::Environment {
public:
  // the task of config on model; with check, a ball reaching the area's subgoal in a state check turns down ends
  // the trial as handover_lost at the hole's reward
  LabyrinthEnvironment(ModelPtr model, const TaskConfig& config, HandoverCheck check = {})
      : task_(std::move(model), config), check_(std::move(check)) {}

  int state_size() const override { return task_.input_count(); }
  int action_count() const override { return static_cast<int>(LearningTask::actions.size()); }
  Eigen::VectorXd reset(qcon::Rng& rng) override { return vector(task_.reset(rng.next())); }
  qcon::StepResult step(int action) override {
    last_ = task_.step(action);
    if (check_ && last_.end == TaskEnd::subgoal && !check_(task_.handover_state())) {
      last_ = task_.refuse_handover(last_);
    }
    ++actions_;
    return {vector(last_.state), last_.reward, last_.end != TaskEnd::none, static_cast<int>(last_.end)};
  }
  std::string reason_name(int reason) const override { return to_string(static_cast<TaskEnd>(reason)); }

  const LearningTask& task() const { return task_; }
  // the last step's outcome in the task's own terms (the hole, the end)
  const TaskStep& last_step() const { return last_; }
  // actions taken so far (each one steps the physics task().steps_per_action() times)
  long long actions() const { return actions_; }

private:
  // the observation: the state, then the path inputs when the task has them
  Eigen::VectorXd vector(const TaskState& s) const {
    Eigen::VectorXd v(task_.input_count());
    v.head(LearningTask::state_size) = Eigen::Map<const Eigen::VectorXd>(s.data(), LearningTask::state_size);
    if (v.size() > LearningTask::state_size) {
      const PathInputs& p = task_.observed_path_inputs();
      v.tail(static_cast<Eigen::Index>(p.size())) =
          Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
    }
    return v;
  }
  LearningTask task_;
  HandoverCheck check_;
  TaskStep last_{};
  long long actions_ = 0;
};

}  // namespace brio::learning
