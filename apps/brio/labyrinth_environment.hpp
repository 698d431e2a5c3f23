#pragma once
// the labyrinth's learning task seen through qcon's environment interface (the one place the two libraries meet)

#include <brio/learning_task.hpp>
#include <qcon/environment.hpp>

namespace brio::cli {

// terminal reason codes: the TaskEnd values
class LabyrinthEnvironment : public qcon::Environment {
public:
  LabyrinthEnvironment(const Maze& maze, const BoardMechanism& mechanism, const PhysicsParams& physics,
                       const TaskConfig& config)
      : task_(maze, mechanism, physics, config) {}

  int state_size() const override { return LearningTask::state_size; }
  int action_count() const override { return static_cast<int>(LearningTask::actions.size()); }
  Eigen::VectorXd reset(qcon::Rng& rng) override { return vector(task_.reset(rng.next())); }
  qcon::StepResult step(int action) override {
    const TaskStep s = task_.step(action);
    ++actions_;
    return {vector(s.state), s.reward, s.end != TaskEnd::none, static_cast<int>(s.end)};
  }
  std::string reason_name(int reason) const override { return to_string(static_cast<TaskEnd>(reason)); }

  const LearningTask& task() const { return task_; }
  // actions taken so far (each one steps the physics task().steps_per_action() times)
  long long actions() const { return actions_; }

private:
  static Eigen::VectorXd vector(const TaskState& s) { return Eigen::Map<const Eigen::VectorXd>(s.data(), 6); }
  LearningTask task_;
  long long actions_ = 0;
};

}  // namespace brio::cli
