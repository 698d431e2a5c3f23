// The flat learner's whole-board task (brio train --whole-board): the progress reward pays the path's worth once
// over the whole path and each step exactly its advance; the observation the nets see is the task's, scaled; the
// board task written into an agent's metadata reads back exactly and a broken one is refused by key.
#include "check.hpp"

#include "learning_errors.hpp"
#include "parameters.hpp"
#include "whole_board.hpp"

#include <brio/brio.hpp>
#include <qcon/random.hpp>

#include <cmath>

namespace {

using namespace brio::learning;
using brio::BoardTaskConfig;

brio::ModelPtr easy_model(const BoardTaskConfig& task) {
  const brio::Maze maze = brio::load_maze_by_name("easy");
  return brio::make_model(maze, brio::load_board_mechanism(brio::default_board_urdf_path()),
                          brio::with_steps_dividing(brio::PhysicsParams{}, task.control_period));
}

TEST_CASE(progress_reward_pays_the_paths_worth_by_advance) {
  RunSpec spec = default_whole_board_spec();
  apply_parameter(spec, "reward", "-0.5/-0.001");
  const brio::Maze maze = brio::load_maze_by_name("easy");
  const BoardTaskConfig task = whole_board_task(spec, maze, 2000);
  const double length = brio::MazePath(maze.path()).length();
  // the whole path is worth the progress reward, as an area's stretch is worth it
  CHECK_NEAR(task.progress_reward * length, spec.task.rewards.progress, 1e-9);
  CHECK(task.control_period == spec.task.action_period && task.action_step_deg == spec.task.action_step_deg);
  CHECK(task.hole_reward == -0.5 && task.goal_reward == spec.task.rewards.subgoal && task.step_reward == -0.001);
  WholeBoardEnvironment env(easy_model(task), task);
  qcon::Rng rng(7);
  env.reset(rng);
  double paid = 0.0, advanced = 0.0, ends = 0.0;
  // random actions held for 40 steps each (1 s), so that the board tilts and the ball rolls
  int action = 0;
  for (int k = 0; k < 1500 && !env.task().ended(); ++k) {
    if (k % 40 == 0) action = static_cast<int>(rng.next() % 4);
    const qcon::StepResult r = env.step(action);
    paid += r.reward;
    advanced += env.last_step().advance;
    if (env.last_step().end == brio::BoardEnd::hole) ends += task.hole_reward;
    if (env.last_step().end == brio::BoardEnd::goal) ends += task.goal_reward;
  }
  std::printf("random play: %d steps, path point moved %.4f m, paid %.4f\n", env.task().steps(), advanced, paid);
  CHECK(std::abs(advanced) > 1e-4);
  CHECK_NEAR(paid, task.progress_reward * advanced + ends - 0.001 * env.task().steps(), 1e-9);
}

TEST_CASE(observation_is_the_tasks_scaled) {
  BoardTaskConfig task = whole_board_task(default_whole_board_spec(), brio::load_maze_by_name("easy"), 2000);
  task.start_noise = 0.0;
  const brio::ModelPtr model = easy_model(task);
  WholeBoardEnvironment env(model, task);
  const Eigen::VectorXd s = env.reset_with_seed(3);
  CHECK(s.size() == brio::board_cyberrunner_size && env.state_size() == brio::board_cyberrunner_size);
  std::vector<double> raw(static_cast<std::size_t>(brio::board_cyberrunner_size));
  env.task().observe(raw.data());
  const brio::Vec2 half = model->maze().field() / 2.0;
  const brio::Vec2 start = model->maze().start();
  CHECK_NEAR(s[0], (start.x() - half.x()) / half.x(), 1e-9);
  CHECK_NEAR(s[1], (start.y() - half.y()) / half.y(), 1e-9);
  CHECK_NEAR(s[6], raw[6] / (brio::board_path_points * task.path_point_spacing), 1e-12);
  // at the start the progress is 0, seen as -1; the level board as 0
  CHECK_NEAR(s[brio::board_cyberrunner_size - 1], -1.0, 1e-9);
  CHECK_NEAR(s[4], 0.0, 1e-12);
  qcon::Rng rng(11);
  double largest = 0.0;
  for (int k = 0; k < 800 && !env.task().ended(); ++k) {
    largest = std::max(largest, env.step(static_cast<int>(rng.next() % 4)).state.cwiseAbs().maxCoeff());
  }
  CHECK(largest <= 1.5);
}

TEST_CASE(board_task_record_reads_back_and_refuses_a_broken_one) {
  BoardTaskConfig c;
  c.control_period = 0.025;
  c.actions = brio::BoardActions::discrete;
  c.action_step_deg = 0.3;
  c.progress_reward = 18.25;
  c.hole_reward = -0.5;
  c.goal_reward = 1.0;
  c.step_reward = -0.002;
  c.start_noise = 0.002;
  c.max_steps = 9600;
  const qcon::AgentMetadata m = whole_board_metadata(c);
  const auto back = whole_board_from_metadata(m, "a.qcon");
  CHECK(back.has_value());
  CHECK(back->control_period == c.control_period && back->action_step_deg == 0.3 && back->max_steps == 9600);
  CHECK(back->progress_reward == 18.25 && back->step_reward == -0.002 && back->start_noise == 0.002 &&
        back->actions == brio::BoardActions::discrete);
  CHECK(!whole_board_from_metadata({{"brio.version", "1"}}, "a.qcon").has_value());
  const auto refused = [&m](const std::string& key, const std::string& value, const std::string& says) {
    qcon::AgentMetadata broken;
    for (const auto& [k, v] : m) {
      if (k != key) broken.emplace_back(k, v);
      if (k == key && !value.empty()) broken.emplace_back(k, value);
    }
    try {
      whole_board_from_metadata(broken, "a.qcon");
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.find("a.qcon") != std::string::npos && what.find(says) != std::string::npos) return true;
      std::printf("refused as: %s\n", what.c_str());
    }
    return false;
  };
  CHECK(refused("brio.board.control_period", "fast", "'brio.board.control_period' has the invalid value 'fast'"));
  CHECK(refused("brio.board.max_steps", "2.5", "'brio.board.max_steps'"));
  CHECK(refused("brio.board.actions", "", "lacks 'brio.board.actions'"));
  CHECK(refused("brio.board.control_period", "-1", "refuses"));
}

}  // namespace

TEST_MAIN("test_whole_board")
