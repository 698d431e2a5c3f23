#pragma once
// the flat learner: one QCON over the whole board as CyberRunner poses it (brio::BoardTask: the ball, the plate
// angles, the next five path points and the progress observed, a reward for progress along the marked path, the
// shortcut rule), trained by qcon's trainer with the thesis's four actions, beside the committee of areas

#include "default_sets.hpp"
#include "run_spec.hpp"

#include <brio/board_task.hpp>
#include <brio/maze.hpp>
#include <qcon/agent_file.hpp>
#include <qcon/environment.hpp>
#include <qcon/qcon_agent.hpp>
#include <qcon/trainer.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace brio::learning {

// the choices a whole-board run makes on top of the area set of the lasting learner (default_run_spec(area))
std::vector<DefaultChoice> whole_board_choices();
// the settings a whole-board run starts from: the area set, then whole_board_choices()
RunSpec default_whole_board_spec();

// the board task a whole-board run of spec plays on maze: its action period and step, its hole reward, its subgoal
// reward at the goal, and its progress reward spread over the whole path (the path is worth that much); the task's
// own observation (cyberrunner), start noise and shortcut rule; episodes cut off after max_steps actions
BoardTaskConfig whole_board_task(const RunSpec& spec, const Maze& maze, int max_steps);

// the board task seen through qcon's environment interface; the observation scaled to about [-1, 1] (positions from
// the field's centre by half the field, velocities by 0.5 m/s, angles by the joint's upper limit, path points by
// their farthest spacing, progress from 0..1 to -1..1); terminal reasons are BoardEnd values
class WholeBoardEnvironment : public qcon::Environment {
public:
  WholeBoardEnvironment(ModelPtr model, const BoardTaskConfig& config);
  int state_size() const override { return task_.observation_size(); }
  int action_count() const override { return 4; }
  Eigen::VectorXd reset(qcon::Rng& rng) override;
  qcon::StepResult step(int action) override;
  std::string reason_name(int reason) const override;

  const BoardTask& task() const { return task_; }
  // the last step's outcome in the task's own terms
  const BoardStep& last_step() const { return last_; }
  // actions taken so far
  long long actions() const { return actions_; }
  // episodes started with this seed (greedy play: the seed of episode k is seed + k)
  Eigen::VectorXd reset_with_seed(std::uint64_t seed);

private:
  Eigen::VectorXd observed() const;
  BoardTask task_;
  BoardStep last_{};
  long long actions_ = 0;
  double half_x_ = 1.0, half_y_ = 1.0, pitch_scale_ = 1.0, roll_scale_ = 1.0, point_scale_ = 1.0;
};

// one whole-board training run: its spec, the board task it trains on, its evaluations and what it cost
struct WholeBoardResult {
  std::unique_ptr<qcon::QconAgent> agent;         // the agent as training ended
  long long trials = 0, actions = 0;              // learning trials and actions (evaluations' plays not counted)
  long long evaluation_actions = 0;               // actions of the greedy evaluations
  std::vector<qcon::EvaluationInfo> evaluations;  // every greedy evaluation, in order
  long long first_goal_trial = -1;   // the first learning trial (1-based) that reached the goal, -1 if none
  double best_trial_progress = 0.0;  // the farthest a learning trial came, as a fraction of the path
  // keep=best:C:N: the agent kept (after this many trials; the final agent's is trials), its goals of the N judging
  // episodes (start seeds keep_judging_seed(seed) + k), and every candidate's (after trials, goals), final first
  long long kept_after = -1;
  int kept_goals = -1;
  std::vector<std::pair<long long, int>> judged;
};

// trains one QCON on the whole board of model as spec says (trials, steps, seed, evaluations every evaluate_every
// trials from evaluation_starts fixed starts, 0: none); with keep=best:C:N the agent kept is the one of the final
// agent and the agents of the C evaluations with the most goals (then the latest) that reaches the goal most often
// in N greedy episodes of task (then the latest); progress(trial) after each trial
WholeBoardResult train_whole_board(const ModelPtr& model, const RunSpec& spec, const BoardTaskConfig& task,
                                   const std::function<void(long long)>& progress = {});

// how one episode of the whole-board task ended (a whole-board agent's greedy play, brio plan's)
struct WholeBoardEpisode {
  BoardEnd end = BoardEnd::none;
  int steps = 0;
  double time_s = 0.0;    // steps times the control period
  double progress = 0.0;  // the farthest path point, as a fraction of the path
  int hole = -1;          // the hole that caught the ball (0-based), else -1
};

// greedy episodes of agent on model's board under task, episode k (0-based) from start seed seed + k
std::vector<WholeBoardEpisode> play_whole_board(const ModelPtr& model, const BoardTaskConfig& task,
                                                qcon::QconAgent& agent, std::uint64_t seed, int episodes,
                                                const std::function<void(int)>& finished = {});

// what greedy episodes came to: how they ended, the times of those that reached the goal, the holes that caught them
struct WholeBoardSummary {
  int episodes = 0, goals = 0, shortcuts = 0, holes = 0, timeouts = 0, other = 0;
  double mean_goal_time_s = 0.0, best_goal_time_s = 0.0;  // over the goals (0 without any)
  double mean_progress = 0.0;                             // the farthest path point's fraction, over all episodes
  std::map<int, int> by_hole;                             // 1-based hole number: balls it caught
};
WholeBoardSummary summarise(const std::vector<WholeBoardEpisode>& episodes);

// the board task as agent metadata (keys "brio.board.*", exact values) beside the run's task record
qcon::AgentMetadata whole_board_metadata(const BoardTaskConfig& task);
// the board task back from an agent's metadata; nullopt when it holds none (an area or two-holes agent); throws
// InputError naming source and the key when it holds a broken or invalid one
std::optional<BoardTaskConfig> whole_board_from_metadata(const qcon::AgentMetadata& metadata,
                                                         const std::string& source);

// a whole-board agent ready to replay: the agent, the board it plays (recorded maze, mechanism and physics) and its
// board task, and what the user should be told
struct ReplayWholeBoard {
  qcon::QconAgent agent;
  ModelPtr model;
  BoardTaskConfig task;
  std::vector<std::string> warnings;
};

// loads a whole-board agent (brio train --whole-board wrote it) for replay on its recorded maze (or maze, with a
// warning when it is another); nullopt when path is a committee or an agent without a board task; throws InputError
// when the recorded maze no longer matches its hash or the record is broken
std::optional<ReplayWholeBoard> load_replay_whole_board(const std::filesystem::path& path,
                                                        const std::optional<std::string>& maze);

}  // namespace brio::learning
