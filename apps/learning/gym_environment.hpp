#pragma once
// the labyrinth's tasks in the shape of Gymnasium's environments, for the Python module: the two holes task and any
// area (the thesis's state and four actions, as brio train trains them) and the whole board start to goal
// (brio::BoardTask: CyberRunner's observation, rate commands, progress reward and shortcut rule); one environment,
// and N of them stepped together on a WorkPool with automatic resets

#include "run_spec.hpp"
#include "work_pool.hpp"

#include <brio/board_task.hpp>
#include <brio/learning_task.hpp>
#include <qcon/random.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brio::learning {

// which task an environment poses
enum class GymTask {
  two_holes,  // the thesis's two holes task (brio train's default set)
  area,       // one area of a maze (the area set: random starts along its stretch of path, the subgoal)
  board       // the whole board from start to goal (brio::BoardTask)
};

// everything that sets up an environment; settings are NAME=VALUE pairs of the parameter table (brio parameters),
// for the board only those of its physics and mechanism (servo, rolling, step, max-step)
struct GymSpec {
  GymTask task = GymTask::two_holes;
  std::string maze;                      // file or built-in name; empty: two-holes, or classic for areas and the board
  int area = 0;                          // the area (GymTask::area)
  std::vector<std::string> settings;     // NAME=VALUE
  BoardTaskConfig board{};               // the board's task (GymTask::board)
  std::optional<int> max_episode_steps;  // actions before truncation; unset: the run's max_steps, the board's own
  bool evaluation = false;  // two holes and areas: the greedy evaluations' starts (evaluation_task), not training's
  std::string urdf;         // the board mechanism: a URDF file or a built-in name (thesis, real); empty: thesis
};

// one step's outcome besides the observation
struct GymStep {
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  std::string_view end = "none";  // why it ended: TaskEnd's or BoardEnd's name ("none" while it runs)
  int hole = -1;                  // the hole the ball fell into (0-based), else -1
};

class GymEnvironment {
public:
  // throws InputError naming the setting, or the libraries' errors naming the field, on bad input
  explicit GymEnvironment(const GymSpec& spec);
  // the two holes or area task of spec on model as recorded with an agent (its training starts and max_steps)
  GymEnvironment(RunSpec spec, ModelPtr model);

  int observation_size() const noexcept { return observation_size_; }
  // true: one action index 0 to action_count() - 1; false: action_size() values in [-1, 1]
  bool discrete() const noexcept { return discrete_; }
  int action_count() const noexcept { return 4; }
  int action_size() const noexcept { return discrete_ ? 1 : 2; }
  // each observed value's bounds (infinite where observation noise is on)
  const std::vector<double>& observation_low() const noexcept { return low_; }
  const std::vector<double>& observation_high() const noexcept { return high_; }
  // seconds between actions
  double control_period() const noexcept;
  int max_episode_steps() const noexcept { return max_steps_; }

  // starts an episode, writing the observation to obs; seed (when given) reseeds the environment's generator of
  // episodes first, else the next episode of the sequence begins
  void reset(std::optional<std::uint64_t> seed, double* obs);
  // one action (discrete: action[0] is the index, a whole number); throws InputError ("action") on a value out of
  // range and on a step after the episode ended without a reset
  GymStep step(const double* action, double* obs);
  // what is wrong with an action (action_size() values) for step, or nullopt when nothing is
  std::optional<std::string> action_problem(const double* action) const;
  // true between an episode's end and the next reset
  bool needs_reset() const noexcept { return needs_reset_; }
  // actions taken this episode
  int episode_steps() const noexcept { return steps_; }
  // the ball's state now: x, y, vx, vy (m, m/s, board frame), pitch, roll (rad)
  std::array<double, 6> ball_state() const;
  // the farthest progress along the marked path this episode as a fraction (the board; 0 elsewhere)
  double progress() const noexcept;
  // the board's ball's path point now as arc length (m), and the path's length (m); 0 elsewhere
  double along() const noexcept { return board_ ? board_->along() : 0.0; }
  double path_length() const noexcept { return board_ ? board_->path().length() : 0.0; }
  const Simulation& simulation() const;
  const ModelPtr& model() const noexcept { return model_; }
  const RunSpec& run_spec() const noexcept { return spec_; }

private:
  // the thesis task's observation: the state s, then the path inputs when the task has them
  void write_task_observation(const TaskState& s, double* obs) const;
  // the thesis task of spec_ on model_
  void set_up_task();

  RunSpec spec_;
  ModelPtr model_;
  std::unique_ptr<LearningTask> task_;
  std::unique_ptr<BoardTask> board_;
  qcon::Rng episodes_{0};
  int observation_size_ = 0;
  bool discrete_ = true;
  int max_steps_ = 0;
  int steps_ = 0;
  bool needs_reset_ = true;
  std::vector<double> low_, high_;
};

// N environments of one spec stepped by one call, their actions split over the threads of one WorkPool; an
// environment whose episode ends is reset at once (its next episode of its sequence), its last observation kept as
// the final observation (Gymnasium's same-step automatic reset)
class GymVectorEnvironment {
public:
  // count environments (1 to 65536) on threads threads (0: every core)
  GymVectorEnvironment(const GymSpec& spec, int count, int threads);
  int count() const noexcept { return static_cast<int>(envs_.size()); }
  const GymEnvironment& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }
  // resets every environment: environment i with seeds[i] when given (count values), else its next episode;
  // observations count x observation_size, row-major
  void reset(const std::vector<std::uint64_t>* seeds, double* obs);
  // steps every environment with its row of actions (count x action_size); writes observations, rewards,
  // terminated and truncated per environment, and for those that ended their final observation (count x
  // observation_size; other rows untouched), their end and hole
  void step(const double* actions, double* obs, double* rewards, bool* terminated, bool* truncated, double* final_obs,
            std::vector<GymStep>& steps);

private:
  std::vector<std::unique_ptr<GymEnvironment>> envs_;
  int threads_ = 1;
  std::unique_ptr<WorkPool> pool_;
};

}  // namespace brio::learning
